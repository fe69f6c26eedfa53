#pragma once
// TargetDrone: the drone to intercept, moved kinematically along its
// behaviour: hover in place, patrol back and forth on a line, or visit random
// waypoints (drawn at reset, so the scene can keep them clear). Not
// thread-safe. O(1) per step.

#include <Eigen/Core>
#include <random>
#include <vector>

#include "trackgym/sim/env_config.h"

namespace trackgym::sim {

class TargetDrone {
 public:
  explicit TargetDrone(const TargetConfig& config) : config_(config) {}

  void Reset(const Eigen::Vector3d& start, double speed, std::mt19937_64& rng);
  void Advance(double dt);

  const Eigen::Vector3d& position() const { return position_; }
  double yaw() const { return yaw_; }
  // Every point the target will pass (for keeping the scene clear).
  const std::vector<Eigen::Vector3d>& waypoints() const { return waypoints_; }

 private:
  TargetConfig config_;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  double yaw_ = 0;
  double speed_ = 0;
  std::vector<Eigen::Vector3d> waypoints_;
  size_t next_ = 0;
};

}  // namespace trackgym::sim
