#pragma once
// The Fast DDS shared-memory files a test on `domain` left behind (port
// files of other domains left out: see launcher::OrphanedShmFiles).
// LeftBehindPortFiles takes only port files: a test that runs beside others
// cannot tell their killed processes' data segments from its own.

#include <set>
#include <string>
#include <vector>

#include "trackgym/launcher/shm_janitor.h"

namespace trackgym::testing {

inline std::vector<std::string> LeftBehindShmFiles(const std::set<std::string>& before, int domain) {
  const auto left = launcher::OrphanedShmFiles(before, "/dev/shm", domain);
  return {left.begin(), left.end()};
}

inline std::vector<std::string> LeftBehindPortFiles(const std::set<std::string>& before, int domain) {
  std::vector<std::string> ports;
  for (const std::string& name : LeftBehindShmFiles(before, domain)) {
    if (name.find("fastrtps_port") != std::string::npos) ports.push_back(name);
  }
  return ports;
}

}  // namespace trackgym::testing
