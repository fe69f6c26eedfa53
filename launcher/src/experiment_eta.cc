#include "trackgym/launcher/experiment_eta.h"

#include <map>

namespace trackgym::launcher {
namespace {

struct Pace {
  double seconds = 0;
  double episodes = 0;
  void Add(const PlannedRun& run) {
    seconds += run.train_seconds;
    episodes += static_cast<double>(run.episodes);
  }
  double SecondsPerEpisode() const { return seconds / episodes; }
};

}  // namespace

double RemainingExperimentSeconds(const std::vector<PlannedRun>& runs) {
  Pace overall;
  std::map<std::string, Pace> by_stage;
  for (const PlannedRun& run : runs) {
    if (!run.done || run.train_seconds <= 0 || run.episodes <= 0) continue;
    overall.Add(run);
    by_stage[run.stage].Add(run);
  }
  if (overall.episodes == 0) return 0;
  double remaining = 0;
  for (const PlannedRun& run : runs) {
    if (run.done) continue;
    const auto stage = by_stage.find(run.stage);
    const Pace& pace = stage != by_stage.end() ? stage->second : overall;
    remaining += static_cast<double>(run.episodes) * pace.SecondsPerEpisode();
  }
  return remaining;
}

}  // namespace trackgym::launcher
