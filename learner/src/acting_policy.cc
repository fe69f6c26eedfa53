#include "trackgym/learner/acting_policy.h"

namespace trackgym::learner {

ActingPolicy::ActingPolicy(const ModelConfig& model, uint64_t seed) : network_(model), rng_(seed) {
  network_->eval();
}

ActResult ActingPolicy::Act(const NetworkInput& observation, const RecurrentState& state, double epsilon) {
  torch::InferenceMode inference;
  auto [q, next] = network_->forward(observation, state);
  const torch::Tensor q_row = q.reshape({-1}).contiguous();
  ActResult result;
  result.q_values.assign(q_row.data_ptr<float>(), q_row.data_ptr<float>() + q_row.numel());
  result.state = next;
  const double draw = std::uniform_real_distribution<double>(0, 1)(rng_);
  if (draw < epsilon) {
    result.greedy = false;
    result.action = static_cast<int>(rng_() % result.q_values.size());
  } else {
    result.action = static_cast<int>(q_row.argmax().item<int64_t>());
  }
  return result;
}

}  // namespace trackgym::learner
