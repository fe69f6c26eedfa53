#pragma once
// The X-configuration rotor layout: rotor i at (±l/√2, ±l/√2) in the body
// frame, pushing along body z and reacting with a yaw torque ±k·f_i.
//   [T, τx, τy, τz]ᵀ = A · f
// Rotors: 0 front-left, 1 rear-left, 2 rear-right, 3 front-right; 0 and 2
// spin one way, 1 and 3 the other.

#include <Eigen/Core>

#include "trackgym/sim/env_config.h"

namespace trackgym::sim {

Eigen::Matrix4d RotorAllocation(const QuadrotorConfig& config);

}  // namespace trackgym::sim
