#pragma once
// Scene: the static world of an episode — obstacles and, indoors, a room —
// generated from the seed. Shared by physics (collision geoms) and the
// camera (what is drawn). Pure data; GenerateScene is deterministic.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "trackgym/sim/env_config.h"

namespace trackgym::sim {

enum class ShapeKind { kBox, kCylinder, kSphere };

struct Obstacle {
  ShapeKind shape = ShapeKind::kBox;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  // Box: full lengths x, y, z. Cylinder (vertical): radius, unused, height.
  // Sphere: radius, unused, unused.
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  double yaw = 0;  // rad, boxes only
  Eigen::Vector3f color{0.6f, 0.6f, 0.6f};
};

struct Scene {
  std::vector<Obstacle> obstacles;  // room walls and ceiling included when indoor
  bool indoor = false;
};

// Points obstacles must keep clear of (agent start, target path) by `clearance`.
struct KeepClear {
  std::vector<Eigen::Vector3d> points;
  double clearance = 3.0;
};

Scene GenerateScene(const SceneConfig& config, const KeepClear& keep_clear, std::mt19937_64& rng);

// Distance from `p` to the obstacle's surface (negative inside); cheap bound
// used for placement, exact for boxes without yaw, cylinders and spheres.
double DistanceToObstacle(const Obstacle& obstacle, const Eigen::Vector3d& p);

}  // namespace trackgym::sim
