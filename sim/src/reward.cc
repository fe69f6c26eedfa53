#include "trackgym/sim/reward.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace trackgym::sim {

namespace {

double Bonus(double value, double phi) { return 1.0 / std::pow(std::max(std::abs(value), 0.1), phi); }

class CascadeReward : public RewardFunction {
 public:
  CascadeReward(const RewardConfig& config, bool reference_stage1)
      : config_(config), reference_stage1_(reference_stage1) {}

  RewardTerms Compute(const RewardInputs& in) const override {
    const double d = in.distance;
    const double phi = config_.phi;
    RewardTerms terms;
    if (d > config_.stage2_distance) {
      terms.stage = 1;
      terms.base = reference_stage1_ ? -2.0 - std::pow(d, phi)
                                     : -2.0 - std::pow(d, phi) / std::max(d, 0.1);
      return terms;
    }
    terms.stage = d > config_.stage3_distance ? 2 : 3;
    terms.base = 1.0 - std::pow(d, phi);
    terms.heading_bonus = Bonus(in.heading_deg, phi);
    if (terms.stage == 3) terms.altitude_bonus = Bonus(in.altitude_gap, phi);
    return terms;
  }

 private:
  RewardConfig config_;
  bool reference_stage1_;
};

class NoCascadeReward : public RewardFunction {
 public:
  RewardTerms Compute(const RewardInputs& in) const override {
    RewardTerms terms;
    terms.base = -1.0 - 0.1 * in.distance;
    return terms;
  }
};

}  // namespace

std::unique_ptr<RewardFunction> MakeRewardFunction(const RewardConfig& config) {
  if (config.kind == "cascade") return std::make_unique<CascadeReward>(config, false);
  if (config.kind == "cascade_reference") return std::make_unique<CascadeReward>(config, true);
  if (config.kind == "no_cascade") return std::make_unique<NoCascadeReward>();
  throw std::invalid_argument("unknown reward kind '" + config.kind + "'");
}

}  // namespace trackgym::sim
