#include "trackgym/sim/uniform.h"
#include "trackgym/sim/scene.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace trackgym::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;


Eigen::Vector3f Shade(std::mt19937_64& rng, Eigen::Vector3f base) {
  const float k = static_cast<float>(Uniform(rng, 0.8, 1.15));
  return (base * k).cwiseMin(1.0f);
}

bool Clear(const Obstacle& o, const KeepClear& keep) {
  return std::all_of(keep.points.begin(), keep.points.end(), [&](const Eigen::Vector3d& p) {
    return DistanceToObstacle(o, p) > keep.clearance;
  });
}

Obstacle Box(Eigen::Vector3d center, Eigen::Vector3d size, double yaw, Eigen::Vector3f color) {
  Obstacle o;
  o.shape = ShapeKind::kBox;
  o.center = center;
  o.size = size;
  o.yaw = yaw;
  o.color = color;
  return o;
}

Obstacle Cylinder(Eigen::Vector2d xy, double radius, double height, Eigen::Vector3f color) {
  Obstacle o;
  o.shape = ShapeKind::kCylinder;
  o.center = Eigen::Vector3d(xy.x(), xy.y(), height / 2);
  o.size = Eigen::Vector3d(radius, 0, height);
  o.color = color;
  return o;
}

Obstacle Sphere(Eigen::Vector3d center, double radius, Eigen::Vector3f color) {
  Obstacle o;
  o.shape = ShapeKind::kSphere;
  o.center = center;
  o.size = Eigen::Vector3d(radius, 0, 0);
  o.color = color;
  return o;
}

// One random obstacle of the complex scene (some kinds are several pieces).
std::vector<Obstacle> RandomObstacle(std::mt19937_64& rng, Eigen::Vector2d xy, double max_height) {
  const double yaw = Uniform(rng, -kPi, kPi);
  switch (rng() % 5) {
    case 0: {  // building
      const Eigen::Vector3d size(Uniform(rng, 4, 10), Uniform(rng, 4, 10),
                                 std::min(max_height, Uniform(rng, 6, 25)));
      return {Box({xy.x(), xy.y(), size.z() / 2}, size, yaw, Shade(rng, {0.62f, 0.58f, 0.52f}))};
    }
    case 1:  // pillar
      return {Cylinder(xy, Uniform(rng, 0.4, 1.2), std::min(max_height, Uniform(rng, 6, 15)),
                       Shade(rng, {0.5f, 0.5f, 0.55f}))};
    case 2: {  // wall
      const Eigen::Vector3d size(Uniform(rng, 6, 16), 0.4, std::min(max_height, Uniform(rng, 3, 8)));
      return {Box({xy.x(), xy.y(), size.z() / 2}, size, yaw, Shade(rng, {0.7f, 0.45f, 0.35f}))};
    }
    case 3: {  // gate: two posts and a bar to fly through
      const double half = Uniform(rng, 2.0, 3.5), height = std::min(max_height, Uniform(rng, 4, 7));
      const Eigen::Vector2d across(std::cos(yaw) * half, std::sin(yaw) * half);
      const Eigen::Vector3f color = Shade(rng, {0.85f, 0.75f, 0.15f});
      return {Cylinder(xy + across, 0.25, height, color), Cylinder(xy - across, 0.25, height, color),
              Box({xy.x(), xy.y(), height}, {2 * half + 0.5, 0.5, 0.5}, yaw, color)};
    }
    default: {  // tree: trunk and crown
      const double trunk = Uniform(rng, 2.5, 5), crown = Uniform(rng, 1.5, 3);
      return {Cylinder(xy, 0.3, trunk, {0.4f, 0.27f, 0.13f}),
              Sphere({xy.x(), xy.y(), trunk + crown * 0.8}, crown, Shade(rng, {0.2f, 0.55f, 0.2f}))};
    }
  }
}

void AddRoom(const SceneConfig& c, Scene* scene) {
  const double h = c.region_half_size, t = 1.0, z = c.room_height;
  const Eigen::Vector3f wall(0.78f, 0.76f, 0.7f);
  scene->obstacles.push_back(Box({h + t / 2, 0, z / 2}, {t, 2 * h + 2 * t, z}, 0, wall));
  scene->obstacles.push_back(Box({-h - t / 2, 0, z / 2}, {t, 2 * h + 2 * t, z}, 0, wall));
  scene->obstacles.push_back(Box({0, h + t / 2, z / 2}, {2 * h, t, z}, 0, wall * 0.9f));
  scene->obstacles.push_back(Box({0, -h - t / 2, z / 2}, {2 * h, t, z}, 0, wall * 0.9f));
  scene->obstacles.push_back(Box({0, 0, z + t / 2}, {2 * h + 2 * t, 2 * h + 2 * t, t}, 0, {0.9f, 0.9f, 0.88f}));
}

}  // namespace

double DistanceToObstacle(const Obstacle& o, const Eigen::Vector3d& p) {
  switch (o.shape) {
    case ShapeKind::kBox: {
      const Eigen::Vector3d local =
          Eigen::AngleAxisd(-o.yaw, Eigen::Vector3d::UnitZ()) * (p - o.center);
      const Eigen::Vector3d q = local.cwiseAbs() - o.size / 2;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case ShapeKind::kCylinder: {
      const double radial = (p - o.center).head<2>().norm() - o.size.x();
      const double axial = std::abs(p.z() - o.center.z()) - o.size.z() / 2;
      return Eigen::Vector2d(std::max(radial, 0.0), std::max(axial, 0.0)).norm() +
             std::min(std::max(radial, axial), 0.0);
    }
    case ShapeKind::kSphere:
      return (p - o.center).norm() - o.size.x();
  }
  return 0;
}

Scene GenerateScene(const SceneConfig& config, const KeepClear& keep, std::mt19937_64& rng) {
  Scene scene;
  const double half = config.region_half_size;
  if (config.kind == "basic") {
    // One obstacle beside the way to the target (the paper's Fig. 2a).
    for (int attempt = 0; attempt < 100; ++attempt) {
      const Eigen::Vector2d xy(Uniform(rng, -15, 15), Uniform(rng, -15, 15));
      Obstacle pillar = Box({xy.x(), xy.y(), 6}, {3, 3, 12}, Uniform(rng, -kPi, kPi), {0.55f, 0.55f, 0.6f});
      if (Clear(pillar, keep)) {
        scene.obstacles.push_back(pillar);
        break;
      }
    }
    return scene;
  }
  scene.indoor = config.variant == "indoor";
  if (scene.indoor) AddRoom(config, &scene);
  const double max_height = scene.indoor ? config.room_height : 40.0;
  const double margin = scene.indoor ? 2.0 : 0.0;
  int placed = 0;
  for (int attempt = 0; placed < config.num_obstacles && attempt < config.num_obstacles * 50; ++attempt) {
    const Eigen::Vector2d xy(Uniform(rng, -half + margin, half - margin),
                             Uniform(rng, -half + margin, half - margin));
    const auto pieces = RandomObstacle(rng, xy, max_height);
    if (std::all_of(pieces.begin(), pieces.end(), [&](const Obstacle& o) { return Clear(o, keep); })) {
      scene.obstacles.insert(scene.obstacles.end(), pieces.begin(), pieces.end());
      ++placed;
    }
  }
  return scene;
}

}  // namespace trackgym::sim
