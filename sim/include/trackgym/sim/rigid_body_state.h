#pragma once
// State of a rigid body in the world frame (x east, y north, z up; the body
// frame is x forward, y left, z up).

#include <Eigen/Geometry>

namespace trackgym::sim {

struct RigidBodyState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // world frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body → world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // body frame

  double yaw() const;
};

// Angle wrapped to (-pi, pi].
double WrapAngle(double radians);

}  // namespace trackgym::sim
