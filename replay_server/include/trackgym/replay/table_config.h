#pragma once
// TableConfig: the prioritized sequence table of the replay server (the
// `replay.table` section of a run's YAML file).

#include <cstdint>
#include <string>

#include "trackgym/replay/rate_limiter.h"

namespace trackgym::replay {

struct TableConfig {
  int64_t max_steps = 100000;        // capacity in steps; FIFO eviction beyond
  int64_t max_megabytes = 4096;      // memory budget of stored data; FIFO eviction beyond
  std::string sampler = "prioritized";  // prioritized | uniform
  double priority_exponent = 0.6;    // ξ of eq. (8)
  double importance_exponent = 0.4;  // σ of eq. (9) at the start ...
  int64_t importance_anneal_samples = 2000000;  // ... reaching 1 after this many sampled items
  double samples_per_insert = 4.0;
  int64_t min_size_to_sample = 100;  // items
  double error_buffer = 400.0;       // samples
  // Priorities (p_i of eq. 8) above this are stored as this: one huge
  // value, sent in error or on purpose, must not pin sampling to one item.
  double max_priority = 1e4;
  uint64_t seed = 1;

  template <typename A> void Serialize(A* a) {
    a->Visit("max_steps", &max_steps);
    a->Visit("max_megabytes", &max_megabytes);
    a->Visit("sampler", &sampler);
    a->Visit("priority_exponent", &priority_exponent);
    a->Visit("importance_exponent", &importance_exponent);
    a->Visit("importance_anneal_samples", &importance_anneal_samples);
    a->Visit("samples_per_insert", &samples_per_insert);
    a->Visit("min_size_to_sample", &min_size_to_sample);
    a->Visit("error_buffer", &error_buffer);
    a->Visit("max_priority", &max_priority);
    a->Visit("seed", &seed);
  }
  void Validate() const;

  RateLimiterConfig rate_limiter() const { return {samples_per_insert, min_size_to_sample, error_buffer}; }
};

}  // namespace trackgym::replay
