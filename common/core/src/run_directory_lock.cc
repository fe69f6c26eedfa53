#include "trackgym/common/run_directory_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <thread>

namespace trackgym {
namespace {

// The pid the holder wrote, or "?" when unreadable.
std::string HolderPid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof(buf) - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "?" : pid;
}

}  // namespace

Status RunDirectoryLock::Acquire(const std::string& dir, std::unique_ptr<RunDirectoryLock>* out) {
  const std::string path = dir + "/LOCK";
  // Without O_CLOEXEC: children inherit the lock (see the header).
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd < 0) return Status::Internal("cannot open " + path + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = HolderPid(fd);
    ::close(fd);
    return Status::Unavailable(dir + " is in use by another run (pid " + holder +
                               " or a process it started); wait for it to end or stop it");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The lock holds without the pid; only the message of a second run suffers.
  }
  out->reset(new RunDirectoryLock(fd));
  return Status::Ok();
}

Status RunDirectoryLock::WaitUntilFree(const std::string& dir, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const int fd = ::open((dir + "/LOCK").c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return Status::Ok();  // never locked
    const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    ::close(fd);
    if (free) return Status::Ok();
    if (std::chrono::steady_clock::now() >= deadline) {
      return Status::Timeout(dir + " is still in use by another run after " +
                             std::to_string(timeout.count() / 1000) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
}

RunDirectoryLock::~RunDirectoryLock() { ::close(fd_); }

}  // namespace trackgym
