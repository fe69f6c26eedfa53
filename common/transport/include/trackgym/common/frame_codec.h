#pragma once
// Encoding camera frames into msg::Frame (raw or zstd) and back.
// Thread-safe (one reused zstd context per thread). O(bytes).

#include <trackgym/msg/Experience.h>

#include <cstdint>
#include <vector>

#include "trackgym/common/status.h"
#include "trackgym/common/wire_enums.h"

namespace trackgym {

struct FrameShape {
  uint16_t height = 0;
  uint16_t width = 0;
  uint16_t channels = 0;
  FrameDtype dtype = FrameDtype::kUint8;

  size_t bytes() const {
    return size_t{height} * width * channels * FrameDtypeSize(static_cast<uint8_t>(dtype));
  }
};

// `pixels` holds shape.bytes() bytes, HWC row-major.
msg::Frame EncodeFrame(const void* pixels, const FrameShape& shape, FrameCodec codec,
                       int zstd_level = 1);

// For storage: a raw frame zstd-compressed when that makes it smaller, else
// kept raw (random-looking pixels do not compress); other frames unchanged.
msg::Frame CompressForStorage(msg::Frame&& frame, int zstd_level = 1);

// Decodes into `out` (resized to raw_size). kDataLoss if the data does not
// decode to exactly raw_size bytes; kInvalidArgument for an unknown codec.
Status DecodeFrame(const msg::Frame& frame, std::vector<uint8_t>* out);

}  // namespace trackgym
