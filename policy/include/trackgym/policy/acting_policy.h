#pragma once
// ActingPolicy: an actor's local copy of the Q-network and its exploring
// choice of action (ε-greedy or εz-greedy, see exploration.h), one
// observation at a time (batch 1). Call from one thread; an actor process
// sets policy::SetComputeThreads(1) (libtorch_settings.h).

#include <cstdint>
#include <vector>

#include "trackgym/common/status.h"
#include "trackgym/policy/exploration.h"
#include "trackgym/policy/q_network.h"
#include "trackgym/policy/network_weights.h"

namespace trackgym::policy {

struct ActResult {
  int action = 0;
  bool greedy = true;           // false: exploration chose the action
  std::vector<float> q_values;  // one per action
  RecurrentState state;         // after this observation
};

class ActingPolicy {
 public:
  ActingPolicy(const ModelConfig& model, uint64_t seed, const ExplorationOptions& exploration = {});

  Status LoadWeights(const WeightsBlob& blob) { return ImportWeights(blob, network_); }
  RecurrentState InitialState() const { return network_->InitialState(1); }
  // At each episode start: ends an exploratory run of held actions.
  void BeginEpisode() { exploration_.Reset(); }

  // `observation`: one observation with its frame history — depth [1, K, H, W],
  // rgb [1, K, 3, H, W], vector [1, 1, V] (see QNetwork).
  ActResult Act(const NetworkInput& observation, const RecurrentState& state, double epsilon);

  QNetwork& network() { return network_; }

 private:
  QNetwork network_;
  Exploration exploration_;
};

}  // namespace trackgym::policy
