#pragma once
// Exploration: which action an actor takes, given the greedy one.
//
// ε-greedy, or with max_duration > 1 εz-greedy (Dabney, Ostrovski & Barreto,
// "Temporally-Extended ε-Greedy Exploration", ICLR 2021): when no exploratory
// run is in progress, with probability ε a uniformly random action is chosen
// and then held for n steps, n ~ zeta(μ) truncated at max_duration
// (P(n) ∝ n^−μ, n = 1..max_duration). One-step ε-greedy rarely chains the
// two or three turns that bring an off-axis target ahead; a held action does.
//
// ε = 0 always returns the greedy action and leaves a run in progress alone
// (an actor's bootstrap evaluation at a truncation does not consume it).
// Reset() at each episode start. Not thread-safe; O(1) per call, O(max_duration)
// to construct.

#include <cstdint>
#include <random>

namespace trackgym::policy {

struct ExplorationOptions {
  int max_duration = 1;            // 1: plain ε-greedy
  double duration_exponent = 2.0;  // μ; Dabney et al. use 2
};

class Exploration {
 public:
  Exploration(const ExplorationOptions& options, uint64_t seed);  // throws std::invalid_argument

  // Sets *random to whether the action returned is exploratory.
  int Choose(int greedy_action, int num_actions, double epsilon, bool* random);
  void Reset() { remaining_ = 0; }

 private:
  std::mt19937_64 rng_;
  std::discrete_distribution<int> duration_minus_one_;  // n − 1
  int held_action_ = 0;
  int remaining_ = 0;  // steps the held action still has after this one
};

}  // namespace trackgym::policy
