#pragma once
// EpisodeTally: finished episodes in the columns of the paper's Table I —
// success %, mean interception steps over the successful episodes, mean
// episode reward — and how the others ended. Used for learned policies
// (trackgym eval, checkpoint evaluations) and baselines (trackgym-sim) alike.
// A value type; O(1) per episode.

#include <array>
#include <cstdint>

#include "trackgym/common/wire_enums.h"
#include "trackgym/sim/drone_env.h"

namespace trackgym::sim {

struct EpisodeTally {
  int episodes = 0;
  int64_t steps_in_successes = 0;
  double total_return = 0;
  // Episodes by how they ended (indexed by Termination); a success is an
  // interception, and the other endings say why the failures failed.
  std::array<int, kMaxTermination + 1> endings{};

  // Counts an episode by its last step's info.
  void Add(const StepInfo& last);

  int ended(Termination how) const { return endings[static_cast<size_t>(how)]; }
  int successes() const { return ended(Termination::kIntercepted); }
  double success_rate() const { return episodes ? static_cast<double>(successes()) / episodes : 0.0; }
  // NaN without a successful episode.
  double mean_interception_steps() const;
  double mean_return() const { return episodes ? total_return / episodes : 0.0; }
};

}  // namespace trackgym::sim
