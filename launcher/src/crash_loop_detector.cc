#include "trackgym/launcher/crash_loop_detector.h"

#include "trackgym/common/check.h"

namespace trackgym::launcher {

CrashLoopDetector::CrashLoopDetector(int max_exits, std::chrono::seconds window)
    : max_exits_(max_exits), window_(window) {
  TRACKGYM_CHECK(max_exits_ > 0 && window_.count() > 0, "a crash loop needs a positive count and window");
}

bool CrashLoopDetector::RecordExit(const std::string& role, Clock::time_point when) {
  std::deque<Clock::time_point>& times = exits_[role];
  times.push_back(when);
  while (!times.empty() && when - times.front() >= window_) times.pop_front();
  while (static_cast<int>(times.size()) > max_exits_) times.pop_front();
  return static_cast<int>(times.size()) >= max_exits_;
}

}  // namespace trackgym::launcher
