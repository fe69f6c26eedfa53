#pragma once
// The Fast DDS shared-memory files a test left behind. Port files of other
// domains are left out: a test beside this one on another domain may leave
// its port mutexes (sem.fastrtps_port<N>_mutex) for a while after a clean
// exit. Port N belongs to domain (N - 7400) / 250.

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "trackgym/launcher/shm_janitor.h"

namespace trackgym::testing {

inline std::vector<std::string> LeftBehindShmFiles(const std::set<std::string>& before, int domain) {
  std::vector<std::string> left;
  for (const std::string& name : launcher::OrphanedShmFiles(before)) {
    const size_t at = name.find("fastrtps_port");
    int port = 0;
    if (at != std::string::npos && std::sscanf(name.c_str() + at, "fastrtps_port%d", &port) == 1 &&
        (port - 7400) / 250 != domain) {
      continue;
    }
    left.push_back(name);
  }
  return left;
}

}  // namespace trackgym::testing
