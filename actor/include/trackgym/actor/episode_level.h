#pragma once
// The curriculum level an actor plays its next episode at. The curriculum
// (learner/curriculum_tracker.h) sets the current level; with
// actor.lower_level_share > 0 that share of episodes rehearses an easier
// level, drawn uniformly from [0, current − 1], so that the replay keeps
// successes of the levels already learned while the current one is failing
// (without it, training on the new level unlearned level 0: docs/table1.md).
// Pure; thread-safe.

#include <cstdint>

namespace trackgym::actor {

// Deterministic in `episode_seed`: two runs with the same seed play the same
// levels. At level 0, or with a share of 0, always `current_level`.
int EpisodeLevel(int current_level, double lower_level_share, uint64_t episode_seed);

}  // namespace trackgym::actor
