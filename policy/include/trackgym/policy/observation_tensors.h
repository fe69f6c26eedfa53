#pragma once
// How wire frames become network inputs, the same on actors (acting) and the
// learner (training), so that both see bit-identical inputs:
//   depth uint16 = round(depth / max_depth · 65535)  → value / 65535 in [0, 1]
//   depth uint8  (coarse variant)                    → value / 255
//   rgb   uint8 HWC                                  → CHW / 255
// Thread-safe; O(pixels).

#include <torch/torch.h>

#include <cstdint>

namespace trackgym::learner {

inline constexpr float kDepthQuantization = 65535.0f;

// [H, W] float from H×W quantized depth.
torch::Tensor DepthTensor(const uint16_t* depth, int height, int width);
torch::Tensor DepthTensor(const uint8_t* depth, int height, int width);
// [3, H, W] float from H×W×3 bytes.
torch::Tensor RgbTensor(const uint8_t* rgb, int height, int width);

}  // namespace trackgym::learner
