#pragma once
// A directory of the fuzz target's own under /tmp, made on first use and
// kept for the process's life: targets whose input is a file write it there.

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace trackgym::fuzz {

inline const std::string& ScratchDir() {
  static const std::string dir = [] {
    char path[] = "/tmp/trackgym-fuzz-XXXXXX";
    if (::mkdtemp(path) == nullptr) std::abort();
    return std::string(path);
  }();
  return dir;
}

}  // namespace trackgym::fuzz
