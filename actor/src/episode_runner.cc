#include "trackgym/actor/episode_runner.h"

#include <chrono>

#include "trackgym/actor/frame_history.h"
#include "trackgym/policy/acting_policy.h"

namespace trackgym::actor {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

FlatState Flatten(const policy::RecurrentState& state) {
  FlatState flat;
  if (state.h.defined()) {
    const torch::Tensor h = state.h.reshape({-1}).contiguous(), c = state.c.reshape({-1}).contiguous();
    flat.h.assign(h.data_ptr<float>(), h.data_ptr<float>() + h.numel());
    flat.c.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return flat;
}

SequenceBuilderConfig BuilderConfig(const EpisodeConfig& config, const policy::ModelConfig& model, int actor_id) {
  SequenceBuilderConfig b;
  b.actor_id = static_cast<uint32_t>(actor_id);
  b.length = config.actor.sequence_length;
  b.period = config.actor.sequence_period;
  b.history_frames = model.frame_stack - 1;
  b.burn_in = learner::BurnInSteps(model, config.learner);
  b.gamma = config.learner.gamma;
  b.reward_scale = config.learner.reward_scale;
  b.value_rescaling = config.learner.value_rescaling;
  b.rescaling_epsilon = config.learner.rescaling_epsilon;
  b.priority_eta = config.learner.priority_eta;
  b.use_rgb = model.use_rgb;
  return b;
}

}  // namespace

EpisodeRunner::EpisodeRunner(const EpisodeConfig& config, int actor_id, uint64_t policy_seed)
    : model_(learner::AlgorithmModel(config.model, config.learner)),
      env_(config.env),
      policy_(std::make_unique<policy::ActingPolicy>(model_, policy_seed, config.actor.exploration_options())),
      encoder_(config.env.camera.max_depth, model_.use_rgb, config.actor.zstd_level),
      history_(std::make_unique<FrameHistory>(model_)),
      builder_(BuilderConfig(config, model_, actor_id)) {}

EpisodeRunner::~EpisodeRunner() = default;

Status EpisodeRunner::LoadWeights(const policy::WeightsBlob& blob) { return policy_->LoadWeights(blob); }

std::optional<sim::StepResult> EpisodeRunner::Run(uint64_t episode_id, uint64_t seed, double epsilon,
                                                  const EpisodeHooks& hooks) {
  EncodedObservation observation = encoder_.Encode(env_.Reset(seed));
  history_->Reset(observation);
  policy::RecurrentState state = policy_->InitialState();
  policy_->BeginEpisode();
  builder_.Begin(episode_id, std::move(observation), Flatten(state));
  while (true) {
    const uint64_t weights_version = hooks.before_act();
    const auto act_start = Clock::now();
    policy::ActResult act = policy_->Act(history_->Input(), state, epsilon);
    act_s_ += Seconds(Clock::now() - act_start);
    if (!hooks.publish(builder_.Act(act.q_values, act.action, weights_version))) return std::nullopt;
    const auto env_start = Clock::now();
    sim::StepResult step = env_.Step(act.action);
    env_s_ += Seconds(Clock::now() - env_start);
    ++env_steps_;
    EncodedObservation next = encoder_.Encode(step.observation);
    history_->Push(next);
    const StepEnd end = step.terminated ? StepEnd::kTerminated : step.truncated ? StepEnd::kTruncated : StepEnd::kNone;
    std::vector<float> next_q;
    if (end == StepEnd::kTruncated) next_q = policy_->Act(history_->Input(), act.state, 0).q_values;
    if (!hooks.publish(builder_.Step(static_cast<float>(step.reward), end, std::move(next), Flatten(act.state),
                                     next_q))) {
      return std::nullopt;
    }
    state = act.state;
    if (end != StepEnd::kNone) return step;
    if (!hooks.keep_going()) return std::nullopt;
  }
}

}  // namespace trackgym::actor
