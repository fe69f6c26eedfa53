#include "trackgym/sim/baseline_policy.h"

#include "trackgym/sim/scripted_pursuit.h"

namespace trackgym::sim {

std::optional<BaselineKind> ParseBaselineKind(const std::string& name) {
  if (name == "scripted") return BaselineKind::kScripted;
  if (name == "random") return BaselineKind::kRandom;
  if (name == "forward") return BaselineKind::kForward;
  return std::nullopt;
}

int BaselinePolicy::Choose(const DroneEnv& env) {
  switch (kind_) {
    case BaselineKind::kRandom: return std::uniform_int_distribution<int>(0, kNumActions - 1)(rng_);
    case BaselineKind::kForward: return static_cast<int>(Action::kForward);
    case BaselineKind::kScripted: break;
  }
  return ScriptedPursuitAction(env);
}

}  // namespace trackgym::sim
