#include "trackgym/learner/curriculum_tracker.h"

#include <algorithm>

namespace trackgym::learner {

CurriculumTracker::CurriculumTracker(const CurriculumSchedule& schedule, int start_level, int max_level,
                                     uint64_t episodes)
    : schedule_(schedule), level_(std::min(start_level, max_level)), max_level_(max_level), episodes_(episodes) {
  level_ = std::max(level_, ScheduledLevel());
}

int CurriculumTracker::ScheduledLevel() const {
  if (!schedule_.enabled) return 0;
  const auto& marks = schedule_.raise_by_episodes;
  const auto reached = std::upper_bound(marks.begin(), marks.end(), static_cast<int64_t>(episodes_)) - marks.begin();
  return std::min(static_cast<int>(reached), max_level_);
}

bool CurriculumTracker::Observe(bool success, int level_played, bool of_the_task) {
  ++episodes_;
  if (const int scheduled = ScheduledLevel(); scheduled > level_) {
    level_ = scheduled;
    recent_.clear();
    return true;
  }
  if (level_played != level_ || !of_the_task) return false;
  recent_.push_back(success);
  if (static_cast<int>(recent_.size()) > schedule_.window) recent_.pop_front();
  if (!schedule_.enabled || level_ >= max_level_ || static_cast<int>(recent_.size()) < schedule_.window ||
      success_rate() < schedule_.success_threshold) {
    return false;
  }
  ++level_;
  recent_.clear();
  return true;
}

double CurriculumTracker::success_rate() const {
  if (recent_.empty()) return 0;
  return static_cast<double>(std::count(recent_.begin(), recent_.end(), true)) / static_cast<double>(recent_.size());
}

}  // namespace trackgym::learner
