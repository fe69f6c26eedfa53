#include "trackgym/learner/r2d2_learner.h"

#include "trackgym/common/check.h"
#include "trackgym/policy/precision_scope.h"
#include "trackgym/learner/sequence_targets.h"

namespace trackgym::learner {

using torch::indexing::Slice;

namespace {

policy::NetworkInput Bfloat16(const policy::NetworkInput& in) {
  policy::NetworkInput out;
  out.depth = in.depth.to(torch::kBFloat16);
  if (in.rgb.defined()) out.rgb = in.rgb.to(torch::kBFloat16);
  out.vector = in.vector;  // small, and scaled in float32
  return out;
}

}  // namespace

torch::Tensor LearnedSteps(const TrainingBatch& batch, int burn_in) {
  const int64_t steps = batch.mask.size(1);
  torch::Tensor learned = (torch::arange(steps) >= burn_in).unsqueeze(0).expand_as(batch.mask);
  if (batch.starts_episode.defined()) learned = learned | batch.starts_episode.to(torch::kBool).unsqueeze(1);
  return batch.mask.to(torch::kFloat) * learned;
}

R2d2Learner::R2d2Learner(policy::ModelConfig model, LearningConfig learning)
    : model_(std::move(model)), learning_(std::move(learning)) {
  ApplyAlgorithmPreset(&learning_, &model_);
  model_.Validate();
  learning_.Validate();
  online_ = policy::QNetwork(model_);
  target_ = policy::QNetwork(model_);
  policy::CopyParameters(online_, target_);
  for (auto& p : target_->parameters()) p.set_requires_grad(false);
  if (learning_.policy_averaging > 0) {
    averaged_ = policy::QNetwork(model_);
    policy::CopyParameters(online_, averaged_);
    for (auto& p : averaged_->parameters()) p.set_requires_grad(false);
  }
  optimizer_ = std::make_unique<torch::optim::Adam>(
      online_->parameters(),
      torch::optim::AdamOptions(learning_.learning_rate).eps(learning_.adam_epsilon));
}

torch::Tensor R2d2Learner::OnlineQ(const policy::StackedInput& observations, const TrainingBatch& batch) {
  const int64_t b = observations.batch, burn = BurnInSteps(model_, learning_), fc = model_.fc_size;
  policy::RecurrentState state = batch.initial_state;
  std::vector<torch::Tensor> q;
  if (burn > 0) {
    // Burn-in: advances the stored state without gradient, except in the
    // sequences that start an episode, whose every step is learned.
    const policy::StackedInput prefix = observations.Observations(0, burn);
    torch::Tensor features;
    {
      torch::NoGradGuard no_grad;
      features = online_->Encode(prefix);
    }
    torch::Tensor starts = batch.starts_episode.defined() ? batch.starts_episode.to(torch::kBool)
                                                          : torch::zeros({b}, torch::kBool);
    const torch::Tensor start_index = starts.nonzero().view({-1});
    if (start_index.numel() > 0) {
      const torch::Tensor rows = (torch::arange(burn) * b).unsqueeze(1).add(start_index.unsqueeze(0)).view({-1});
      features = features.index_copy(0, rows, online_->Encode(prefix.Rows(rows)));
    }
    auto [out, after] = online_->Recur(features.view({burn, b, fc}), state);
    q.push_back(online_->Head(out));
    if (after.h.defined()) {
      const torch::Tensor keep = starts.unsqueeze(1);
      state = {torch::where(keep, after.h, after.h.detach()), torch::where(keep, after.c, after.c.detach())};
    }
  }
  const policy::StackedInput rest = observations.Observations(burn, observations.steps);
  q.push_back(online_->Head(online_->Recur(online_->Encode(rest).view({rest.steps, b, fc}), state).first));
  return torch::cat(q, 0);
}

R2d2Learner::Forward R2d2Learner::Compute(const TrainingBatch& batch) {
  const int64_t b = batch.actions.size(0), steps = batch.actions.size(1);
  TRACKGYM_CHECK(learning_.burn_in < steps, "burn_in (" + std::to_string(learning_.burn_in) +
                                                ") must be shorter than the sequences (" + std::to_string(steps) + ")");
  torch::Tensor q_online, q_target;
  {
    const policy::PrecisionScope precision(learning_.precision);
    const bool bf16 = precision.bfloat16();
    // The frames are stacked once, for both networks (in bfloat16 already
    // when the networks run in it: half the bytes to copy).
    const policy::StackedInput observations = online_->Stack(bf16 ? Bfloat16(batch.observations) : batch.observations);
    q_online = OnlineQ(observations, batch).transpose(0, 1).to(torch::kFloat);  // [B, T + 1, A]
    torch::NoGradGuard no_grad;
    // The target network burns in its own state: the whole sequence in one pass.
    const torch::Tensor features = target_->Encode(observations).view({steps + 1, b, model_.fc_size});
    q_target = target_->Head(target_->Recur(features, batch.initial_state).first).transpose(0, 1).to(torch::kFloat);
  }
  torch::Tensor targets;
  {
    torch::NoGradGuard no_grad;
    torch::Tensor values = BootstrapValues(q_online.detach(), q_target, learning_.double_q);
    if (learning_.value_rescaling) values = InverseValueRescale(values, learning_.rescaling_epsilon);
    targets = NStepTargets(batch.rewards * learning_.reward_scale, batch.discounts, batch.ends, values,
                           learning_.gamma, learning_.n_step);
    if (learning_.value_rescaling) targets = ValueRescale(targets, learning_.rescaling_epsilon);
  }
  Forward f;
  f.q_taken = q_online.index({Slice(), Slice(0, steps)}).gather(-1, batch.actions.unsqueeze(-1)).squeeze(-1);
  f.targets = targets;
  f.mask = LearnedSteps(batch, BurnInSteps(model_, learning_));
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

  const double learning_rate = learning_.LearningRateAt(updates_);
  static_cast<torch::optim::AdamOptions&>(optimizer_->param_groups()[0].options()).lr(learning_rate);
  optimizer_->zero_grad();
  loss.backward();
  const double grad_norm =
      torch::nn::utils::clip_grad_norm_(online_->parameters(), learning_.max_grad_norm);
  optimizer_->step();
  if (averaged_) {
    torch::NoGradGuard no_grad;
    const auto from = online_->parameters();
    auto to = averaged_->parameters();
    for (size_t i = 0; i < to.size(); ++i) to[i].lerp_(from[i], learning_.policy_averaging);
  }

  UpdateResult result;
  result.loss = loss.item<double>();
  result.grad_norm = grad_norm;
  result.learning_rate = learning_rate;
  result.learned_steps = static_cast<int64_t>(f.mask.sum().item<double>());
  result.mean_q = ((f.q_taken.detach() * f.mask).sum() / f.mask.sum().clamp_min(1)).item<double>();
  const torch::Tensor priorities = SequencePriorities(td.detach(), f.mask, learning_.priority_eta);
  result.priorities.assign(priorities.data_ptr<float>(), priorities.data_ptr<float>() + priorities.numel());
  result.update = ++updates_;
  if (updates_ % learning_.target_update_period == 0) {
    policy::CopyParameters(online_, target_);
    result.target_updated = true;
  }
  return result;
}

}  // namespace trackgym::learner
