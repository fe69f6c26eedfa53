#pragma once
// The Fast DDS shared-memory files a test on `domain` left behind (port
// files of other domains left out: see launcher::OrphanedShmFiles).

#include <set>
#include <string>
#include <vector>

#include "trackgym/launcher/shm_janitor.h"

namespace trackgym::testing {

inline std::vector<std::string> LeftBehindShmFiles(const std::set<std::string>& before, int domain) {
  const auto left = launcher::OrphanedShmFiles(before, "/dev/shm", domain);
  return {left.begin(), left.end()};
}

}  // namespace trackgym::testing
