#include "trackgym/common/frame_codec.h"

#include <zstd.h>

#include <cstring>

namespace trackgym {

namespace {

// One zstd context per thread, reused: creating one per frame (what
// ZSTD_compress does) clears ~1 MB of tables each time and dominated ingest.
struct ZstdContexts {
  ZSTD_CCtx* compress = ZSTD_createCCtx();
  ZSTD_DCtx* decompress = ZSTD_createDCtx();
  ~ZstdContexts() {
    ZSTD_freeCCtx(compress);
    ZSTD_freeDCtx(decompress);
  }
};

ZstdContexts& Contexts() {
  thread_local ZstdContexts contexts;
  return contexts;
}

}  // namespace

msg::Frame EncodeFrame(const void* pixels, const FrameShape& shape, FrameCodec codec,
                       int zstd_level) {
  msg::Frame frame;
  frame.codec(static_cast<uint8_t>(codec));
  frame.dtype(static_cast<uint8_t>(shape.dtype));
  frame.height(shape.height);
  frame.width(shape.width);
  frame.channels(shape.channels);
  const size_t raw = shape.bytes();
  frame.raw_size(static_cast<uint32_t>(raw));
  auto& data = frame.data();
  if (codec == FrameCodec::kZstd) {
    data.resize(ZSTD_compressBound(raw));
    const size_t n = ZSTD_compressCCtx(Contexts().compress, data.data(), data.size(), pixels, raw, zstd_level);
    // Compressing into a ZSTD_compressBound buffer cannot fail.
    data.resize(ZSTD_isError(n) ? 0 : n);
  } else {
    data.resize(raw);
    std::memcpy(data.data(), pixels, raw);
  }
  return frame;
}

msg::Frame CompressForStorage(msg::Frame&& frame, int zstd_level) {
  if (static_cast<FrameCodec>(frame.codec()) != FrameCodec::kRaw) return std::move(frame);
  thread_local std::vector<uint8_t> scratch;
  const auto& raw = frame.data();
  scratch.resize(ZSTD_compressBound(raw.size()));
  const size_t n = ZSTD_compressCCtx(Contexts().compress, scratch.data(), scratch.size(), raw.data(), raw.size(),
                                     zstd_level);
  if (ZSTD_isError(n) || n >= raw.size()) return std::move(frame);
  frame.codec(static_cast<uint8_t>(FrameCodec::kZstd));
  frame.data().assign(scratch.begin(), scratch.begin() + static_cast<long>(n));
  return std::move(frame);
}

Status DecodeFrame(const msg::Frame& frame, std::vector<uint8_t>* out) {
  const size_t raw = frame.raw_size();
  out->resize(raw);
  switch (static_cast<FrameCodec>(frame.codec())) {
    case FrameCodec::kRaw:
      if (frame.data().size() != raw) return Status::DataLoss("raw frame size mismatch");
      std::memcpy(out->data(), frame.data().data(), raw);
      return Status::Ok();
    case FrameCodec::kZstd: {
      const size_t n =
          ZSTD_decompressDCtx(Contexts().decompress, out->data(), raw, frame.data().data(), frame.data().size());
      if (ZSTD_isError(n)) return Status::DataLoss(std::string("zstd: ") + ZSTD_getErrorName(n));
      if (n != raw) return Status::DataLoss("zstd frame decoded to the wrong size");
      return Status::Ok();
    }
  }
  return Status::InvalidArgument("unknown frame codec " + std::to_string(frame.codec()));
}

}  // namespace trackgym
