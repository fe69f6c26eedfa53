#include "trackgym/actor/episode_target.h"

#include <random>

namespace trackgym::actor {

bool EpisodeTargetHovers(double hovering_target_share, uint64_t episode_seed) {
  if (hovering_target_share <= 0) return false;
  std::mt19937_64 rng(episode_seed ^ 0x3C96D2B75E0F1A84ull);
  return std::uniform_real_distribution<double>(0, 1)(rng) < hovering_target_share;
}

}  // namespace trackgym::actor
