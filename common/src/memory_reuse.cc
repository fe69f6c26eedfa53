#include "trackgym/common/memory_reuse.h"

#include <malloc.h>

namespace trackgym {

void KeepFreedMemoryForReuse() {
  mallopt(M_MMAP_THRESHOLD, 512 << 20);  // blocks up to 512 MB come from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);    // and freed heap is kept up to 1 GB
  mallopt(M_TOP_PAD, 64 << 20);          // grow the heap in 64 MB steps
}

}  // namespace trackgym
