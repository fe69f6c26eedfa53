#include "trackgym/actor/observation_encoder.h"

#include "trackgym/common/frame_codec.h"
#include "trackgym/policy/frame_contract.h"

namespace trackgym::actor {

ObservationEncoder::ObservationEncoder(double max_depth, bool use_rgb, int zstd_level)
    : max_depth_(max_depth), use_rgb_(use_rgb), zstd_level_(zstd_level) {}

EncodedObservation ObservationEncoder::Quantize(const sim::Observation& observation) const {
  const sim::RgbdFrame& camera = observation.camera;
  EncodedObservation out;
  out.height = camera.height;
  out.width = camera.width;
  out.depth.resize(camera.depth.size());
  const policy::DepthQuantizer quantize(max_depth_);
  for (size_t i = 0; i < camera.depth.size(); ++i) out.depth[i] = quantize(camera.depth[i]);
  if (use_rgb_) out.rgb = camera.rgb;
  out.vector.assign(observation.vector.begin(), observation.vector.end());
  return out;
}

EncodedObservation ObservationEncoder::Encode(const sim::Observation& observation) const {
  EncodedObservation out = Quantize(observation);
  const auto h = static_cast<uint16_t>(out.height);
  const auto w = static_cast<uint16_t>(out.width);
  out.depth_frame = EncodeFrame(out.depth.data(), {h, w, 1, FrameDtype::kUint16}, FrameCodec::kZstd, zstd_level_);
  if (use_rgb_) {
    out.rgb_frame = EncodeFrame(out.rgb.data(), {h, w, 3, FrameDtype::kUint8}, FrameCodec::kZstd, zstd_level_);
  }
  return out;
}

}  // namespace trackgym::actor
