#include <unordered_map>
#include <vector>

#include "trackgym/common/check.h"
#include "trackgym/replay/sampler.h"

namespace trackgym::replay {

namespace {

// Dense key array with swap-remove: O(1) insert, delete and sample.
class UniformSampler : public Sampler {
 public:
  void Insert(uint64_t key, double) override {
    index_[key] = keys_.size();
    keys_.push_back(key);
  }
  void Update(uint64_t, double) override {}
  void Delete(uint64_t key) override {
    const auto it = index_.find(key);
    TRACKGYM_CHECK(it != index_.end(), "Delete() of a key never inserted");
    const size_t i = it->second;
    keys_[i] = keys_.back();
    index_[keys_[i]] = i;
    keys_.pop_back();
    index_.erase(key);
  }
  SampledKey Sample(std::mt19937_64& rng) const override {
    TRACKGYM_CHECK(!keys_.empty(), "Sample() of an empty sampler");
    return {keys_[rng() % keys_.size()], 1.0 / static_cast<double>(keys_.size())};
  }
  size_t size() const override { return keys_.size(); }

 private:
  std::vector<uint64_t> keys_;
  std::unordered_map<uint64_t, size_t> index_;
};

}  // namespace

std::unique_ptr<Sampler> MakeUniformSampler() { return std::make_unique<UniformSampler>(); }

}  // namespace trackgym::replay
