#include "trackgym/sim/episode_tally.h"

#include <limits>

namespace trackgym::sim {

void EpisodeTally::Add(const StepInfo& last) {
  ++episodes;
  total_return += last.episode_return;
  ++endings[static_cast<size_t>(last.termination)];
  if (last.termination == Termination::kIntercepted) steps_in_successes += last.step;
}

double EpisodeTally::mean_interception_steps() const {
  return successes() ? static_cast<double>(steps_in_successes) / successes() : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace trackgym::sim
