#pragma once
// R2d2Learner: trains the Q-network on batches of fixed-length sequences in
// the R2D2 way — the stored LSTM state at each sequence start, a burn-in
// prefix that only advances the state (no gradient, no loss) unless the
// sequence starts at its episode's start (its zero state is exact, so every
// step is learned), n-step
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
#include "trackgym/policy/q_network.h"

namespace trackgym::learner {

// B sequences of T steps: T + 1 observations (see QNetwork for layouts).
struct TrainingBatch {
  policy::NetworkInput observations;
  torch::Tensor actions;       // [B, T] int64
  torch::Tensor rewards;       // [B, T] float
  torch::Tensor discounts;     // [B, T] 0 after a terminal step, else 1
  torch::Tensor ends;          // [B, T] 1 where the episode ended (terminated or truncated)
  torch::Tensor mask;          // [B, T] 1 for real steps, 0 for padding after the end
  policy::RecurrentState initial_state;  // [B, L] stored at the first observation
  torch::Tensor is_weights;    // [B] importance-sampling weights (eq. 9), max 1
  torch::Tensor starts_episode;  // [B] bool: o_0 is an episode's first observation; undefined: none
};

// The steps of `batch` that are in the loss [B, T] (float 0/1): real steps
// (mask) after the first `burn_in`, and every real step of a sequence that
// starts an episode.
torch::Tensor LearnedSteps(const TrainingBatch& batch, int burn_in);

struct UpdateResult {
  double loss = 0;
  double mean_q = 0;        // mean Q(s_t, a_t) over learned steps
  double grad_norm = 0;     // before clipping
  int64_t learned_steps = 0;  // steps in the loss (LearnedSteps)
  double learning_rate = 0;   // of this update
  std::vector<double> priorities;  // one per sequence
  int64_t update = 0;       // updates done, this one included
  bool target_updated = false;
};

class R2d2Learner {
 public:
  // Applies the learning config's algorithm preset to both configs first.
  R2d2Learner(policy::ModelConfig model, LearningConfig learning);

  UpdateResult Update(const TrainingBatch& batch);

  // The per-sequence loss terms of Update() without changing anything:
  // TD errors [B, T], 0 where a step is not learned (LearnedSteps).
  torch::Tensor TdErrors(const TrainingBatch& batch);

  policy::QNetwork& online() { return online_; }
  const policy::QNetwork& online() const { return online_; }
  const policy::QNetwork& target() const { return target_; }
  // What a checkpoint is evaluated with: the averaged weights with
  // learning.policy_averaging > 0, else the online ones.
  const policy::QNetwork& policy() const { return averaged_ ? averaged_ : online_; }
  const policy::ModelConfig& model_config() const { return model_; }
  const LearningConfig& learning_config() const { return learning_; }
  int64_t updates() const { return updates_; }

  // Writes online, target (and averaged) nets, optimizer state, counters and configs
  // into directory `path`, atomically: files go to a temporary directory
  // with a MANIFEST (sizes and CRC-32s) written last, then it is renamed.
  Status SaveCheckpoint(const std::string& path) const;
  // Restores all of it; kDataLoss for a missing MANIFEST or a file that does
  // not match it, kInvalidArgument for another architecture. On error the
  // learner is unchanged.
  Status LoadCheckpoint(const std::string& path);
  // Transfer: only the network weights of the checkpoint at `path`, the
  // optimizer, the update count and the rest stay as they are. The policy the
  // checkpoint is evaluated with (its averaged network, else its online one)
  // becomes the online network and the average; the target is the same
  // network, or the checkpoint's target when it has no average.
  // kInvalidArgument naming both networks' shapes when they differ.
  Status LoadWeights(const std::string& path);

 private:
  struct Forward {
    torch::Tensor q_taken;  // [B, T] with gradient
    torch::Tensor targets;  // [B, T]
    torch::Tensor mask;     // [B, T]: LearnedSteps
  };
  Forward Compute(const TrainingBatch& batch);
  // Online Q-values [T + 1, B, A] of the stacked observations.
  torch::Tensor OnlineQ(const policy::StackedInput& observations, const TrainingBatch& batch);

  policy::ModelConfig model_;
  LearningConfig learning_;
  policy::QNetwork online_{nullptr};
  policy::QNetwork target_{nullptr};
  policy::QNetwork averaged_{nullptr};  // only with policy_averaging > 0
  std::unique_ptr<torch::optim::Adam> optimizer_;
  int64_t updates_ = 0;
};

}  // namespace trackgym::learner
