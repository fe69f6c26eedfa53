#include "trackgym/replay/sum_tree.h"

#include "trackgym/common/check.h"

namespace trackgym::replay {

SumTree::SumTree(size_t initial_capacity) : capacity_(1) {
  while (capacity_ < initial_capacity) capacity_ *= 2;
  nodes_.assign(2 * capacity_, 0.0);
}

void SumTree::Grow(size_t min_capacity) {
  size_t capacity = capacity_;
  while (capacity < min_capacity) capacity *= 2;
  std::vector<double> nodes(2 * capacity, 0.0);
  for (size_t i = 0; i < capacity_; ++i) nodes[capacity + i] = nodes_[capacity_ + i];
  for (size_t i = capacity - 1; i >= 1; --i) nodes[i] = nodes[2 * i] + nodes[2 * i + 1];
  capacity_ = capacity;
  nodes_ = std::move(nodes);
}

void SumTree::Set(size_t slot, double value) {
  TRACKGYM_CHECK(value >= 0, "a negative priority weight");
  if (slot >= capacity_) Grow(slot + 1);
  size_t i = capacity_ + slot;
  nodes_[i] = value;
  // Recompute sums from children instead of adding deltas: no drift.
  for (i /= 2; i >= 1; i /= 2) nodes_[i] = nodes_[2 * i] + nodes_[2 * i + 1];
}

size_t SumTree::Find(double mass) const {
  size_t i = 1;
  while (i < capacity_) {
    const double left = nodes_[2 * i];
    if (mass < left || nodes_[2 * i + 1] == 0.0) {
      i = 2 * i;
    } else {
      mass -= left;
      i = 2 * i + 1;
    }
  }
  // Rounding can land on an empty leaf at the right edge: step back to a full one.
  size_t slot = i - capacity_;
  while (slot > 0 && nodes_[capacity_ + slot] == 0.0) --slot;
  return slot;
}

}  // namespace trackgym::replay
