#pragma once
// RgbdCamera: a forward-facing pinhole camera rendered off-screen with OSMesa
// (llvmpipe): RGB (uint8, HWC, top row first) and depth in metres along the
// optical axis (planar depth, from the linearised depth buffer; sky and
// anything beyond max_depth read max_depth). With config.supersampling s > 1
// each pixel is the mean colour and the nearest depth of s × s samples.
//
// The static scene is compiled into a display list by SetScene(); Render()
// draws it plus the target drone from the given pose. Each camera owns its
// own GL context; it may be used from one thread at a time (any thread: the
// context is made current on every call). The first camera sets
// LP_NUM_THREADS=0 unless the user set it (construct cameras before other
// threads read the environment). Throws std::runtime_error when
// OSMesa cannot create a context; GL errors are logged as errors.

#include <GL/osmesa.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "trackgym/sim/env_config.h"
#include "trackgym/sim/scene.h"

namespace trackgym::sim {

struct RgbdFrame {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;   // height × width × 3
  std::vector<float> depth;   // height × width, metres
};

class RgbdCamera {
 public:
  RgbdCamera(const CameraConfig& config, double target_size);
  ~RgbdCamera();
  RgbdCamera(const RgbdCamera&) = delete;
  RgbdCamera& operator=(const RgbdCamera&) = delete;

  void SetScene(const Scene& scene);

  // Renders from `camera_pose` (camera looks along its +x, up is +z) with the
  // target drone at `target_position` facing `target_yaw`.
  void Render(const Eigen::Isometry3d& camera_pose, const Eigen::Vector3d& target_position,
              double target_yaw, RgbdFrame* frame);

  const CameraConfig& config() const { return config_; }

 private:
  void MakeCurrent();
  void BuildGroundTexture();
  void DrawTarget(const Eigen::Vector3d& position, double yaw) const;

  CameraConfig config_;
  double target_size_;
  OSMesaContext context_ = nullptr;
  std::vector<uint8_t> color_buffer_;  // RGBA, bottom row first (GL order)
  std::vector<float> depth_buffer_;
  unsigned ground_texture_ = 0;
  unsigned scene_list_ = 0;
};

}  // namespace trackgym::sim
