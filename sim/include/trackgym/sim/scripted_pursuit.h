#pragma once
// ScriptedPursuit: a hand-written policy with privileged state (it reads the
// target's position, not the camera): turn toward the target, match its
// altitude, fly in. It proves a scene is solvable and the controller works,
// and it is the baseline a learned policy should approach. Stateless; O(1).

#include "trackgym/sim/drone_env.h"

namespace trackgym::sim {

struct ScriptedPursuitConfig {
  double heading_tolerance_deg = 10.0;
  double altitude_tolerance = 0.6;  // m
};

int ScriptedPursuitAction(const DroneEnv& env, const ScriptedPursuitConfig& config = {});

}  // namespace trackgym::sim
