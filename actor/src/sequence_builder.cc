#include "trackgym/actor/sequence_builder.h"

#include <algorithm>

#include "trackgym/common/check.h"
#include "trackgym/learner/value_rescaling.h"

namespace trackgym::actor {

SequenceBuilder::SequenceBuilder(const SequenceBuilderConfig& config) : config_(config) {}

void SequenceBuilder::Begin(uint64_t episode_id, EncodedObservation first, FlatState state) {
  episode_id_ = episode_id;
  observations_.clear();
  states_.clear();
  max_q_.clear();
  actions_.clear();
  taken_q_.clear();
  rewards_.clear();
  ends_.clear();
  observations_.push_back(std::move(first));
  states_.push_back(std::move(state));
  next_start_ = 0;
  covered_until_ = 0;
  emitted_ = 0;
}

std::vector<msg::Sequence> SequenceBuilder::Act(const std::vector<float>& q_values, int action,
                                                uint64_t weights_version) {
  TRACKGYM_CHECK(max_q_.size() == actions_.size(), "Act() twice without Step(), or after the episode ended");
  TRACKGYM_CHECK(action >= 0 && static_cast<size_t>(action) < q_values.size(), "an action outside the Q-values");
  weights_version_ = weights_version;
  max_q_.push_back(*std::max_element(q_values.begin(), q_values.end()));
  pending_action_ = action;
  pending_q_ = q_values[static_cast<size_t>(action)];
  std::vector<msg::Sequence> out;
  const int newest = steps();
  while (next_start_ + config_.length <= newest) {
    out.push_back(Make(next_start_, config_.length));
    covered_until_ = next_start_ + config_.length;
    next_start_ += config_.period;
  }
  return out;
}

std::vector<msg::Sequence> SequenceBuilder::Step(float reward, StepEnd end, EncodedObservation next,
                                                 FlatState next_state, const std::vector<float>& next_q) {
  TRACKGYM_CHECK(max_q_.size() == actions_.size() + 1, "Step() without Act()");
  actions_.push_back(static_cast<uint8_t>(pending_action_));
  taken_q_.push_back(pending_q_);
  rewards_.push_back(reward);
  ends_.push_back(static_cast<uint8_t>(end));
  observations_.push_back(std::move(next));
  states_.push_back(std::move(next_state));
  std::vector<msg::Sequence> out;
  if (end == StepEnd::kNone) return out;
  TRACKGYM_CHECK(end != StepEnd::kTruncated || !next_q.empty(), "a truncation needs the final Q-values");
  max_q_.push_back(next_q.empty() ? 0.0f : *std::max_element(next_q.begin(), next_q.end()));
  const int n = steps();
  if (covered_until_ < n) {
    const int start = std::max(0, n - config_.length);
    out.push_back(Make(start, n - start));
    covered_until_ = n;
  }
  return out;
}

double SequenceBuilder::Priority(int start, int length) const {
  // As the learner: a sequence that starts its episode learns every step.
  const int first = start > 0 && length > config_.burn_in ? start + config_.burn_in : start;
  const int64_t n = start + length - first;
  auto steps_from = [n](const auto& values, int from) {
    std::vector<double> out(values.begin() + from, values.begin() + from + n);
    return torch::tensor(out, torch::kDouble);
  };
  const torch::Tensor terminated = steps_from(ends_, first) == static_cast<double>(StepEnd::kTerminated);
  torch::Tensor next_value = steps_from(max_q_, first + 1).masked_fill(terminated, 0.0);
  if (config_.value_rescaling) next_value = learner::InverseValueRescale(next_value, config_.rescaling_epsilon);
  torch::Tensor target = config_.reward_scale * steps_from(rewards_, first) + config_.gamma * next_value;
  if (config_.value_rescaling) target = learner::ValueRescale(target, config_.rescaling_epsilon);
  const torch::Tensor td = (target - steps_from(taken_q_, first)).abs();
  return config_.priority_eta * td.max().item<double>() + (1 - config_.priority_eta) * td.mean().item<double>();
}

msg::Sequence SequenceBuilder::Make(int start, int length) {
  msg::Sequence s;
  s.schema_version(msg::WIRE_SCHEMA_VERSION);
  s.actor_id(config_.actor_id);
  s.episode_id(episode_id_);
  s.sequence_index(emitted_++);
  s.first_step(static_cast<uint32_t>(start));
  s.num_steps(static_cast<uint32_t>(length));
  s.history_frames(static_cast<uint32_t>(config_.history_frames));
  s.weights_version(weights_version_);
  s.lstm_h(states_[start].h);
  s.lstm_c(states_[start].c);
  for (int i = start - config_.history_frames; i <= start + length; ++i) {
    const EncodedObservation& o = observations_[static_cast<size_t>(std::max(0, i))];
    s.depth_frames().push_back(o.depth_frame);
    if (config_.use_rgb) s.rgb_frames().push_back(o.rgb_frame);
  }
  const EncodedObservation& first = observations_[start];
  s.vector_dim(static_cast<uint32_t>(first.vector.size()));
  for (int i = start; i <= start + length; ++i) {
    s.vector_obs().insert(s.vector_obs().end(), observations_[i].vector.begin(), observations_[i].vector.end());
  }
  for (int t = start; t < start + length; ++t) {
    s.actions().push_back(actions_[t]);
    s.rewards().push_back(rewards_[t]);
    s.discounts().push_back(ends_[t] == static_cast<uint8_t>(StepEnd::kTerminated) ? 0.0f : 1.0f);
    s.step_end().push_back(ends_[t]);
  }
  s.initial_priority(static_cast<float>(Priority(start, length)));
  return s;
}

}  // namespace trackgym::actor
