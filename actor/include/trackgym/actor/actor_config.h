#pragma once
// ActorConfig: how an actor process turns its episodes into experience (the
// `actor` section of a run's YAML file). No LibTorch here.

#include <cstdint>
#include <string>

#include "trackgym/policy/epsilon_schedule.h"
#include "trackgym/policy/exploration.h"

namespace trackgym::actor {

struct ActorConfig {
  // Fixed-length sequences of T steps, a new one every `sequence_period`
  // steps (overlap T − period), plus one ending at each episode's end.
  int sequence_length = 12;
  int sequence_period = 6;
  // Exploration: "apex" gives actor i of N ε_i = base^(1 + alpha·i/(N−1))
  // (Ape-X); "linear" anneals every actor from epsilon_start to epsilon_end
  // over epsilon_decay_steps of its own env steps; "fixed" uses epsilon_start.
  std::string epsilon_schedule = "apex";
  double apex_base = 0.4;
  double apex_alpha = 7.0;
  double epsilon_start = 1.0;
  double epsilon_end = 0.05;
  int64_t epsilon_decay_steps = 50000;
  // εz-greedy (Dabney et al. 2021): an exploratory action is held for
  // n ~ zeta(exploration_duration_exponent) steps, n <= this; 1 = ε-greedy.
  int exploration_max_duration = 1;
  double exploration_duration_exponent = 2.0;
  double wait_for_weights_s = 120;  // before the first episode; then act on what arrived
  double status_period_s = 1.0;
  uint64_t seed = 1;                // actor i seeds its episodes from seed and i
  int zstd_level = 1;               // experience frames on the wire
  // Above curriculum level 0, this share of episodes is played at an easier
  // level, uniformly from those below the current one (episode_level.h).
  double lower_level_share = 0.0;
  // This share of episodes has a hovering target whatever
  // env.target.behavior says (episode_target.h).
  double hovering_target_share = 0.0;

  template <typename A> void Serialize(A* a) {
    a->Visit("sequence_length", &sequence_length);
    a->Visit("sequence_period", &sequence_period);
    a->Visit("epsilon_schedule", &epsilon_schedule);
    a->Visit("apex_base", &apex_base);
    a->Visit("apex_alpha", &apex_alpha);
    a->Visit("epsilon_start", &epsilon_start);
    a->Visit("epsilon_end", &epsilon_end);
    a->Visit("epsilon_decay_steps", &epsilon_decay_steps);
    a->Visit("exploration_max_duration", &exploration_max_duration);
    a->Visit("exploration_duration_exponent", &exploration_duration_exponent);
    a->Visit("wait_for_weights_s", &wait_for_weights_s);
    a->Visit("status_period_s", &status_period_s);
    a->Visit("seed", &seed);
    a->Visit("zstd_level", &zstd_level);
    a->Visit("lower_level_share", &lower_level_share);
    a->Visit("hovering_target_share", &hovering_target_share);
  }
  void Validate() const;

  policy::EpsilonScheduleOptions epsilon_options() const {
    return {epsilon_schedule, apex_base, apex_alpha, epsilon_start, epsilon_end, epsilon_decay_steps};
  }
  policy::ExplorationOptions exploration_options() const {
    return {exploration_max_duration, exploration_duration_exponent};
  }
};

}  // namespace trackgym::actor
