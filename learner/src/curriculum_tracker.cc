#include "trackgym/learner/curriculum_tracker.h"

#include <algorithm>

namespace trackgym::learner {

CurriculumTracker::CurriculumTracker(const CurriculumSchedule& schedule, int start_level, int max_level)
    : schedule_(schedule), level_(std::min(start_level, max_level)), max_level_(max_level) {}

bool CurriculumTracker::Observe(bool success, int level_played) {
  ++episodes_;
  if (level_played != level_) return false;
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
