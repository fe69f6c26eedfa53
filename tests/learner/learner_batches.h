#pragma once
// Random sequence batches of the right shapes for learner tests.

#include "policy_inputs.h"
#include "trackgym/learner/r2d2_learner.h"

namespace trackgym::learner::testing {

using policy::testing::TinyModel;

inline LearningConfig TinyLearning() {
  LearningConfig l;
  l.algorithm = "custom";
  l.burn_in = 2;
  l.threads = 1;  // bit-exact comparisons
  l.learning_rate = 1e-3;
  return l;
}

inline TrainingBatch RandomBatch(const policy::ModelConfig& m, int64_t b, int64_t t, uint64_t seed) {
  torch::manual_seed(seed);
  TrainingBatch batch;
  batch.observations = policy::testing::RandomInput(m, b, t + 1);
  batch.actions = torch::randint(m.num_actions, {b, t}, torch::kLong);
  batch.rewards = torch::randn({b, t});
  batch.discounts = torch::ones({b, t});
  batch.ends = torch::zeros({b, t});
  batch.mask = torch::ones({b, t});
  batch.initial_state = policy::testing::RandomState(m, b);
  batch.is_weights = torch::ones({b});
  return batch;
}

}  // namespace trackgym::learner::testing
