#include "trackgym/common/checksum.h"

#include <zlib.h>

#include <algorithm>
#include <limits>

namespace trackgym {

uint32_t Crc32(const void* data, size_t size, uint32_t seed) {
  // zlib takes a uInt length: feed large buffers in pieces.
  const auto* bytes = static_cast<const Bytef*>(data);
  uLong crc = seed;
  while (size > 0) {
    const size_t piece = std::min<size_t>(size, std::numeric_limits<uInt>::max());
    crc = crc32(crc, bytes, static_cast<uInt>(piece));
    bytes += piece;
    size -= piece;
  }
  return static_cast<uint32_t>(crc);
}

}  // namespace trackgym
