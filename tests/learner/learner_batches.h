#pragma once
// Random sequence batches of the right shapes for learner tests.

#include "trackgym/learner/r2d2_learner.h"

namespace trackgym::learner::testing {

inline ModelConfig TinyModel() {
  ModelConfig m;
  m.height = 12;
  m.width = 16;
  m.conv_channels = {4, 8};
  m.conv_kernels = {3, 3};
  m.conv_strides = {2, 1};
  m.fc_size = 16;
  m.lstm_size = 8;
  return m;
}

inline LearningConfig TinyLearning() {
  LearningConfig l;
  l.algorithm = "custom";
  l.burn_in = 2;
  l.threads = 1;  // bit-exact comparisons
  l.learning_rate = 1e-3;
  return l;
}

inline TrainingBatch RandomBatch(const ModelConfig& m, int64_t b, int64_t t, uint64_t seed) {
  torch::manual_seed(seed);
  TrainingBatch batch;
  const int64_t frames = t + 1 + m.frame_stack - 1;
  batch.observations.depth = torch::rand({b, frames, m.height, m.width});
  if (m.use_rgb) batch.observations.rgb = torch::rand({b, frames, 3, m.height, m.width});
  if (m.use_vector) batch.observations.vector = torch::randn({b, t + 1, m.vector_dim});
  batch.actions = torch::randint(m.num_actions, {b, t}, torch::kLong);
  batch.rewards = torch::randn({b, t});
  batch.discounts = torch::ones({b, t});
  batch.ends = torch::zeros({b, t});
  batch.mask = torch::ones({b, t});
  if (m.lstm_size > 0) {
    batch.initial_state.h = 0.1 * torch::randn({b, m.lstm_size});
    batch.initial_state.c = 0.1 * torch::randn({b, m.lstm_size});
  }
  batch.is_weights = torch::ones({b});
  return batch;
}

}  // namespace trackgym::learner::testing
