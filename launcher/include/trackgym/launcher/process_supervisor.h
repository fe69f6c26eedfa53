#pragma once
// ProcessSupervisor: the child processes of `trackgym train`. Each child runs
// in its own process group (so that a terminal's Ctrl-C reaches only the
// launcher, which then stops children in order), gets SIGTERM if the
// launcher dies, and writes stdout and stderr to its log file (appended).
//
// Called from one thread. Poll() reaps children without blocking and
// restarts, after `restart_delay`, those whose RestartPolicy says so.

#include <sys/types.h>

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace trackgym::launcher {

enum class RestartPolicy {
  kNever,      // its exit is reported, nothing more
  kAlways,     // restarted however it exits (actors)
  kOnFailure,  // restarted unless it exited with code 0 (servers that can finish their work)
};

struct ChildSpec {
  std::string name;               // "replay", "learner", "actor-0", ...: the role, then "-" and an index
  std::vector<std::string> argv;  // argv[0]: path of the executable
  std::string log_file;
  RestartPolicy restart = RestartPolicy::kNever;
  std::vector<std::string> restart_argv;  // argv of every restart (e.g. with --resume); empty: argv
};

struct ChildExit {
  std::string name;
  int code = 0;                   // exit status, or 128 + signal
  bool restarted = false;
};

class ProcessSupervisor {
 public:
  explicit ProcessSupervisor(std::chrono::milliseconds restart_delay = std::chrono::milliseconds(1000));
  ~ProcessSupervisor();  // SIGKILLs and reaps anything still running
  ProcessSupervisor(const ProcessSupervisor&) = delete;
  ProcessSupervisor& operator=(const ProcessSupervisor&) = delete;

  // Throws std::runtime_error if the process cannot be started.
  void Start(const ChildSpec& spec);
  // Reaps exited children; restarts those due. Returns what exited.
  std::vector<ChildExit> Poll();
  // SIGTERM to the named children's process groups, then waits up to
  // `timeout` for them, then SIGKILLs what is left. Names with no running child are ignored.
  void Stop(const std::vector<std::string>& names, std::chrono::milliseconds timeout);

  bool running(const std::string& name) const;
  pid_t pid(const std::string& name) const;  // -1 when not running
  int restarts() const { return restarts_; }
  // Restarts by role: the name up to its first '-' ("actor-1" → "actor").
  std::map<std::string, int> RestartsByRole() const;
  // "name pid" per running child, one per line (written into the run directory).
  std::string Table() const;

 private:
  struct Child {
    ChildSpec spec;
    pid_t pid = -1;
    std::chrono::steady_clock::time_point restart_at{};
    bool awaiting_restart = false;
    int restarts = 0;
  };
  pid_t Spawn(const ChildSpec& spec, const std::vector<std::string>& argv);
  Child* Find(const std::string& name);
  const Child* Find(const std::string& name) const;

  std::chrono::milliseconds restart_delay_;
  std::vector<Child> children_;
  int restarts_ = 0;
};

}  // namespace trackgym::launcher
