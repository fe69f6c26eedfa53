// Scene generation, target behaviours and the curriculum.
#include <gtest/gtest.h>

#include <cmath>

#include "log_guard.h"
#include "trackgym/sim/drone_env.h"
#include "trackgym/sim/scene.h"
#include "trackgym/sim/target_drone.h"

namespace trackgym::sim {
namespace {

TEST(SceneTest, ComplexSceneHasManyObstaclesAndKeepsSpawnPointsClear) {
  SceneConfig config;
  config.kind = "complex";
  KeepClear keep;
  keep.points = {{0, 0, 5}, {10, 3, 6}};
  std::mt19937_64 rng(4);
  const Scene scene = GenerateScene(config, keep, rng);
  EXPECT_GE(scene.obstacles.size(), static_cast<size_t>(config.num_obstacles));
  for (const auto& o : scene.obstacles) {
    for (const auto& p : keep.points) EXPECT_GT(DistanceToObstacle(o, p), keep.clearance);
  }
  std::mt19937_64 same(4);
  EXPECT_EQ(GenerateScene(config, keep, same).obstacles.size(), scene.obstacles.size());
}

TEST(SceneTest, BasicSceneHasOneObstacleAndIndoorHasARoom) {
  KeepClear keep;
  keep.points = {{0, 0, 5}};
  std::mt19937_64 rng(1);
  EXPECT_EQ(GenerateScene(SceneConfig{}, keep, rng).obstacles.size(), 1u);
  SceneConfig indoor;
  indoor.kind = "complex";
  indoor.variant = "indoor";
  indoor.num_obstacles = 0;
  const Scene room = GenerateScene(indoor, keep, rng);
  EXPECT_TRUE(room.indoor);
  EXPECT_EQ(room.obstacles.size(), 5u);  // four walls and a ceiling
  // Walking out in any direction hits a wall before the room's half size + 1 m.
  for (const auto& o : room.obstacles) EXPECT_LT(DistanceToObstacle(o, {0, 0, 5}), indoor.region_half_size + 1);
}

TEST(SceneTest, DistanceToObstacleIsExactForSimpleCases) {
  Obstacle box;
  box.size = {2, 2, 2};
  EXPECT_DOUBLE_EQ(DistanceToObstacle(box, {3, 0, 0}), 2.0);
  EXPECT_DOUBLE_EQ(DistanceToObstacle(box, {0, 0, 0}), -1.0);
  Obstacle cylinder;
  cylinder.shape = ShapeKind::kCylinder;
  cylinder.size = {1, 0, 4};
  EXPECT_DOUBLE_EQ(DistanceToObstacle(cylinder, {3, 0, 0}), 2.0);
  EXPECT_DOUBLE_EQ(DistanceToObstacle(cylinder, {0, 0, 5}), 3.0);
}

TEST(TargetDroneTest, PatrolMovesAtItsSpeedBetweenTwoWaypoints) {
  TargetConfig config;
  config.behavior = "patrol";
  config.patrol_half_length = 5;
  TargetDrone target(config);
  std::mt19937_64 rng(2);
  target.Reset({0, 0, 5}, 1.0, rng);
  ASSERT_EQ(target.waypoints().size(), 2u);
  const Eigen::Vector3d before = target.position();
  target.Advance(2.0);
  EXPECT_NEAR((target.position() - before).norm(), 2.0, 1e-9);
  for (int i = 0; i < 100; ++i) {
    target.Advance(0.5);
    EXPECT_LE(target.position().head<2>().norm(), 5.0 + 1e-9) << "stays on its segment";
  }
}

TEST(TargetDroneTest, HoverStaysAndRandomWaypointsMove) {
  TargetConfig hover;
  TargetDrone still(hover);
  std::mt19937_64 rng(3);
  still.Reset({1, 2, 3}, 2.0, rng);
  still.Advance(10);
  EXPECT_EQ(still.position(), Eigen::Vector3d(1, 2, 3));
  TargetConfig roam;
  roam.behavior = "random_waypoints";
  TargetDrone moving(roam);
  moving.Reset({0, 0, 5}, 1.0, rng);
  EXPECT_EQ(moving.waypoints().size(), 9u);
  moving.Advance(3);
  EXPECT_GT((moving.position() - Eigen::Vector3d(0, 0, 5)).norm(), 0.5);
}

class CurriculumTest : public testing::TrackGymTest {};

TEST_F(CurriculumTest, HigherLevelsSpawnTheTargetFartherAndWider) {
  EnvConfig config;
  DroneEnv env(config);
  double max_distance[2] = {0, 0}, max_heading[2] = {0, 0};
  for (int level : {0, 4}) {
    env.set_curriculum_level(level);
    for (uint64_t seed = 0; seed < 40; ++seed) {
      env.Reset(seed, Scene{});
      const StepInfo i = env.Measure();
      max_distance[level > 0] = std::max(max_distance[level > 0], i.distance);
      max_heading[level > 0] = std::max(max_heading[level > 0], std::abs(i.heading_deg));
    }
  }
  EXPECT_LE(max_distance[0], config.curriculum.max_distance + 1.5);  // + altitude offset
  EXPECT_LE(max_heading[0], config.curriculum.bearing_deg + 1e-6);
  EXPECT_GT(max_distance[1], config.curriculum.max_distance + 10);
  EXPECT_GT(max_heading[1], 60);
}

TEST_F(CurriculumTest, BothEndsOfTheSpawnDistanceRangeMoveWithTheLevel) {
  EnvConfig config;
  config.curriculum.min_distance = 3;
  config.curriculum.max_distance = 6;
  config.curriculum.distance_step = 3;
  config.curriculum.min_distance_step = 1;
  config.curriculum.altitude_offset = 0;  // level with the agent: the distance is the horizontal one
  config.curriculum.altitude_step = 0;
  config.curriculum.max_level = 3;
  DroneEnv env(config);
  for (int level = 0; level <= 3; ++level) {
    env.set_curriculum_level(level);
    const double low = 3 + level, high = 6 + 3 * level;
    double nearest = high, farthest = low;
    for (uint64_t seed = 0; seed < 200; ++seed) {
      env.Reset(seed, Scene{});
      const double d = env.Measure().distance;
      nearest = std::min(nearest, d);
      farthest = std::max(farthest, d);
    }
    EXPECT_GE(nearest, low - 1e-9) << "level " << level;
    EXPECT_LE(farthest, high + 1e-9) << "level " << level;
    // 200 uniform draws leave less than 3% of the range uncovered at either end.
    EXPECT_LT(nearest, low + 0.03 * (high - low)) << "level " << level;
    EXPECT_GT(farthest, high - 0.03 * (high - low)) << "level " << level;
  }
}

}  // namespace
}  // namespace trackgym::sim
