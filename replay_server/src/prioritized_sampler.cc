#include <cmath>
#include <unordered_map>
#include <vector>

#include "trackgym/common/check.h"
#include "trackgym/replay/sampler.h"
#include "trackgym/replay/sum_tree.h"

namespace trackgym::replay {

namespace {

// Keys live in slots of a sum tree; freed slots are reused.
class PrioritizedSampler : public Sampler {
 public:
  explicit PrioritizedSampler(double exponent) : exponent_(exponent) {}

  void Insert(uint64_t key, double priority) override {
    size_t slot;
    if (!free_.empty()) {
      slot = free_.back();
      free_.pop_back();
    } else {
      slot = keys_.size();
      keys_.push_back(0);
    }
    keys_[slot] = key;
    slots_[key] = slot;
    tree_.Set(slot, Weight(priority));
  }

  void Update(uint64_t key, double priority) override { tree_.Set(slots_.at(key), Weight(priority)); }

  void Delete(uint64_t key) override {
    const auto it = slots_.find(key);
    TRACKGYM_CHECK(it != slots_.end(), "Delete() of a key never inserted");
    tree_.Set(it->second, 0.0);
    free_.push_back(it->second);
    slots_.erase(it);
  }

  SampledKey Sample(std::mt19937_64& rng) const override {
    TRACKGYM_CHECK(!slots_.empty(), "Sample() of an empty sampler");
    const double total = tree_.total();
    if (total <= 0) {  // every priority zero: fall back to uniform over the keys
      auto it = slots_.begin();
      std::advance(it, static_cast<long>(rng() % slots_.size()));
      return {it->first, 1.0 / static_cast<double>(slots_.size())};
    }
    const double mass = std::uniform_real_distribution<double>(0, total)(rng);
    const size_t slot = tree_.Find(mass);
    return {keys_[slot], tree_.Get(slot) / total};
  }

  size_t size() const override { return slots_.size(); }

 private:
  double Weight(double priority) const { return std::pow(priority, exponent_); }

  double exponent_;
  SumTree tree_;
  std::vector<uint64_t> keys_;  // slot → key
  std::vector<size_t> free_;
  std::unordered_map<uint64_t, size_t> slots_;
};

}  // namespace

std::unique_ptr<Sampler> MakePrioritizedSampler(double priority_exponent) {
  return std::make_unique<PrioritizedSampler>(priority_exponent);
}

}  // namespace trackgym::replay
