#include "trackgym/replay/rate_limiter.h"

namespace trackgym::replay {

RateLimiter::RateLimiter(const RateLimiterConfig& config)
    : config_(config),
      min_diff_(config.samples_per_insert * static_cast<double>(config.min_size_to_sample) - config.error_buffer),
      max_diff_(config.samples_per_insert * static_cast<double>(config.min_size_to_sample) + config.error_buffer) {}

bool RateLimiter::CanInsert() const {
  return inserts_ < config_.min_size_to_sample || Diff() + config_.samples_per_insert <= max_diff_;
}

bool RateLimiter::CanSample() const {
  return inserts_ >= config_.min_size_to_sample && Diff() - 1.0 >= min_diff_;
}

Status RateLimiter::AwaitCanInsert(std::unique_lock<std::mutex>& lock, std::chrono::nanoseconds timeout) {
  if (!can_insert_.wait_for(lock, timeout, [&] { return cancelled_ || CanInsert(); })) {
    return Status::Timeout("insert waits for the learner to sample (samples-per-insert limit)");
  }
  return cancelled_ ? Status::Unavailable("replay table shutting down") : Status::Ok();
}

Status RateLimiter::AwaitCanSample(std::unique_lock<std::mutex>& lock, std::chrono::nanoseconds timeout) {
  if (!can_sample_.wait_for(lock, timeout, [&] { return cancelled_ || CanSample(); })) {
    return Status::Timeout("sample waits for actors to insert (min size or samples-per-insert limit)");
  }
  return cancelled_ ? Status::Unavailable("replay table shutting down") : Status::Ok();
}

void RateLimiter::Inserted() {
  ++inserts_;
  can_sample_.notify_all();
}

void RateLimiter::Sampled() {
  ++samples_;
  can_insert_.notify_all();
}

void RateLimiter::Cancel() {
  cancelled_ = true;
  can_insert_.notify_all();
  can_sample_.notify_all();
}

void RateLimiter::Reset(int64_t inserts, int64_t samples) {
  inserts_ = inserts;
  samples_ = samples;
  can_insert_.notify_all();
  can_sample_.notify_all();
}

}  // namespace trackgym::replay
