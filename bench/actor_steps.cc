// actor_steps: what one actor does per env step without DDS — environment
// step, observation encoding (uint16 depth, zstd), frame stack, Q-network
// act (1 thread), sequence building — in env steps/s. The yardstick for the
// actor process's own env_steps_per_s (goal: the process reaches ≥ 80% of
// this when the learner does not hold it back; docs/training.md).
//
//   actor_steps --config configs/basic.yaml [--steps 3000] [--epsilon 0.4]

#include <CLI/CLI.hpp>
#include <torch/torch.h>

#include <chrono>
#include <cstdio>

#include "trackgym/actor/frame_history.h"
#include "trackgym/actor/observation_encoder.h"
#include "trackgym/actor/sequence_builder.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/config/trackgym_config.h"
#include "trackgym/learner/acting_policy.h"
#include "trackgym/sim/drone_env.h"

int main(int argc, char** argv) {
  std::string config_path = "configs/basic.yaml";
  int steps = 3000;
  double epsilon = 0.4;
  CLI::App cli("TrackGym actor loop without DDS, env steps per second");
  cli.add_option("--config", config_path, "run config YAML")->capture_default_str();
  cli.add_option("--steps", steps)->check(CLI::PositiveNumber);
  cli.add_option("--epsilon", epsilon)->check(CLI::Range(0.0, 1.0));
  CLI11_PARSE(cli, argc, argv);
  using namespace trackgym;
  const auto config = LoadConfig<TrackGymConfig>(config_path, {});
  learner::ModelConfig model = config.model;
  learner::LearningConfig learning = config.learner;
  learner::ApplyAlgorithmPreset(&learning, &model);
  torch::set_num_threads(1);
  sim::DroneEnv env(config.env);
  learner::ActingPolicy policy(model, 1);
  actor::ObservationEncoder encoder(config.env.camera.max_depth, model.use_rgb, config.actor.zstd_level);
  actor::FrameHistory history(model);
  actor::SequenceBuilderConfig bc;
  bc.length = config.actor.sequence_length;
  bc.period = config.actor.sequence_period;
  bc.history_frames = model.frame_stack - 1;
  bc.burn_in = learning.burn_in;
  bc.use_rgb = model.use_rgb;
  actor::SequenceBuilder builder(bc);
  auto flat = [](const learner::RecurrentState& s) {
    actor::FlatState f;
    if (s.h.defined()) {
      f.h.assign(s.h.data_ptr<float>(), s.h.data_ptr<float>() + s.h.numel());
      f.c.assign(s.c.data_ptr<float>(), s.c.data_ptr<float>() + s.c.numel());
    }
    return f;
  };
  int done = 0, episodes = 0;
  size_t sequences = 0;
  const auto start = std::chrono::steady_clock::now();
  while (done < steps) {
    actor::EncodedObservation obs = encoder.Encode(env.Reset(static_cast<uint64_t>(episodes++)));
    history.Reset(obs);
    learner::RecurrentState state = policy.InitialState();
    builder.Begin(static_cast<uint64_t>(episodes), obs, flat(state));
    while (done < steps) {
      learner::ActResult act = policy.Act(history.Input(), state, epsilon);
      sequences += builder.Act(act.q_values, act.action, 1).size();
      sim::StepResult step = env.Step(act.action);
      ++done;
      actor::EncodedObservation next = encoder.Encode(step.observation);
      history.Push(next);
      const StepEnd end = step.terminated ? StepEnd::kTerminated : step.truncated ? StepEnd::kTruncated : StepEnd::kNone;
      std::vector<float> next_q;
      if (end == StepEnd::kTruncated) next_q = policy.Act(history.Input(), act.state, 0).q_values;
      sequences += builder.Step(static_cast<float>(step.reward), end, std::move(next), flat(act.state), next_q).size();
      state = act.state;
      if (end != StepEnd::kNone) break;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s, %dx%d, epsilon %.2f: %d env steps in %.2f s = %.0f steps/s (%.2f ms/step), %d episodes, %zu sequences\n",
              config_path.c_str(), config.env.camera.width, config.env.camera.height, epsilon, done, s, done / s,
              1000 * s / done, episodes, sequences);
  return 0;
}
