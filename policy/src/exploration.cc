#include "trackgym/policy/exploration.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace trackgym::policy {

namespace {

std::discrete_distribution<int> ZetaDurations(const ExplorationOptions& options) {
  if (options.max_duration < 1) {
    throw std::invalid_argument("exploration max_duration " + std::to_string(options.max_duration) +
                                " must be >= 1");
  }
  if (!(options.duration_exponent > 0)) {
    throw std::invalid_argument("exploration duration_exponent must be > 0");
  }
  std::vector<double> weights;
  for (int n = 1; n <= options.max_duration; ++n) weights.push_back(std::pow(n, -options.duration_exponent));
  return std::discrete_distribution<int>(weights.begin(), weights.end());
}

}  // namespace

Exploration::Exploration(const ExplorationOptions& options, uint64_t seed)
    : rng_(seed), duration_minus_one_(ZetaDurations(options)) {}

int Exploration::Choose(int greedy_action, int num_actions, double epsilon, bool* random) {
  *random = false;
  if (epsilon <= 0) return greedy_action;
  if (remaining_ > 0) {
    --remaining_;
    *random = true;
    return held_action_;
  }
  const double draw = std::uniform_real_distribution<double>(0, 1)(rng_);
  if (draw >= epsilon) return greedy_action;
  *random = true;
  held_action_ = static_cast<int>(rng_() % static_cast<uint64_t>(num_actions));
  remaining_ = duration_minus_one_(rng_);
  return held_action_;
}

}  // namespace trackgym::policy
