// Acts in the installed environment with the installed network library: the
// basic preset's Q-network — fresh weights, or those of the learner checkpoint
// given as the argument (TrackGym::policy_loader) — chooses every action of an
// episode from the env's observations, stacked as an actor stacks them (the
// frame contract: depth quantised to 16 bits, the first frame repeated to
// fill a stack); prints how the episode ended.
//   act_policy [CHECKPOINT]
#include <torch/torch.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <deque>
#include <vector>

#include "trackgym/common/config_loader.h"
#include "trackgym/learner/load_policy.h"
#include "trackgym/policy/acting_policy.h"
#include "trackgym/policy/observation_tensors.h"
#include "trackgym/sim/drone_env.h"

namespace {

using namespace trackgym;

// The newest frame_stack frames of an episode.
class FrameStacks {
 public:
  FrameStacks(int frame_stack, double max_depth) : frame_stack_(static_cast<size_t>(frame_stack)), quantize_(max_depth) {}

  void Push(const sim::Observation& o) {
    const int h = o.camera.height, w = o.camera.width;
    std::vector<uint16_t> depth(o.camera.depth.size());
    for (size_t i = 0; i < depth.size(); ++i) depth[i] = quantize_(o.camera.depth[i]);
    depth_.push_back(policy::DepthTensor(depth.data(), h, w));
    rgb_.push_back(policy::RgbTensor(o.camera.rgb.data(), h, w));
    while (depth_.size() < frame_stack_) {
      depth_.push_front(depth_.front());
      rgb_.push_front(rgb_.front());
    }
    while (depth_.size() > frame_stack_) {
      depth_.pop_front();
      rgb_.pop_front();
    }
    vector_ = torch::tensor(std::vector<float>(o.vector.begin(), o.vector.end())).reshape({1, 1, -1});
  }

  policy::NetworkInput Input() const {
    policy::NetworkInput input;
    input.depth = torch::stack(std::vector<torch::Tensor>(depth_.begin(), depth_.end())).unsqueeze(0);
    input.rgb = torch::stack(std::vector<torch::Tensor>(rgb_.begin(), rgb_.end())).unsqueeze(0);
    input.vector = vector_;
    return input;
  }

 private:
  size_t frame_stack_;
  policy::DepthQuantizer quantize_;
  std::deque<torch::Tensor> depth_, rgb_;
  torch::Tensor vector_;
};

}  // namespace

int main(int argc, char** argv) {
  torch::set_num_threads(1);
  const char* preset = TRACKGYM_PRESETS_DIR "/basic.yaml";
  const YAML::Node root = YAML::LoadFile(preset);
  const auto env_config = LoadConfigFromYaml<sim::EnvConfig>(root["env"], preset);
  const auto model = LoadConfigFromYaml<policy::ModelConfig>(root["model"], preset);
  sim::DroneEnv env(env_config);
  learner::LoadedPolicy loaded;
  if (argc > 1) {
    if (const Status s = learner::LoadPolicy(argv[1], model, /*seed=*/1, &loaded); !s.ok()) {
      std::fprintf(stderr, "act_policy: %s\n", s.ToString().c_str());
      return 1;
    }
  } else {
    loaded.policy = std::make_unique<policy::ActingPolicy>(model, /*seed=*/1);
  }
  policy::ActingPolicy& acting = *loaded.policy;
  FrameStacks stacks(model.frame_stack, env_config.camera.max_depth);
  stacks.Push(env.Reset(1));
  acting.BeginEpisode();
  policy::RecurrentState state = acting.InitialState();
  sim::StepResult r;
  do {
    const policy::ActResult chosen = acting.Act(stacks.Input(), state, /*epsilon=*/0.0);
    state = chosen.state;
    r = env.Step(chosen.action);
    stacks.Push(r.observation);
  } while (!r.terminated && !r.truncated);
  std::printf("acted %d steps: %s (weights of update %lld)\n", r.info.step, TerminationName(r.info.termination),
              static_cast<long long>(loaded.updates));
  return 0;
}
