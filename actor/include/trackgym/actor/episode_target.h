#pragma once
// Whether an actor's next episode has a hovering target. With
// actor.hovering_target_share > 0 that share of episodes holds the target at
// its start whatever env.target.behavior says (DroneEnv::set_target_hovers),
// so that a stage whose target moves still rehearses pursuing one that does
// not come to the agent: over a moving target alone the complex stage
// learned to wait for it and scored 2% over a hovering one
// (docs/table1.md, session 38). Evaluations play the task as configured.
// Pure; thread-safe.

#include <cstdint>

namespace trackgym::actor {

// Deterministic in `episode_seed`, and drawn apart from EpisodeLevel's draw
// and the env's own generator. Share 0: never; 1: always.
bool EpisodeTargetHovers(double hovering_target_share, uint64_t episode_seed);

}  // namespace trackgym::actor
