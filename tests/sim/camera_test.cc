// The OSMesa RGB-D camera against geometry computed by hand.
#include "trackgym/sim/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "log_guard.h"

namespace trackgym::sim {
namespace {

class CameraTest : public testing::TrackGymTest {};

Eigen::Isometry3d PoseAt(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = p;
  return pose;
}

TEST_F(CameraTest, TargetStraightAheadIsAtTheImageCentreAtItsDistance) {
  for (auto [width, height] : {std::pair{128, 45}, std::pair{256, 90}}) {
    CameraConfig config;
    config.width = width;
    config.height = height;
    const double size = 0.6;
    RgbdCamera camera(config, size);
    camera.SetScene(Scene{});
    // High up, so that the ground below the horizon is beyond max_depth.
    const double yaw = 0.4, distance = 6.0;
    const Eigen::Vector3d eye(1, 2, 60);
    const Eigen::Vector3d target = eye + distance * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
    RgbdFrame frame;
    camera.Render(PoseAt(eye, yaw), target, yaw, &frame);

    // Pixels nearer than the background belong to the target: their centroid is the centre.
    double sum_x = 0, sum_y = 0, count = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        if (frame.depth[y * width + x] < 50) sum_x += x, sum_y += y, ++count;
      }
    }
    ASSERT_GT(count, 0) << "target not visible";
    EXPECT_NEAR(sum_x / count, (width - 1) / 2.0, 1.0);
    EXPECT_NEAR(sum_y / count, (height - 1) / 2.0, 1.0);
    // The body's near face is 0.15·size in front of its centre (rotor discs
    // and arms reach further out, but not on the optical axis).
    const double centre_depth = frame.depth[(height / 2) * width + width / 2];
    EXPECT_NEAR(centre_depth, distance - 0.15 * size, 0.02 * distance);
    // It is red: the body's colour.
    const uint8_t* rgb = &frame.rgb[((height / 2) * width + width / 2) * 3];
    EXPECT_GT(rgb[0], 2 * rgb[1]);
  }
}

TEST_F(CameraTest, DepthOfAWallMatchesThePlanarDistance) {
  CameraConfig config;
  RgbdCamera camera(config, 0.6);
  Scene scene;
  Obstacle wall;
  wall.center = Eigen::Vector3d(20.5, 0, 5);
  wall.size = Eigen::Vector3d(1, 200, 40);
  scene.obstacles.push_back(wall);
  camera.SetScene(scene);
  RgbdFrame frame;
  camera.Render(PoseAt({0, 0, 5}, 0), {0, 0, -50}, 0, &frame);  // target out of sight
  // Planar depth: every pixel on a wall facing the camera reads the same 20 m.
  for (int y : {5, 15, 22}) {  // lower rows see the ground in front of the wall
    for (int x : {10, 64, 120}) EXPECT_NEAR(frame.depth[y * 128 + x], 20.0, 0.02) << x << "," << y;
  }
}

TEST_F(CameraTest, SkyReadsMaxDepthAndGroundIsNearerBelowTheHorizon) {
  CameraConfig config;
  RgbdCamera camera(config, 0.6);
  camera.SetScene(Scene{});
  RgbdFrame frame;
  camera.Render(PoseAt({0, 0, 5}, 0), {0, 0, -50}, 0, &frame);
  EXPECT_FLOAT_EQ(frame.depth[0 * 128 + 64], static_cast<float>(config.max_depth));  // top row: sky
  // Bottom row centre: the ground, seen 22.5° below the axis from 5 m up.
  const double half_vfov = std::atan(std::tan(M_PI / 4) * 45.0 / 128.0);
  const double angle = half_vfov * (44 - 22.0) / 22.5;  // bottom pixel centre below the axis
  EXPECT_NEAR(frame.depth[44 * 128 + 64], 5.0 / std::tan(angle), 0.3);
}

// A target 28 m ahead, raised half a pixel row off the optical axis: no pixel
// centre hits its 8 cm body. One sample per pixel shows nothing; 8 × 8
// samples show it as pixels of the target's colour mixed into the sky's, at
// its distance.
TEST_F(CameraTest, SupersampledPixelsShowATargetThatNoPixelCentreHits) {
  const double distance = 28.0;
  const double row_angle = 2 * std::atan(std::tan(M_PI / 4) * 45.0 / 128.0) / 45;  // vertical angle per pixel
  const Eigen::Vector3d eye(0, 0, 60);  // high up: sky behind the target
  const Eigen::Vector3d target = eye + Eigen::Vector3d(distance, 0, distance * std::tan(row_angle / 2));
  const uint8_t sky[3] = {140, 184, 235};  // the clear colour, 0.55 0.72 0.92
  const auto shown = [&](int supersampling, int* coloured, int* near) {
    CameraConfig config;
    config.supersampling = supersampling;
    RgbdCamera camera(config, 0.6);
    camera.SetScene(Scene{});
    RgbdFrame frame;
    camera.Render(PoseAt(eye, 0), target, 0, &frame);
    ASSERT_EQ(frame.width, 128);
    ASSERT_EQ(frame.height, 45);
    *coloured = *near = 0;
    for (size_t i = 0; i < frame.depth.size(); ++i) {
      bool differs = false;
      for (int k = 0; k < 3; ++k) differs |= std::abs(frame.rgb[i * 3 + k] - sky[k]) > 2;
      *coloured += differs;
      if (frame.depth[i] < config.max_depth) {
        ++*near;
        EXPECT_NEAR(frame.depth[i], distance, 0.5);
      }
    }
  };
  int coloured = 0, near = 0;
  ASSERT_NO_FATAL_FAILURE(shown(1, &coloured, &near));
  EXPECT_EQ(coloured, 0);
  EXPECT_EQ(near, 0);
  ASSERT_NO_FATAL_FAILURE(shown(8, &coloured, &near));
  EXPECT_GE(coloured, 2);
  EXPECT_GE(near, 2);
}

}  // namespace
}  // namespace trackgym::sim
