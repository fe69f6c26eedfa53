#include "trackgym/policy/acting_policy.h"

namespace trackgym::policy {

ActingPolicy::ActingPolicy(const ModelConfig& model, uint64_t seed, const ExplorationOptions& exploration)
    : network_(model), exploration_(exploration, seed) {
  network_->eval();
}

ActResult ActingPolicy::Act(const NetworkInput& observation, const RecurrentState& state, double epsilon) {
  torch::InferenceMode inference;
  auto [q, next] = network_->forward(observation, state);
  const torch::Tensor q_row = q.reshape({-1}).contiguous();
  ActResult result;
  result.q_values.assign(q_row.data_ptr<float>(), q_row.data_ptr<float>() + q_row.numel());
  result.state = next;
  bool random = false;
  result.action = exploration_.Choose(static_cast<int>(q_row.argmax().item<int64_t>()),
                                      static_cast<int>(result.q_values.size()), epsilon, &random);
  result.greedy = !random;
  return result;
}

}  // namespace trackgym::policy
