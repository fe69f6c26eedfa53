#pragma once
// The seeds of an actor's randomness, all derived from the run's
// actor.seed (`trackgym train --seed S`), so that two runs with the same seed
// play the same episodes from the same starts: the env's reset of each
// episode and the exploration's random stream. An actor restarted by the
// launcher begins its episode sequence again. Pure functions; thread-safe.

#include <cstdint>

namespace trackgym::actor {

// The env seed of actor `actor_id`'s episode number `episode_index` (0, 1, …).
uint64_t EpisodeSeed(uint64_t run_seed, int actor_id, uint64_t episode_index);

// The seed of actor `actor_id`'s exploration (ε draws and random actions).
uint64_t ExplorationSeed(uint64_t run_seed, int actor_id);

}  // namespace trackgym::actor
