#include "trackgym/common/memory_reuse.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace trackgym {

void KeepFreedMemoryForReuse() {
  mallopt(M_MMAP_THRESHOLD, 512 << 20);  // blocks up to 512 MB come from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);    // and freed heap is kept up to 1 GB
  mallopt(M_TOP_PAD, 64 << 20);          // grow the heap in 64 MB steps
}

void BackMallocWithHugePages(char** argv) {
  constexpr char kTunable[] = "glibc.malloc.hugetlb=1";
  const char* current = std::getenv("GLIBC_TUNABLES");
  const std::string tunables = current ? current : "";
  if (tunables.find("glibc.malloc.hugetlb=") != std::string::npos) return;
  const std::string updated = tunables.empty() ? kTunable : tunables + ":" + kTunable;
  if (::setenv("GLIBC_TUNABLES", updated.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  // exec failed: run on as we are; the setting then only reaches children.
}

}  // namespace trackgym
