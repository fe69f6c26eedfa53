#pragma once
// Fast DDS shared-memory files (/dev/shm/fastrtps_*, and the named semaphores
// that lock its ports, /dev/shm/sem.fastrtps_port*_mutex) are removed by a
// process that exits cleanly, but not by one that was killed (SIGKILL, crash). After
// a run, the launcher removes the files that appeared during the run and that
// no live process still has open or mapped. O(processes × their maps).

#include <set>
#include <string>

namespace trackgym::launcher {

// Names of the Fast DDS files in `shm_dir` now.
std::set<std::string> FastDdsShmFiles(const std::string& shm_dir = "/dev/shm");

// Files of `shm_dir` not in `before` that no live process has open or
// mapped: what killed processes left behind (a running process's files are
// in use, so another program's live participants are never listed). With
// `domain` >= 0, port files (fastrtps_port<N>*, sem.fastrtps_port<N>_mutex)
// of other domains are left out: another program's port files can be
// unmapped for a moment while they are in use (port N is domain
// (N - 7400) / 250).
std::set<std::string> OrphanedShmFiles(const std::set<std::string>& before, const std::string& shm_dir = "/dev/shm",
                                       int domain = -1);

// Removes OrphanedShmFiles(before, shm_dir, domain); returns how many it removed.
int RemoveOrphanedShm(const std::set<std::string>& before, const std::string& shm_dir = "/dev/shm", int domain = -1);

}  // namespace trackgym::launcher
