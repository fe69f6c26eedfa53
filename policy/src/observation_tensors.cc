#include "trackgym/policy/observation_tensors.h"

namespace trackgym::policy {

torch::Tensor DepthTensor(const uint16_t* depth, int height, int width) {
  // from_blob has no uint16 dtype in this LibTorch: widen through int32.
  torch::Tensor out = torch::empty({height, width}, torch::kFloat);
  float* dst = out.data_ptr<float>();
  const int64_t n = int64_t{height} * width;
  for (int64_t i = 0; i < n; ++i) dst[i] = static_cast<float>(depth[i]) / kDepthQuantization;
  return out;
}

torch::Tensor DepthTensor(const uint8_t* depth, int height, int width) {
  return torch::from_blob(const_cast<uint8_t*>(depth), {height, width}, torch::kUInt8).to(torch::kFloat) / 255.0f;
}

torch::Tensor RgbTensor(const uint8_t* rgb, int height, int width) {
  return torch::from_blob(const_cast<uint8_t*>(rgb), {height, width, 3}, torch::kUInt8)
             .permute({2, 0, 1})
             .to(torch::kFloat) /
         255.0f;
}

}  // namespace trackgym::policy
