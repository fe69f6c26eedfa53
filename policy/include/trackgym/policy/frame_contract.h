#pragma once
// The frame contract: how a camera frame travels from an actor's simulator to
// the network, so that actors (acting) and the learner (training) see
// bit-identical inputs.
//   depth metres → uint16 round(clamp(depth, 0, max_depth) / max_depth · 65535)
//                → float value / 65535 in [0, 1]
//   depth uint8 (coarse variant)                  → value / 255
//   rgb   uint8 HWC                               → CHW / 255
// The quantisation is here; the tensors are observation_tensors.h. No
// LibTorch; thread-safe; O(1) per pixel.

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace trackgym::policy {

inline constexpr float kDepthQuantization = 65535.0f;

class DepthQuantizer {
 public:
  explicit DepthQuantizer(double max_depth) : max_depth_(max_depth), scale_(kDepthQuantization / max_depth) {}

  uint16_t operator()(float depth_m) const {
    return static_cast<uint16_t>(std::round(std::clamp(static_cast<double>(depth_m), 0.0, max_depth_) * scale_));
  }

 private:
  double max_depth_;
  double scale_;
};

}  // namespace trackgym::policy
