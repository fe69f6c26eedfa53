#include "trackgym/learner/r2d2_learner.h"

#include "trackgym/learner/sequence_targets.h"

namespace trackgym::learner {

namespace {

using torch::indexing::None;
using torch::indexing::Slice;

// Observations [from, to) of a sequence input (frame streams keep their history).
NetworkInput SliceObservations(const NetworkInput& in, int64_t from, int64_t to, int64_t stack) {
  NetworkInput out;
  out.depth = in.depth.index({Slice(), Slice(from, to + stack - 1)});
  if (in.rgb.defined()) out.rgb = in.rgb.index({Slice(), Slice(from, to + stack - 1)});
  if (in.vector.defined()) out.vector = in.vector.index({Slice(), Slice(from, to)});
  return out;
}

RecurrentState Detached(const RecurrentState& s) {
  if (!s.h.defined()) return s;
  return {s.h.detach(), s.c.detach()};
}

}  // namespace

R2d2Learner::R2d2Learner(ModelConfig model, LearningConfig learning)
    : model_(std::move(model)), learning_(std::move(learning)) {
  ApplyAlgorithmPreset(&learning_, &model_);
  model_.Validate();
  learning_.Validate();
  online_ = QNetwork(model_);
  target_ = QNetwork(model_);
  CopyParameters(online_, target_);
  for (auto& p : target_->parameters()) p.set_requires_grad(false);
  optimizer_ = std::make_unique<torch::optim::Adam>(
      online_->parameters(),
      torch::optim::AdamOptions(learning_.learning_rate).eps(learning_.adam_epsilon));
}

R2d2Learner::Forward R2d2Learner::Compute(const TrainingBatch& batch) {
  const int64_t steps = batch.actions.size(1);
  const int64_t burn = learning_.burn_in;
  TORCH_CHECK(burn < steps, "burn_in (", burn, ") must be shorter than the sequences (", steps, ")");
  const int64_t k = model_.frame_stack;

  RecurrentState online_state = batch.initial_state, target_state = batch.initial_state;
  if (burn > 0) {
    torch::NoGradGuard no_grad;
    const NetworkInput prefix = SliceObservations(batch.observations, 0, burn, k);
    online_state = online_->forward(prefix, online_state).second;
    target_state = target_->forward(prefix, target_state).second;
  }
  const NetworkInput rest = SliceObservations(batch.observations, burn, steps + 1, k);
  const torch::Tensor q_online = online_->forward(rest, Detached(online_state)).first;  // [B, T'+1, A]
  torch::Tensor targets;
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor q_target = target_->forward(rest, target_state).first;
    torch::Tensor values = BootstrapValues(q_online.detach(), q_target, learning_.double_q);
    if (learning_.value_rescaling) values = InverseValueRescale(values, learning_.rescaling_epsilon);
    const auto learned = Slice(burn, None);
    targets = NStepTargets(batch.rewards.index({Slice(), learned}), batch.discounts.index({Slice(), learned}),
                           batch.ends.index({Slice(), learned}), values, learning_.gamma, learning_.n_step);
    if (learning_.value_rescaling) targets = ValueRescale(targets, learning_.rescaling_epsilon);
  }
  const torch::Tensor actions = batch.actions.index({Slice(), Slice(burn, None)}).unsqueeze(-1);
  Forward f;
  f.q_taken = q_online.index({Slice(), Slice(0, steps - burn)}).gather(-1, actions).squeeze(-1);
  f.targets = targets;
  f.mask = batch.mask.index({Slice(), Slice(burn, None)}).to(torch::kFloat);
  return f;
}

torch::Tensor R2d2Learner::TdErrors(const TrainingBatch& batch) {
  torch::NoGradGuard no_grad;
  const Forward f = Compute(batch);
  return (f.targets - f.q_taken) * f.mask;
}

UpdateResult R2d2Learner::Update(const TrainingBatch& batch) {
  torch::set_num_threads(learning_.threads);
  const Forward f = Compute(batch);
  const torch::Tensor td = f.targets - f.q_taken;
  const torch::Tensor per_sequence = SequenceHuberLoss(td, f.mask, learning_.huber_delta);
  const torch::Tensor loss = (batch.is_weights.to(torch::kFloat) * per_sequence).mean();

  optimizer_->zero_grad();
  loss.backward();
  const double grad_norm =
      torch::nn::utils::clip_grad_norm_(online_->parameters(), learning_.max_grad_norm);
  optimizer_->step();

  UpdateResult result;
  result.loss = loss.item<double>();
  result.grad_norm = grad_norm;
  result.mean_q = ((f.q_taken.detach() * f.mask).sum() / f.mask.sum().clamp_min(1)).item<double>();
  const torch::Tensor priorities = SequencePriorities(td.detach(), f.mask, learning_.priority_eta);
  result.priorities.assign(priorities.data_ptr<float>(), priorities.data_ptr<float>() + priorities.numel());
  result.update = ++updates_;
  if (updates_ % learning_.target_update_period == 0) {
    CopyParameters(online_, target_);
    result.target_updated = true;
  }
  return result;
}

}  // namespace trackgym::learner
