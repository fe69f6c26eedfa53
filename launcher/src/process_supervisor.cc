#include "trackgym/launcher/process_supervisor.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace trackgym::launcher {

namespace {
int ExitCode(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

bool RestartsAfter(RestartPolicy policy, int code) {
  return policy == RestartPolicy::kAlways || (policy == RestartPolicy::kOnFailure && code != 0);
}
}  // namespace

ProcessSupervisor::ProcessSupervisor(std::chrono::milliseconds restart_delay) : restart_delay_(restart_delay) {}

ProcessSupervisor::~ProcessSupervisor() {
  for (Child& c : children_) {
    if (c.pid > 0) {
      ::kill(-c.pid, SIGKILL);
      ::waitpid(c.pid, nullptr, 0);
    }
  }
}

pid_t ProcessSupervisor::Spawn(const ChildSpec& spec, const std::vector<std::string>& args) {
  const int log = ::open(spec.log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot open " + spec.log_file + ": " + std::strerror(errno));
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    throw std::runtime_error("fork failed: " + std::string(std::strerror(errno)));
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);  // the launcher died before prctl
    // The launcher blocks shutdown signals in its threads; the child starts clean.
    sigset_t all;
    sigfillset(&all);
    ::sigprocmask(SIG_UNBLOCK, &all, nullptr);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) ::dup2(null, STDIN_FILENO);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "cannot execute %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(log);
  // Also here, so that a signal to the group right after fork() cannot miss it.
  ::setpgid(pid, pid);
  return pid;
}

void ProcessSupervisor::Start(const ChildSpec& spec) {
  Child child;
  child.spec = spec;
  child.pid = Spawn(spec, spec.argv);
  if (Child* existing = Find(spec.name)) {
    *existing = std::move(child);
  } else {
    children_.push_back(std::move(child));
  }
}

std::vector<ChildExit> ProcessSupervisor::Poll() {
  std::vector<ChildExit> exits;
  const auto now = std::chrono::steady_clock::now();
  for (Child& c : children_) {
    if (c.pid > 0) {
      int status = 0;
      if (::waitpid(c.pid, &status, WNOHANG) != c.pid) continue;
      c.pid = -1;
      const int code = ExitCode(status);
      ChildExit e{c.spec.name, code, RestartsAfter(c.spec.restart, code)};
      if (e.restarted) {
        c.awaiting_restart = true;
        c.restart_at = now + restart_delay_;
      }
      exits.push_back(e);
    } else if (c.awaiting_restart && now >= c.restart_at) {
      c.awaiting_restart = false;
      c.pid = Spawn(c.spec, c.spec.restart_argv.empty() ? c.spec.argv : c.spec.restart_argv);
      ++c.restarts;
      ++restarts_;
    }
  }
  return exits;
}

void ProcessSupervisor::Stop(const std::vector<std::string>& names, std::chrono::milliseconds timeout) {
  std::vector<Child*> stopping;
  for (const auto& name : names) {
    Child* c = Find(name);
    if (c == nullptr) continue;
    c->awaiting_restart = false;
    c->spec.restart = RestartPolicy::kNever;
    if (c->pid > 0) {
      ::kill(-c->pid, SIGTERM);  // its whole process group
      stopping.push_back(c);
    }
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (Child* c : stopping) {
    while (c->pid > 0) {
      int status = 0;
      if (::waitpid(c->pid, &status, WNOHANG) == c->pid) {
        c->pid = -1;
        break;
      }
      if (std::chrono::steady_clock::now() >= deadline) {
        ::kill(-c->pid, SIGKILL);
        ::waitpid(c->pid, nullptr, 0);
        c->pid = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
}

bool ProcessSupervisor::running(const std::string& name) const {
  const Child* c = Find(name);
  return c != nullptr && c->pid > 0;
}

pid_t ProcessSupervisor::pid(const std::string& name) const {
  const Child* c = Find(name);
  return c == nullptr ? -1 : c->pid;
}

std::map<std::string, int> ProcessSupervisor::RestartsByRole() const {
  std::map<std::string, int> by_role;
  for (const Child& c : children_) {
    if (c.restarts > 0) by_role[c.spec.name.substr(0, c.spec.name.find('-'))] += c.restarts;
  }
  return by_role;
}

std::string ProcessSupervisor::Table() const {
  std::ostringstream out;
  for (const Child& c : children_) {
    if (c.pid > 0) out << c.spec.name << ' ' << c.pid << '\n';
  }
  return out.str();
}

ProcessSupervisor::Child* ProcessSupervisor::Find(const std::string& name) {
  for (Child& c : children_) {
    if (c.spec.name == name) return &c;
  }
  return nullptr;
}

const ProcessSupervisor::Child* ProcessSupervisor::Find(const std::string& name) const {
  for (const Child& c : children_) {
    if (c.spec.name == name) return &c;
  }
  return nullptr;
}

}  // namespace trackgym::launcher
