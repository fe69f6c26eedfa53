#pragma once
// BoundedQueue: a FIFO with a fixed capacity shared by producer and consumer
// threads. Any thread may call any method.
//
// TryPush never blocks; Pop blocks up to a timeout. Close() wakes every
// waiter: afterwards pushes fail and Pop drains what is left, then reports
// kUnavailable. All operations are O(1).

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include "trackgym/common/status.h"

namespace trackgym {

template <typename T>
class BoundedQueue {
 public:
  explicit BoundedQueue(size_t capacity) : capacity_(capacity) {}

  size_t capacity() const { return capacity_; }

  size_t size() const {
    std::lock_guard<std::mutex> lock(mu_);
    return items_.size();
  }

  bool full() const {
    std::lock_guard<std::mutex> lock(mu_);
    return items_.size() >= capacity_;
  }

  // Adds `item` if there is room and the queue is open; false otherwise
  // (the item is then left untouched).
  bool TryPush(T&& item) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (closed_ || items_.size() >= capacity_) return false;
      items_.push_back(std::move(item));
    }
    not_empty_.notify_one();
    return true;
  }

  // Blocks until an item is available (kOk), the timeout passes (kTimeout)
  // or the queue is closed and empty (kUnavailable).
  Status Pop(std::chrono::nanoseconds timeout, T* out) {
    std::unique_lock<std::mutex> lock(mu_);
    const auto ready = [&] { return closed_ || !items_.empty(); };
    // A zero-timeout poll (an actor checks for weights every step) must not
    // enter the kernel: wait_for would still make a futex call.
    if (!ready() && (timeout <= std::chrono::nanoseconds::zero() || !not_empty_.wait_for(lock, timeout, ready))) {
      return Status::Timeout("queue empty");
    }
    if (items_.empty()) return Status::Unavailable("queue closed");
    *out = std::move(items_.front());
    items_.pop_front();
    return Status::Ok();
  }

  void Close() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      closed_ = true;
    }
    not_empty_.notify_all();
  }

  bool closed() const {
    std::lock_guard<std::mutex> lock(mu_);
    return closed_;
  }

 private:
  const size_t capacity_;
  mutable std::mutex mu_;
  std::condition_variable not_empty_;
  std::deque<T> items_;
  bool closed_ = false;
};

}  // namespace trackgym
