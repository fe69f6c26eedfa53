#pragma once
// The math of R2D2-style sequence learning, as pure tensor functions (no
// networks), so that each equation can be checked by hand.

#include <torch/torch.h>

#include "trackgym/learner/value_rescaling.h"

namespace trackgym::learner {

// Bootstrap values V(s_j) for j = 0..T from Q-values [B, T+1, A]:
// double Q: Q_target(s_j, argmax_a Q_online(s_j, a)); plain DQN: max_a Q_target(s_j, a).
torch::Tensor BootstrapValues(const torch::Tensor& q_online, const torch::Tensor& q_target, bool double_q);

// n-step targets [B, T] for steps t = 0..T−1:
//   y_t = Σ_{k<m} γ^k (Π_{i<k} d_{t+i}) r_{t+k} + γ^m (Π_{i<m} d_{t+i}) V(s_{t+m})
// with m = min(n, steps to the first episode end inclusive, T − t): the sum
// never crosses an episode end (ends[t] = terminated or truncated), a
// terminal step's discount d = 0 stops bootstrapping, a truncation (d = 1)
// bootstraps from its final observation. rewards, discounts, ends: [B, T];
// values: [B, T+1] (already InverseValueRescale'd when rescaling is on).
torch::Tensor NStepTargets(const torch::Tensor& rewards, const torch::Tensor& discounts,
                           const torch::Tensor& ends, const torch::Tensor& values, double gamma, int n);

// Per-sequence priorities [B] from TD errors [B, T] over valid steps (mask 1):
// η max|δ| + (1 − η) mean|δ|.
torch::Tensor SequencePriorities(const torch::Tensor& td_errors, const torch::Tensor& mask, double eta);

// Per-sequence Huber loss [B]: mean over valid steps.
torch::Tensor SequenceHuberLoss(const torch::Tensor& td_errors, const torch::Tensor& mask, double delta);

}  // namespace trackgym::learner
