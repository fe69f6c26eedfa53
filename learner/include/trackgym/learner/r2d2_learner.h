#pragma once
// R2d2Learner: trains the Q-network on batches of fixed-length sequences in
// the R2D2 way — the stored LSTM state at each sequence start, a burn-in
// prefix that only advances the state (no gradient, no loss), n-step
// double-Q (or plain DQN) targets from a target network copied every K
// updates, optional value rescaling, an importance-weighted Huber loss,
// gradient-norm clipping and Adam — and returns each sequence's new priority.
//
// One thread calls Update(); it uses `threads` intra-op LibTorch threads.
// Construction throws ConfigError for a bad config.

#include <torch/torch.h>

#include <cstdint>
#include <string>
#include <vector>

#include "trackgym/common/status.h"
#include "trackgym/learner/learner_config.h"
#include "trackgym/learner/q_network.h"

namespace trackgym::learner {

// B sequences of T steps: T + 1 observations (see QNetwork for layouts).
struct TrainingBatch {
  NetworkInput observations;
  torch::Tensor actions;       // [B, T] int64
  torch::Tensor rewards;       // [B, T] float
  torch::Tensor discounts;     // [B, T] 0 after a terminal step, else 1
  torch::Tensor ends;          // [B, T] 1 where the episode ended (terminated or truncated)
  torch::Tensor mask;          // [B, T] 1 for real steps, 0 for padding after the end
  RecurrentState initial_state;  // [B, L] stored at the first observation
  torch::Tensor is_weights;    // [B] importance-sampling weights (eq. 9), max 1
};

struct UpdateResult {
  double loss = 0;
  double mean_q = 0;        // mean Q(s_t, a_t) over learned steps
  double grad_norm = 0;     // before clipping
  std::vector<double> priorities;  // one per sequence
  int64_t update = 0;       // updates done, this one included
  bool target_updated = false;
};

class R2d2Learner {
 public:
  // Applies the learning config's algorithm preset to both configs first.
  R2d2Learner(ModelConfig model, LearningConfig learning);

  UpdateResult Update(const TrainingBatch& batch);

  // The per-sequence loss terms of Update() without changing anything:
  // TD errors [B, T − burn_in] over the learned steps.
  torch::Tensor TdErrors(const TrainingBatch& batch);

  QNetwork& online() { return online_; }
  const QNetwork& online() const { return online_; }
  const QNetwork& target() const { return target_; }
  const ModelConfig& model_config() const { return model_; }
  const LearningConfig& learning_config() const { return learning_; }
  int64_t updates() const { return updates_; }

  // Writes online and target nets, optimizer state, counters and configs
  // into directory `path`, atomically: files go to a temporary directory
  // with a MANIFEST (sizes and CRC-32s) written last, then it is renamed.
  Status SaveCheckpoint(const std::string& path) const;
  // Restores all of it; kDataLoss for a missing MANIFEST or a file that does
  // not match it, kInvalidArgument for another architecture. On error the
  // learner is unchanged.
  Status LoadCheckpoint(const std::string& path);

 private:
  struct Forward {
    torch::Tensor q_taken;  // [B, T'] with gradient
    torch::Tensor targets;  // [B, T']
    torch::Tensor mask;     // [B, T']
  };
  Forward Compute(const TrainingBatch& batch);

  ModelConfig model_;
  LearningConfig learning_;
  QNetwork online_{nullptr};
  QNetwork target_{nullptr};
  std::unique_ptr<torch::optim::Adam> optimizer_;
  int64_t updates_ = 0;
};

}  // namespace trackgym::learner
