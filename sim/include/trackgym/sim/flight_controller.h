#pragma once
// FlightController: the cascaded controller that turns a velocity and yaw-rate
// set-point into four rotor thrust commands, as a PX4-style stack does:
//
//   velocity (P, world frame) → desired acceleration → attitude (thrust
//   direction + integrated yaw, SO(3) error) → body rates (P) → torques
//   (J·P + gyroscopic term) → motor mixing (inverse allocation) → thrusts
//
// with saturations at each stage: horizontal acceleration, tilt, and rotor
// thrust in [0, max] (collective thrust and roll/pitch keep priority over
// yaw when the rotors saturate). Not thread-safe; one per vehicle. O(1).

#include <Eigen/Core>

#include "trackgym/sim/env_config.h"
#include "trackgym/sim/rigid_body_state.h"

namespace trackgym::sim {

struct VelocitySetpoint {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // world frame, m/s
  double yaw_rate = 0;                                 // rad/s, about world z
};

class FlightController {
 public:
  FlightController(const QuadrotorConfig& vehicle, const ControllerConfig& gains);

  // Starts holding `yaw` (rad).
  void Reset(double yaw);

  // Rotor thrust commands (N) for the next `dt` seconds.
  Eigen::Vector4d Update(const RigidBodyState& state, const VelocitySetpoint& setpoint, double dt);

 private:
  QuadrotorConfig vehicle_;
  ControllerConfig gains_;
  Eigen::Matrix4d allocation_inverse_;
  Eigen::Vector3d inertia_;
  double yaw_setpoint_ = 0;
};

}  // namespace trackgym::sim
