#pragma once
// ChildProcess: runs another executable for multi-process tests. The
// destructor kills (SIGKILL) and reaps a child still running.

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace trackgym::testing {

class ChildProcess {
 public:
  // Starts `argv[0]` with arguments; throws std::runtime_error if it cannot.
  explicit ChildProcess(const std::vector<std::string>& argv);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  void Signal(int sig) const;
  // Exit status (or 128 + signal) once it ends; nullopt on timeout.
  std::optional<int> Wait(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

// Waits until `path` exists; false on timeout.
bool WaitForFile(const std::string& path, std::chrono::milliseconds timeout);

// A fresh empty directory under the system temp dir, removed by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace trackgym::testing
