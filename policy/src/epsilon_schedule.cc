#include "trackgym/policy/epsilon_schedule.h"

#include <algorithm>
#include <cmath>

namespace trackgym::policy {

EpsilonSchedule::EpsilonSchedule(const EpsilonScheduleOptions& options, int actor_index, int num_actors)
    : options_(options) {
  const double position = num_actors > 1 ? static_cast<double>(actor_index) / (num_actors - 1) : 0.0;
  apex_epsilon_ = std::pow(options.apex_base, 1.0 + options.apex_alpha * position);
}

double EpsilonSchedule::Value(int64_t env_steps) const {
  if (options_.kind == "apex") return apex_epsilon_;
  if (options_.kind == "fixed") return options_.start;
  const double progress =
      std::min(1.0, static_cast<double>(env_steps) / static_cast<double>(options_.decay_steps));
  return options_.start + (options_.end - options_.start) * progress;
}

}  // namespace trackgym::policy
