#pragma once
// How long the rest of an experiment will take, from the pace of its done
// runs. Pure; thread-safe.

#include <cstdint>
#include <string>
#include <vector>

namespace trackgym::launcher {

struct PlannedRun {
  std::string stage;
  int64_t episodes = 0;
  bool done = false;
  // Its recorded training time; 0 when it has none (a run copied in, or one
  // trained before the time was recorded).
  double train_seconds = 0;
};

// Seconds the runs that are not done will take. Each is paced (seconds per
// episode) by the done runs of its own stage — a complex episode is longer
// than a basic one — or, when no run of its stage has a recorded time, by all
// the done runs that have one. 0 when no done run has a recorded time.
double RemainingExperimentSeconds(const std::vector<PlannedRun>& runs);

}  // namespace trackgym::launcher
