#pragma once
// C++ names for the small enumerations carried as octets on the wire (the IDL
// keeps them as octets so that a bad value is a validation error, not UB).

#include <cstddef>
#include <cstdint>

namespace trackgym {

enum class FrameCodec : uint8_t { kRaw = 0, kZstd = 1 };
enum class FrameDtype : uint8_t { kUint8 = 0, kFloat32 = 1, kUint16 = 2 };
enum class StepEnd : uint8_t { kNone = 0, kTerminated = 1, kTruncated = 2 };
enum class BlobDtype : uint8_t { kFloat32 = 0, kFloat16 = 1 };
enum class Termination : uint8_t {
  kNone = 0,
  kIntercepted = 1,
  kCollision = 2,
  kGeofence = 3,
  kReturnCutoff = 4,
  kTimeLimit = 5,
};

inline constexpr uint8_t kMaxFrameCodec = 1;
inline constexpr uint8_t kMaxFrameDtype = 2;
inline constexpr uint8_t kMaxStepEnd = 2;
inline constexpr uint8_t kMaxBlobDtype = 1;
inline constexpr uint8_t kMaxTermination = 5;

// Bytes per element; 0 for an unknown dtype.
inline size_t FrameDtypeSize(uint8_t dtype) {
  switch (static_cast<FrameDtype>(dtype)) {
    case FrameDtype::kUint8: return 1;
    case FrameDtype::kFloat32: return 4;
    case FrameDtype::kUint16: return 2;
  }
  return 0;
}

const char* TerminationName(Termination termination);

}  // namespace trackgym
