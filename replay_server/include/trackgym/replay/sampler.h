#pragma once
// Sampler: how a table picks items — the strategy behind Table::Sample.
// Keys are the table's item keys. Not thread-safe: the table locks.

#include <cstdint>
#include <memory>
#include <random>
#include <string>

namespace trackgym::replay {

struct SampledKey {
  uint64_t key = 0;
  double probability = 0;  // P(i) at the moment of sampling
};

class Sampler {
 public:
  virtual ~Sampler() = default;
  virtual void Insert(uint64_t key, double priority) = 0;
  virtual void Update(uint64_t key, double priority) = 0;
  virtual void Delete(uint64_t key) = 0;
  // Requires at least one item.
  virtual SampledKey Sample(std::mt19937_64& rng) const = 0;
  virtual size_t size() const = 0;
};

// P(i) = p_i^ξ / Σ_k p_k^ξ (the paper's eq. 8) by a sum tree; O(log n).
std::unique_ptr<Sampler> MakePrioritizedSampler(double priority_exponent);
// P(i) = 1 / n, the ablation; O(1).
std::unique_ptr<Sampler> MakeUniformSampler();

}  // namespace trackgym::replay
