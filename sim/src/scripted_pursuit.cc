#include "trackgym/sim/scripted_pursuit.h"

#include <cmath>

namespace trackgym::sim {

int ScriptedPursuitAction(const DroneEnv& env, const ScriptedPursuitConfig& config) {
  const StepInfo now = env.Measure();
  if (std::abs(now.heading_deg) > config.heading_tolerance_deg) {
    return static_cast<int>(now.heading_deg > 0 ? Action::kYawLeft : Action::kYawRight);
  }
  if (std::abs(now.altitude_gap) > config.altitude_tolerance) {
    return static_cast<int>(now.altitude_gap > 0 ? Action::kUp : Action::kDown);
  }
  return static_cast<int>(Action::kForward);
}

}  // namespace trackgym::sim
