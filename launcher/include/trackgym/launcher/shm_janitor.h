#pragma once
// Fast DDS shared-memory files (/dev/shm/fastrtps_*, and the named semaphores
// that lock its ports, /dev/shm/sem.fastrtps_port*_mutex) are removed by a
// process that exits cleanly, but not by one that was killed (SIGKILL, crash). After
// a run, the launcher removes the files that appeared during the run and that
// no live process still has open or mapped. O(processes × their maps).

#include <set>
#include <string>

namespace trackgym::launcher {

// Which orphaned files to take. Port files (fastrtps_port<N>*,
// sem.fastrtps_port<N>_mutex) are mapped only for a moment by the processes
// that use them, so while a run's processes live one of theirs can look
// orphaned, and removing it breaks the locking of a live port (the likely
// cause of a chaos run's stall: every actor blocked writing experience after
// a replay-server restart, while the janitor had run). Fast DDS itself replaces a dead process's port when its
// successor opens it ("NOT Healthy ... Removed"). Data segments are mapped
// for their owner's whole life, so an unmapped one is a dead process's.
enum class ShmScope {
  kAll,               // after the run: every process of it has exited
  kDataSegmentsOnly,  // during the run: no port file
};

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
                                       int domain = -1, ShmScope scope = ShmScope::kAll);

// Removes OrphanedShmFiles(before, shm_dir, domain, scope); returns how many it removed.
int RemoveOrphanedShm(const std::set<std::string>& before, const std::string& shm_dir = "/dev/shm", int domain = -1,
                      ShmScope scope = ShmScope::kAll);

}  // namespace trackgym::launcher
