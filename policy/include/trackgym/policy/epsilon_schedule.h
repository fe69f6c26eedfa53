#pragma once
// EpsilonSchedule: the exploration rate of one actor of N. Ape-X: ε_i =
// base^(1 + alpha·i/(N−1)), fixed per actor (a single actor gets base);
// linear: start → end over decay_steps of the actor's env steps; fixed:
// start. The options come from the run's `actor` section
// (actor::ActorConfig::epsilon_options). Immutable; thread-safe; O(1).

#include <cstdint>
#include <string>

namespace trackgym::policy {

struct EpsilonScheduleOptions {
  std::string kind = "apex";  // apex, linear or fixed
  double apex_base = 0.4;
  double apex_alpha = 7.0;
  double start = 1.0;
  double end = 0.05;
  int64_t decay_steps = 50000;
};

class EpsilonSchedule {
 public:
  EpsilonSchedule(const EpsilonScheduleOptions& options, int actor_index, int num_actors);
  double Value(int64_t env_steps) const;

 private:
  EpsilonScheduleOptions options_;
  double apex_epsilon_;
};

}  // namespace trackgym::policy
