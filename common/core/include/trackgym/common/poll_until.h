#pragma once
// PollUntil: waits for a condition that nothing signals (e.g. DDS match
// counts), checking every `interval` until `timeout`. Returns whether it held.

#include <chrono>
#include <thread>

namespace trackgym {

template <typename Condition>
bool PollUntil(Condition&& condition, std::chrono::milliseconds timeout,
               std::chrono::milliseconds interval = std::chrono::milliseconds(10)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(interval);
  }
  return true;
}

}  // namespace trackgym
