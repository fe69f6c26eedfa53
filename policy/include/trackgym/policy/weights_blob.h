#pragma once
// WeightsBlob: every parameter of a Q-network in one contiguous buffer (in
// parameter order), what the learner broadcasts and actors load. float32
// round trips bit-exact; float16 halves the size for broadcast.
// Thread-safe for distinct networks. O(parameters).

#include <cstdint>
#include <string>
#include <vector>

#include "trackgym/common/status.h"
#include "trackgym/common/wire_enums.h"
#include "trackgym/learner/q_network.h"

namespace trackgym::learner {

struct WeightsBlob {
  std::string architecture;  // ArchitectureSignature of the network
  BlobDtype dtype = BlobDtype::kFloat32;
  uint64_t num_elements = 0;
  uint32_t checksum = 0;     // CRC-32 of bytes
  std::vector<uint8_t> bytes;
};

// "qnet1-<count>-<crc32 of every parameter name and shape>": equal exactly
// when two networks can exchange blobs.
std::string ArchitectureSignature(const QNetwork& network);

WeightsBlob ExportWeights(const QNetwork& network, BlobDtype dtype = BlobDtype::kFloat32);

// kInvalidArgument for another architecture or a size mismatch, kDataLoss
// for a checksum mismatch; the network is unchanged then.
Status ImportWeights(const WeightsBlob& blob, QNetwork& network);

}  // namespace trackgym::learner
