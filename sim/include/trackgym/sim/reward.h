#pragma once
// Per-step shaping rewards of the paper (§III-C) behind one small interface.
// Terminal rewards (+100 interception, −100 crash) are applied by the
// environment, not here. Pure functions: any thread, O(1).
//
// d = distance to the target (m), h = heading angle between the camera axis
// and the target in the horizontal plane (degrees, signed), z = altitude gap
// (m, signed). The absolute values of h and z are taken *before* max(·, 0.1)
// (the reference code took max first, giving every negative angle the
// largest bonus).

#include <memory>
#include <string>

#include "trackgym/sim/env_config.h"

namespace trackgym::sim {

struct RewardInputs {
  double distance = 0;
  double heading_deg = 0;
  double altitude_gap = 0;
};

struct RewardTerms {
  int stage = 1;              // 1: far, 2: heading bonus on, 3: altitude bonus on
  double base = 0;            // the distance term
  double heading_bonus = 0;   // 1 / max(|h|, 0.1)^φ
  double altitude_bonus = 0;  // 1 / max(|z|, 0.1)^φ
  double total() const { return base + heading_bonus + altitude_bonus; }
};

class RewardFunction {
 public:
  virtual ~RewardFunction() = default;
  virtual RewardTerms Compute(const RewardInputs& in) const = 0;
};

// `cascade`: eqs. (1)–(3) as printed:
//   d > s2:       −2 − d^φ / max(d, 0.1)
//   s3 < d ≤ s2:  1 − d^φ + 1/max(|h|, 0.1)^φ
//   d ≤ s3:       1 − d^φ + 1/max(|h|, 0.1)^φ + 1/max(|z|, 0.1)^φ
// `cascade_reference`: the reference code's stage 1, −2 − d^φ; same bonuses.
// `no_cascade`: −1 − 0.1·d (the reference code's pre-cascade reward).
std::unique_ptr<RewardFunction> MakeRewardFunction(const RewardConfig& config);

}  // namespace trackgym::sim
