#include "trackgym/actor/epsilon_schedule.h"

#include <algorithm>
#include <cmath>

namespace trackgym::actor {

EpsilonSchedule::EpsilonSchedule(const ActorConfig& config, int actor_index, int num_actors)
    : config_(config) {
  const double position = num_actors > 1 ? static_cast<double>(actor_index) / (num_actors - 1) : 0.0;
  apex_epsilon_ = std::pow(config.apex_base, 1.0 + config.apex_alpha * position);
}

double EpsilonSchedule::Value(int64_t env_steps) const {
  if (config_.epsilon_schedule == "apex") return apex_epsilon_;
  if (config_.epsilon_schedule == "fixed") return config_.epsilon_start;
  const double progress =
      std::min(1.0, static_cast<double>(env_steps) / static_cast<double>(config_.epsilon_decay_steps));
  return config_.epsilon_start + (config_.epsilon_end - config_.epsilon_start) * progress;
}

}  // namespace trackgym::actor
