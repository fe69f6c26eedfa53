#include "trackgym/launcher/shm_janitor.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace trackgym::launcher {

namespace fs = std::filesystem;

std::set<std::string> FastDdsShmFiles(const std::string& shm_dir) {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(shm_dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("fastrtps_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0) names.insert(name);
  }
  return names;
}

namespace {

// Every /dev/shm path some readable process has open or mapped.
std::set<std::string> ShmInUse(const std::string& shm_dir) {
  std::set<std::string> used;
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::error_code fd_ec;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      const fs::path target = fs::read_symlink(fd.path(), link_ec);
      if (!link_ec && target.parent_path() == shm_dir) used.insert(target.filename().string());
    }
    std::ifstream maps(proc.path() / "maps");
    for (std::string line; std::getline(maps, line);) {
      const size_t at = line.find(shm_dir + "/");
      if (at == std::string::npos) continue;
      std::string name = line.substr(at + shm_dir.size() + 1);
      if (const size_t space = name.find(' '); space != std::string::npos) name.resize(space);
      used.insert(name);
    }
  }
  return used;
}

bool IsPortFileOfAnotherDomain(const std::string& name, int domain) {
  const size_t at = name.find("fastrtps_port");
  int port = 0;
  return at != std::string::npos && std::sscanf(name.c_str() + at, "fastrtps_port%d", &port) == 1 &&
         (port - 7400) / 250 != domain;
}

}  // namespace

std::set<std::string> OrphanedShmFiles(const std::set<std::string>& before, const std::string& shm_dir, int domain,
                                       ShmScope scope) {
  const std::set<std::string> used = ShmInUse(shm_dir);
  std::set<std::string> orphaned;
  for (const std::string& name : FastDdsShmFiles(shm_dir)) {
    if (before.count(name) || used.count(name)) continue;
    if (domain >= 0 && IsPortFileOfAnotherDomain(name, domain)) continue;
    if (scope == ShmScope::kDataSegmentsOnly && name.find("fastrtps_port") != std::string::npos) continue;
    orphaned.insert(name);
  }
  return orphaned;
}

int RemoveOrphanedShm(const std::set<std::string>& before, const std::string& shm_dir, int domain, ShmScope scope) {
  int removed = 0;
  for (const std::string& name : OrphanedShmFiles(before, shm_dir, domain, scope)) {
    std::error_code ec;
    if (fs::remove(fs::path(shm_dir) / name, ec)) ++removed;
  }
  return removed;
}

}  // namespace trackgym::launcher
