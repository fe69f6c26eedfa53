#include "trackgym/common/frame_codec.h"

#include <gtest/gtest.h>

#include <cstring>

#include "trackgym/common/checksum.h"

namespace trackgym {
namespace {

std::vector<float> DepthRamp(size_t n) {
  std::vector<float> depth(n);
  for (size_t i = 0; i < n; ++i) depth[i] = 0.5f + 0.01f * static_cast<float>(i % 300);
  return depth;
}

TEST(FrameCodecTest, ZstdRoundTripIsExactAndSmallerForSmoothDepth) {
  const FrameShape shape{45, 128, 1, FrameDtype::kFloat32};
  const auto depth = DepthRamp(45 * 128);
  const msg::Frame frame = EncodeFrame(depth.data(), shape, FrameCodec::kZstd);
  EXPECT_EQ(frame.raw_size(), shape.bytes());
  EXPECT_LT(frame.data().size(), shape.bytes() / 2);
  std::vector<uint8_t> decoded;
  ASSERT_TRUE(DecodeFrame(frame, &decoded).ok());
  ASSERT_EQ(decoded.size(), shape.bytes());
  EXPECT_EQ(std::memcmp(decoded.data(), depth.data(), decoded.size()), 0);
}

TEST(FrameCodecTest, RawRoundTripIsExact) {
  const FrameShape shape{3, 4, 3, FrameDtype::kUint8};
  std::vector<uint8_t> rgb(shape.bytes());
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<uint8_t>(i * 7);
  const msg::Frame frame = EncodeFrame(rgb.data(), shape, FrameCodec::kRaw);
  std::vector<uint8_t> decoded;
  ASSERT_TRUE(DecodeFrame(frame, &decoded).ok());
  EXPECT_EQ(decoded, rgb);
}

TEST(FrameCodecTest, CorruptZstdDataIsDataLossNotACrash) {
  const FrameShape shape{45, 128, 1, FrameDtype::kFloat32};
  const auto depth = DepthRamp(45 * 128);
  msg::Frame frame = EncodeFrame(depth.data(), shape, FrameCodec::kZstd);
  frame.data().resize(frame.data().size() / 2);
  std::vector<uint8_t> decoded;
  EXPECT_EQ(DecodeFrame(frame, &decoded).code(), StatusCode::kDataLoss);
}

TEST(ChecksumTest, MatchesTheStandardCrc32CheckValue) {
  // The CRC-32 check value of "123456789" in every reference table.
  EXPECT_EQ(Crc32("123456789", 9), 0xCBF43926u);
  // Incremental use equals one pass.
  EXPECT_EQ(Crc32("6789", 4, Crc32("12345", 5)), 0xCBF43926u);
}

}  // namespace
}  // namespace trackgym
