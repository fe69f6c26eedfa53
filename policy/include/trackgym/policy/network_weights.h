#pragma once
// A Q-network's weights as a WeightsBlob, and back. Thread-safe for distinct
// networks. O(parameters).

#include <string>

#include "trackgym/common/status.h"
#include "trackgym/common/wire_enums.h"
#include "trackgym/policy/q_network.h"
#include "trackgym/policy/weights_blob.h"

namespace trackgym::policy {

// "qnet1-<count>-<crc32 of every parameter name and shape>": equal exactly
// when two networks can exchange blobs.
std::string ArchitectureSignature(const QNetwork& network);

WeightsBlob ExportWeights(const QNetwork& network, BlobDtype dtype = BlobDtype::kFloat32);

// kInvalidArgument for another architecture or a size mismatch; the network
// is unchanged then. The checksum is not verified here: it is verified once
// where a blob crosses a trust boundary — ValidateWeights for a weights
// message, the checkpoint reader for a file — and a blob made in this
// process needs none.
Status ImportWeights(const WeightsBlob& blob, QNetwork& network);

}  // namespace trackgym::policy
