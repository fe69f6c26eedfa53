#pragma once
// PhysicsWorld: the ODE world of one environment — the agent quadrotor as a
// rigid body driven by four lagged rotor thrusts, its yaw reaction torque and
// drag; the ground, the scene's obstacles and the target drone as static
// collision geoms (the target is moved kinematically).
//
// Collisions only end episodes, so no contact joints are made: after each
// step the agent's sphere is tested against every geom. One world per
// thread (each gets its own ODE threading implementation). O(obstacles) per
// step.

#include <ode/ode.h>

#include <Eigen/Core>
#include <vector>

#include "trackgym/sim/env_config.h"
#include "trackgym/sim/rigid_body_state.h"
#include "trackgym/sim/scene.h"

namespace trackgym::sim {

enum class Contact { kNone, kGround, kObstacle, kTarget };

class PhysicsWorld {
 public:
  PhysicsWorld(const PhysicsConfig& physics, const QuadrotorConfig& vehicle, double target_size);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Replaces the static obstacles with the scene's.
  void SetScene(const Scene& scene);
  // Puts the agent at rest at `position` facing `yaw`, rotors at hover thrust.
  void ResetAgent(const Eigen::Vector3d& position, double yaw);
  void SetTargetPose(const Eigen::Vector3d& position, double yaw);

  // Advances one physics step with these rotor thrust commands (N).
  void Step(const Eigen::Vector4d& rotor_commands);

  RigidBodyState agent_state() const;
  const Eigen::Vector4d& rotor_thrusts() const { return rotor_thrusts_; }
  // What the agent touches now (the target wins over obstacles and ground).
  Contact AgentContact() const;

 private:
  void ClearObstacles();

  PhysicsConfig physics_;
  QuadrotorConfig vehicle_;
  Eigen::Matrix4d allocation_;
  dWorldID world_ = nullptr;
  dSpaceID space_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dBodyID agent_body_ = nullptr;
  dGeomID agent_geom_ = nullptr;
  dGeomID ground_ = nullptr;
  dGeomID target_geom_ = nullptr;
  std::vector<dGeomID> obstacles_;
  Eigen::Vector4d rotor_thrusts_ = Eigen::Vector4d::Zero();
};

// Routes ODE's error, debug and info messages to spdlog (errors abort, as ODE
// requires). Idempotent; PhysicsWorld calls it.
void InstallOdeMessageHandlers();

}  // namespace trackgym::sim
