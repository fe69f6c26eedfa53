#pragma once
// CRC-32 (the zlib/IEEE polynomial) for weights blobs, checkpoints and log
// records. Thread-safe; O(n), ~1 GB/s.

#include <cstddef>
#include <cstdint>

namespace trackgym {

uint32_t Crc32(const void* data, size_t size, uint32_t seed = 0);

}  // namespace trackgym
