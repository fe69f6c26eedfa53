#pragma once
// RunDirectoryLock: one training run per run directory. Holds an exclusive
// flock(2) on DIR/LOCK, with the holder's pid written in it, for as long as
// the lock object lives — and as long as any child process started after it
// lives, because the descriptor is inherited across fork and exec on purpose:
// a run directory stays busy until the last process writing into it (a
// learner saving its final checkpoint after its launcher died) has exited.
// The kernel drops the lock when they are gone, however they die.
//
// Acquire and WaitUntilFree block at most for `timeout`; not thread-safe.

#include <chrono>
#include <memory>
#include <string>

#include "trackgym/common/status.h"

namespace trackgym {

class RunDirectoryLock {
 public:
  // kUnavailable, naming the holder's pid, when another process holds it;
  // kInternal when DIR/LOCK cannot be opened.
  static Status Acquire(const std::string& dir, std::unique_ptr<RunDirectoryLock>* out);
  // kOk once no process holds the lock (taking and releasing it), kTimeout
  // after `timeout`.
  static Status WaitUntilFree(const std::string& dir, std::chrono::milliseconds timeout);

  ~RunDirectoryLock();
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;

 private:
  explicit RunDirectoryLock(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace trackgym
