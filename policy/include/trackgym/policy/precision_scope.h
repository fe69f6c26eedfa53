#pragma once
// PrecisionScope: while it lives, LibTorch's CPU autocast runs convolutions,
// the LSTM and linear layers in bfloat16 (precision "bfloat16", or "auto" on a
// CPU with native bfloat16), or changes nothing ("float32"). Parameters,
// gradients and optimizer state stay float32. Autocast state is per thread:
// construct it on the thread that runs the passes.

#include <ATen/autocast_mode.h>

#include "trackgym/policy/precision.h"

#include <string>

namespace trackgym::policy {

class PrecisionScope {
 public:
  explicit PrecisionScope(const std::string& precision)
      : enabled_(ResolvePrecision(precision, CpuHasNativeBfloat16()) == "bfloat16") {
    if (!enabled_) return;
    at::autocast::set_autocast_cpu_dtype(at::kBFloat16);
    at::autocast::set_cpu_enabled(true);
    at::autocast::increment_nesting();
  }
  ~PrecisionScope() {
    if (!enabled_) return;
    if (at::autocast::decrement_nesting() == 0) at::autocast::clear_cache();
    at::autocast::set_cpu_enabled(false);
  }
  PrecisionScope(const PrecisionScope&) = delete;
  PrecisionScope& operator=(const PrecisionScope&) = delete;

  bool bfloat16() const { return enabled_; }

 private:
  bool enabled_;
};

}  // namespace trackgym::policy
