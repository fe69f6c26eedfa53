#include "trackgym/actor/run_seeds.h"

namespace trackgym::actor {
namespace {

// SplitMix64's finaliser: nearby inputs give unrelated outputs.
uint64_t Mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

constexpr uint64_t kGolden = 0x9E3779B97F4A7C15ull;

}  // namespace

uint64_t EpisodeSeed(uint64_t run_seed, int actor_id, uint64_t episode_index) {
  return Mix(Mix(run_seed * kGolden + static_cast<uint64_t>(actor_id)) + episode_index * kGolden);
}

uint64_t ExplorationSeed(uint64_t run_seed, int actor_id) {
  return run_seed * 7919 + static_cast<uint64_t>(actor_id);
}

}  // namespace trackgym::actor
