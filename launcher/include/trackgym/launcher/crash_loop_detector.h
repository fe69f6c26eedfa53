#pragma once
// CrashLoopDetector: tells a server that keeps dying (a cause that restarting
// will not fix) from one killed now and then (an OOM kill, an operator, a
// chaos run): `max_exits` exits of one role within `window`.
//
// Called from one thread (the launcher's supervision loop). O(max_exits) per call.

#include <chrono>
#include <deque>
#include <map>
#include <string>

namespace trackgym::launcher {

class CrashLoopDetector {
 public:
  using Clock = std::chrono::steady_clock;
  CrashLoopDetector(int max_exits, std::chrono::seconds window);

  // Records an exit of `role` at `when` (not earlier than its last); true when
  // it is the `max_exits`-th within `window`.
  bool RecordExit(const std::string& role, Clock::time_point when);

  int max_exits() const { return max_exits_; }
  std::chrono::seconds window() const { return window_; }

 private:
  int max_exits_;
  std::chrono::seconds window_;
  std::map<std::string, std::deque<Clock::time_point>> exits_;
};

}  // namespace trackgym::launcher
