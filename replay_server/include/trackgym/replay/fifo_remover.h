#pragma once
// FifoRemover: which item a full table evicts — the oldest inserted. O(1)
// amortised per operation (deleted keys are skipped lazily). Not
// thread-safe: the table locks.

#include <cstdint>
#include <deque>
#include <optional>
#include <unordered_set>

namespace trackgym::replay {

class FifoRemover {
 public:
  void Insert(uint64_t key) {
    order_.push_back(key);
    live_.insert(key);
  }
  void Delete(uint64_t key) { live_.erase(key); }
  // The oldest live key, removed from the remover; nullopt when empty.
  std::optional<uint64_t> PopOldest() {
    while (!order_.empty()) {
      const uint64_t key = order_.front();
      order_.pop_front();
      if (live_.erase(key)) return key;
    }
    return std::nullopt;
  }

 private:
  std::deque<uint64_t> order_;
  std::unordered_set<uint64_t> live_;
};

}  // namespace trackgym::replay
