#include "trackgym/learner/sequence_targets.h"

#include "trackgym/common/check.h"

namespace trackgym::learner {

torch::Tensor BootstrapValues(const torch::Tensor& q_online, const torch::Tensor& q_target, bool double_q) {
  if (!double_q) return std::get<0>(q_target.max(-1));
  const torch::Tensor best = q_online.argmax(-1, /*keepdim=*/true);
  return q_target.gather(-1, best).squeeze(-1);
}

torch::Tensor NStepTargets(const torch::Tensor& rewards, const torch::Tensor& discounts,
                           const torch::Tensor& ends, const torch::Tensor& values, double gamma, int n) {
  const int64_t steps = rewards.size(1);
  TRACKGYM_CHECK(values.size(1) == steps + 1, "NStepTargets: values need T + 1 entries");
  const torch::Tensor ended = ends.to(torch::kBool);
  std::vector<torch::Tensor> targets;
  for (int64_t t = 0; t < steps; ++t) {
    torch::Tensor sum = torch::zeros_like(rewards.select(1, 0));
    torch::Tensor coefficient = torch::ones_like(sum);  // γ^k Π d
    torch::Tensor active = torch::ones_like(sum, torch::kBool);
    for (int k = 0; k < n && t + k < steps; ++k) {
      const int64_t j = t + k;
      sum = sum + active * coefficient * rewards.select(1, j);
      coefficient = coefficient * gamma * discounts.select(1, j);
      const torch::Tensor stop =
          active & (ended.select(1, j) | (k == n - 1 || j == steps - 1 ? torch::ones_like(active) : torch::zeros_like(active)));
      sum = sum + stop * coefficient * values.select(1, j + 1);
      active = active & ~stop;
    }
    targets.push_back(sum);
  }
  return torch::stack(targets, 1);
}

torch::Tensor SequencePriorities(const torch::Tensor& td_errors, const torch::Tensor& mask, double eta) {
  const torch::Tensor abs = td_errors.abs() * mask;
  const torch::Tensor count = mask.sum(1).clamp_min(1);
  return eta * std::get<0>(abs.max(1)) + (1 - eta) * abs.sum(1) / count;
}

torch::Tensor SequenceHuberLoss(const torch::Tensor& td_errors, const torch::Tensor& mask, double delta) {
  const torch::Tensor abs = td_errors.abs();
  const torch::Tensor quadratic = torch::clamp_max(abs, delta);
  const torch::Tensor loss = 0.5 * quadratic * quadratic + delta * (abs - quadratic);
  return (loss * mask).sum(1) / mask.sum(1).clamp_min(1);
}

}  // namespace trackgym::learner
