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

#include <torch/torch.h>

#include "trackgym/learner/learner_config.h"

namespace trackgym::learner {

struct RecurrentState {
  torch::Tensor h;  // [B, L]; undefined without LSTM
  torch::Tensor c;
};

struct NetworkInput {
  torch::Tensor depth;
  torch::Tensor rgb;
  torch::Tensor vector;
};

class QNetworkImpl : public torch::nn::Module {
 public:
  explicit QNetworkImpl(const ModelConfig& config);

  std::pair<torch::Tensor, RecurrentState> forward(const NetworkInput& input,
                                                   const RecurrentState& initial);
  // Zeros for `batch` sequences (undefined tensors without LSTM).
  RecurrentState InitialState(int64_t batch) const;

  const ModelConfig& config() const { return config_; }

 private:
  torch::nn::Sequential MakeBranch(int in_channels);
  // [B, S + K − 1, C, H, W] → [B·S, K·C, H, W]
  torch::Tensor Stack(const torch::Tensor& frames, int64_t steps) const;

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

}  // namespace trackgym::learner
