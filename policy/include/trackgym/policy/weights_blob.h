#pragma once
// WeightsBlob: every parameter of a Q-network in one contiguous buffer (in
// parameter order), what the learner broadcasts and actors load. float32
// round trips bit-exact; float16 halves the size for broadcast. Made and
// loaded by network_weights.h; no LibTorch here, so code that only moves
// blobs (the weights message) does not compile against it.

#include <cstdint>
#include <string>
#include <vector>

#include "trackgym/common/wire_enums.h"

namespace trackgym::policy {

struct WeightsBlob {
  std::string architecture;  // ArchitectureSignature of the network
  BlobDtype dtype = BlobDtype::kFloat32;
  uint64_t num_elements = 0;
  uint32_t checksum = 0;     // CRC-32 of bytes
  std::vector<uint8_t> bytes;
};

}  // namespace trackgym::policy
