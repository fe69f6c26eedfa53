#pragma once
// SumTree: a binary tree of non-negative values over slots 0..capacity−1
// whose inner nodes hold the sums of their children, for sampling a slot
// with probability value / total. Set and Find are O(log capacity); the
// capacity doubles when a slot beyond it is set (amortised O(1) per slot).
// Not thread-safe: the owning table locks.

#include <cstddef>
#include <vector>

namespace trackgym::replay {

class SumTree {
 public:
  explicit SumTree(size_t initial_capacity = 1024);

  void Set(size_t slot, double value);
  double Get(size_t slot) const { return slot < capacity_ ? nodes_[capacity_ + slot] : 0.0; }
  double total() const { return nodes_[1]; }
  size_t capacity() const { return capacity_; }

  // The slot whose prefix-sum interval holds `mass` (0 <= mass < total()).
  size_t Find(double mass) const;

 private:
  void Grow(size_t min_capacity);

  size_t capacity_;            // a power of two; leaves live at [capacity_, 2·capacity_)
  std::vector<double> nodes_;  // 1-based heap layout; nodes_[0] unused
};

}  // namespace trackgym::replay
