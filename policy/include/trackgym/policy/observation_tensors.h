#pragma once
// Wire frames as network inputs, by the frame contract (frame_contract.h),
// the same on actors (acting) and the learner (training). Thread-safe;
// O(pixels).

#include <torch/torch.h>

#include <cstdint>

#include "trackgym/policy/frame_contract.h"

namespace trackgym::policy {

// [H, W] float from H×W quantized depth.
torch::Tensor DepthTensor(const uint16_t* depth, int height, int width);
torch::Tensor DepthTensor(const uint8_t* depth, int height, int width);
// [3, H, W] float from H×W×3 bytes.
torch::Tensor RgbTensor(const uint8_t* rgb, int height, int width);

}  // namespace trackgym::policy
