#pragma once
// Deadlines from periods given in seconds (config values), saturating: a
// period of 1e10 s or +inf ("never") must not overflow the clock's ticks
// into a time in the past. Pure; thread-safe.

#include <algorithm>
#include <chrono>

namespace trackgym {

// `from` + `seconds`, with `seconds` capped at ~31 years (and at 0 below).
inline std::chrono::steady_clock::time_point After(std::chrono::steady_clock::time_point from, double seconds) {
  constexpr double kLongest = 1e9;
  const double s = std::clamp(seconds, 0.0, kLongest);  // NaN is refused by every config's Validate()
  return from + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

// When a periodic checkpoint is first due: after the period, or after a
// minute if that is sooner, so that no run that lasted minutes loses
// everything it learned.
inline std::chrono::steady_clock::time_point FirstCheckpointAfter(std::chrono::steady_clock::time_point start,
                                                                  double period_s) {
  constexpr double kFirstCheckpointS = 60;
  return After(start, std::min(period_s, kFirstCheckpointS));
}

}  // namespace trackgym
