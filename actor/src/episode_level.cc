#include "trackgym/actor/episode_level.h"

#include <random>

namespace trackgym::actor {

int EpisodeLevel(int current_level, double lower_level_share, uint64_t episode_seed) {
  if (current_level <= 0 || lower_level_share <= 0) return current_level;
  // Its own stream: the env seeds its generator with episode_seed itself.
  std::mt19937_64 rng(episode_seed ^ 0xA5C3E1F00F1E3C5Aull);
  if (std::uniform_real_distribution<double>(0, 1)(rng) >= lower_level_share) return current_level;
  return std::uniform_int_distribution<int>(0, current_level - 1)(rng);
}

}  // namespace trackgym::actor
