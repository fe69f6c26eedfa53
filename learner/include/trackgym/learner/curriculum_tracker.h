#pragma once
// CurriculumTracker: decides the curriculum level from episode results. The
// level rises by one (up to max_level) once `window` episodes were played at
// the current level and the success rate over the last `window` of them
// reaches the threshold; results from other levels (actors that had not yet
// switched) and rehearsals of another task (a held target) do not count
// towards the rate. With schedule.raise_by_episodes it also rises when
// the run's episode count reaches the next entry, whatever the success rate.
// One thread; O(1) per result.

#include <cstdint>
#include <deque>

#include "trackgym/learner/training_config.h"

namespace trackgym::learner {

class CurriculumTracker {
 public:
  // `episodes`: how many the run has played already (a resumed run); the
  // level starts at no less than the schedule gives for that count.
  CurriculumTracker(const CurriculumSchedule& schedule, int start_level, int max_level, uint64_t episodes = 0);

  // Returns true when this result raised the level. `of_the_task` false: an
  // episode of the run (raise_by_episodes counts it) that played another task
  // than the configured one (actor.hovering_target_share), so its success
  // says nothing about the level.
  bool Observe(bool success, int level_played, bool of_the_task = true);

  int level() const { return level_; }
  // Over the last `window` results at the current level (0 if none yet).
  double success_rate() const;
  uint64_t episodes() const { return episodes_; }

 private:
  // The lowest level raise_by_episodes allows after episodes_ episodes.
  int ScheduledLevel() const;

  CurriculumSchedule schedule_;
  int level_;
  int max_level_;
  std::deque<bool> recent_;
  uint64_t episodes_ = 0;
};

}  // namespace trackgym::learner
