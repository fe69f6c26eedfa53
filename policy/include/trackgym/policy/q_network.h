#pragma once
// QNetwork: the paper's CNN-LSTM Q-network on LibTorch (Fig. 5), and its
// variants (plain head, no LSTM, depth only).
//
// Inputs, for B sequences of S observations with K = frame_stack:
//   depth  [B, S + K − 1, H, W]     float in [0, 1] (metres / max depth)
//   rgb    [B, S + K − 1, 3, H, W]  float in [0, 1]; undefined without use_rgb
//   vector [B, S, V]                as measured; divided by config.vector_scale inside
// Observation s stacks frames s .. s + K − 1 of each stream (the K − 1 frames
// before the first observation are the history), so overlapping stacks are
// never stored twice. Output: Q-values [B, S, A] and the LSTM state after
// the last observation. Not thread-safe; one module per thread.
//
// forward() is the composition Stack → Encode → Recur → Head; the learner
// calls the parts itself, to stack a batch's frames once for both networks
// and to run the burn-in and the learned steps of one pass separately.

#include <torch/torch.h>

#include "trackgym/policy/model_config.h"

namespace trackgym::policy {

struct RecurrentState {
  torch::Tensor h;  // [B, L]; undefined without LSTM
  torch::Tensor c;
};

struct NetworkInput {
  torch::Tensor depth;
  torch::Tensor rgb;
  torch::Tensor vector;
};

// The frame stacks of B sequences of S observations, time-major: row s·B + b
// is observation s of sequence b, so observations [from, to) of every
// sequence are the contiguous rows [from·B, to·B).
struct StackedInput {
  torch::Tensor depth;   // [S·B, K, H, W], channels-last
  torch::Tensor rgb;     // [S·B, 3K, H, W], channels-last; undefined without use_rgb
  torch::Tensor vector;  // [S·B, V]; undefined without use_vector
  int64_t batch = 0;     // B
  int64_t steps = 0;     // S

  StackedInput Observations(int64_t from, int64_t to) const;
  // The rows `rows` (int64 [N]) as N sequences of one observation each.
  StackedInput Rows(const torch::Tensor& rows) const;
};

class QNetworkImpl : public torch::nn::Module {
 public:
  explicit QNetworkImpl(const ModelConfig& config);

  std::pair<torch::Tensor, RecurrentState> forward(const NetworkInput& input,
                                                   const RecurrentState& initial);
  // [B, S + K − 1, ...] streams → their frame stacks (one copy per stream).
  StackedInput Stack(const NetworkInput& input) const;
  // CNN branches, vector input and the fully connected layer: [S·B, fc_size].
  torch::Tensor Encode(const StackedInput& input);
  // The LSTM over time-major features [S, B, fc_size] from `initial`
  // (identity without LSTM): [S, B, lstm_size] and the state after step S.
  std::pair<torch::Tensor, RecurrentState> Recur(const torch::Tensor& features, const RecurrentState& initial);
  // Q-values [..., A] from recurrent features [..., lstm_size or fc_size].
  torch::Tensor Head(const torch::Tensor& features);

  // Zeros for `batch` sequences (undefined tensors without LSTM).
  RecurrentState InitialState(int64_t batch) const;

  const ModelConfig& config() const { return config_; }

 private:
  torch::nn::Sequential MakeBranch(int in_channels);

  ModelConfig config_;
  torch::Tensor vector_scale_;  // [V]; a constant of the config, not a parameter
  torch::nn::Sequential depth_branch_{nullptr};
  torch::nn::Sequential rgb_branch_{nullptr};
  torch::nn::Linear fc_{nullptr};
  torch::nn::LSTM lstm_{nullptr};
  torch::nn::Linear value_{nullptr};      // dueling: V(s)
  torch::nn::Linear advantage_{nullptr};  // dueling: A(s, a); plain head: Q(s, a)
};
TORCH_MODULE(QNetwork);

// Dueling aggregation, eq. (7): Q = V + A − mean_a A, the mean taken over
// the actions of each sample separately. value [..., 1], advantage [..., A].
torch::Tensor DuelingAggregate(const torch::Tensor& value, const torch::Tensor& advantage);

// Every parameter copied from `from` into `to` (same architecture).
void CopyParameters(const QNetwork& from, QNetwork& to);

}  // namespace trackgym::policy
