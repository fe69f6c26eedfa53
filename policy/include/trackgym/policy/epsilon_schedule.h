#pragma once
// EpsilonSchedule: the exploration rate of one actor (ActorConfig's
// epsilon_schedule). Ape-X: ε_i = base^(1 + alpha·i/(N−1)), fixed per actor
// (a single actor gets base); linear: epsilon_start → epsilon_end over
// epsilon_decay_steps of the actor's env steps; fixed: epsilon_start.

#include <cstdint>

#include "trackgym/actor/actor_config.h"

namespace trackgym::actor {

class EpsilonSchedule {
 public:
  EpsilonSchedule(const ActorConfig& config, int actor_index, int num_actors);
  double Value(int64_t env_steps) const;

 private:
  ActorConfig config_;
  double apex_epsilon_;
};

}  // namespace trackgym::actor
