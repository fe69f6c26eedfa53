#pragma once
// RateLimiter: Reverb's SampleToInsertRatio. With spi samples per insert,
// diff = inserts · spi − samples must stay within
//   [spi · min_size − error_buffer, spi · min_size + error_buffer]:
// sampling waits when the learner runs ahead of the actors, inserting waits
// when the actors run ahead — except that inserts below min_size never wait
// and nothing is sampled before min_size items were inserted.
//
// Await* block up to a timeout (kTimeout) and return kUnavailable once
// Cancel() was called; Cancel() wakes every waiter. The caller holds `mu`
// (the table's mutex) when calling any method. Thread-safe under that lock.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "trackgym/common/status.h"

namespace trackgym::replay {

struct RateLimiterConfig {
  double samples_per_insert = 4.0;
  int64_t min_size_to_sample = 100;
  double error_buffer = 400.0;  // in samples; large = loose coupling
};

class RateLimiter {
 public:
  explicit RateLimiter(const RateLimiterConfig& config);

  bool CanInsert() const;
  bool CanSample() const;
  Status AwaitCanInsert(std::unique_lock<std::mutex>& lock, std::chrono::nanoseconds timeout);
  Status AwaitCanSample(std::unique_lock<std::mutex>& lock, std::chrono::nanoseconds timeout);
  void Inserted();   // call after each insert
  void Sampled();    // call after each sampled item
  void Cancel();

  int64_t inserts() const { return inserts_; }
  int64_t samples() const { return samples_; }
  // Restores counters (checkpoint restore).
  void Reset(int64_t inserts, int64_t samples);

 private:
  double Diff() const { return static_cast<double>(inserts_) * config_.samples_per_insert - static_cast<double>(samples_); }

  RateLimiterConfig config_;
  double min_diff_, max_diff_;
  int64_t inserts_ = 0;
  int64_t samples_ = 0;
  bool cancelled_ = false;
  std::condition_variable can_insert_;
  std::condition_variable can_sample_;
};

}  // namespace trackgym::replay
