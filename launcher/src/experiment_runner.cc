#include "trackgym/launcher/experiment_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "trackgym/common/config_loader.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/common/run_directory_lock.h"
#include "trackgym/launcher/duration.h"
#include "trackgym/launcher/experiment_eta.h"
#include "trackgym/launcher/experiment_report.h"
#include "trackgym/learner/load_policy.h"

namespace trackgym::launcher {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr char kDoneMarker[] = "DONE";
constexpr char kSpecFile[] = "spec.yaml";

std::string MarkCheckpoint(const std::string& run_dir, int64_t episodes) {
  return run_dir + "/marks/episodes-" + std::to_string(episodes);
}

bool Complete(const std::string& checkpoint) { return fs::is_regular_file(checkpoint + "/MANIFEST"); }

// Side by side, how often the runner prints each training's latest progress line.
constexpr auto kProgressPeriod = 60s;

// The last non-empty line of the file at `path` ("" when there is none).
std::string LastLine(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return "";
  const std::streamoff size = in.tellg();
  const std::streamoff tail = std::min<std::streamoff>(size, 4096);
  std::string text(static_cast<size_t>(tail), '\0');
  in.seekg(size - tail);
  in.read(text.data(), tail);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const size_t start = text.find_last_of("\r\n");
  return start == std::string::npos ? text : text.substr(start + 1);
}

}  // namespace

void ExperimentRunner::Create(const ExperimentSpec& spec, const std::string& dir) {
  if (fs::exists(fs::path(dir) / kSpecFile)) {
    throw std::runtime_error(dir + " already holds an experiment; continue it with --resume " + dir);
  }
  fs::create_directories(dir);
  if (Status s = ReplaceFileAtomically(
          dir + "/" + kSpecFile,
          "# The experiment as `trackgym experiment` loaded it; --resume reads this file.\n" + ConfigToYaml(spec));
      !s.ok()) {
    throw std::runtime_error(s.message());
  }
}

ExperimentRunner::ExperimentRunner(std::string dir, std::string trackgym_path)
    : spec_(LoadExperimentSpec(dir + "/" + kSpecFile)), dir_(std::move(dir)), trackgym_(std::move(trackgym_path)) {}

std::vector<ExperimentRunner::GridRun> ExperimentRunner::Grid() const {
  std::vector<GridRun> grid;
  for (const ExperimentMethod& method : spec_.methods) {
    for (uint64_t seed : spec_.seeds) {
      for (const ExperimentStage& stage : spec_.stages) {
        grid.push_back({&method, seed, &stage, ExperimentRunDir(dir_, method.name, seed, stage.name)});
      }
    }
  }
  return grid;
}

double ExperimentRunner::RemainingSeconds(const std::vector<GridRun>& grid) const {
  std::vector<PlannedRun> planned;
  for (const GridRun& run : grid) {
    const bool done = fs::exists(run.dir + "/" + kDoneMarker);
    planned.push_back({run.stage->name, run.stage->max_episodes, done, done ? RunTrainSeconds(run.dir) : 0});
  }
  return RemainingExperimentSeconds(planned);
}

std::vector<std::vector<size_t>> ExperimentRunner::Chains(const std::vector<GridRun>& grid) {
  std::vector<std::vector<size_t>> chains;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (chains.empty() || grid[chains.back().front()].method != grid[i].method ||
        grid[chains.back().front()].seed != grid[i].seed) {
      chains.emplace_back();
    }
    chains.back().push_back(i);
  }
  return chains;
}

int ExperimentRunner::Run() {
  const std::vector<GridRun> grid = Grid();
  for (const GridRun& run : grid) {
    if (fs::exists(run.dir + "/" + kDoneMarker)) DiscardReplayData(run);
  }
  const std::vector<std::vector<size_t>> chains = Chains(grid);
  std::vector<Training> trainings;
  size_t next_chain = 0;
  int result = kDone;
  // Starts the first run of `training`'s chain from `training.position` on
  // that is not done; false when none is left or it did not start.
  const auto start_next = [&](Training& training) {
    const std::vector<size_t>& chain = chains[training.chain];
    while (training.position < chain.size() &&
           fs::exists(grid[chain[training.position]].dir + "/" + kDoneMarker)) {
      ++training.position;
    }
    if (training.position == chain.size()) return false;
    training.run = chain[training.position];
    const GridRun& run = grid[training.run];
    const double eta = RemainingSeconds(grid) / spec_.parallel;
    std::printf("\n[experiment] run %zu of %zu: %s, seed %llu, stage %s%s%s\n", training.run + 1, grid.size(),
                run.method->name.c_str(), static_cast<unsigned long long>(run.seed), run.stage->name.c_str(),
                spec_.parallel > 1 ? (" (its output: " + TrainingLog(run) + ")").c_str() : "",
                eta > 0 ? (" (the rest of the experiment: ~" + FormatHms(eta) + ")").c_str() : "");
    std::fflush(stdout);
    training.pid = StartTraining(run);
    if (training.pid < 0) result = kFailed;
    return training.pid >= 0;
  };

  while (true) {
    while (result == kDone && !stop_ && trainings.size() < static_cast<size_t>(spec_.parallel) &&
           next_chain < chains.size()) {
      Training training{next_chain++, 0, 0, -1, false};
      if (start_next(training)) trainings.push_back(training);
    }
    if (trainings.empty()) break;
    const auto [ended, code] = WaitForAny(trainings, result != kDone, grid);
    Training training = trainings[ended];
    trainings.erase(trainings.begin() + static_cast<std::ptrdiff_t>(ended));
    const GridRun& run = grid[training.run];
    if (stop_) {
      result = kStopped;
      continue;
    }
    if (result != kDone) continue;  // another run failed: the rest only stop
    if (int r = TrainingResult(run, code); r != kDone) {
      result = r;
      continue;
    }
    if (int r = Evaluate(run); r != kDone) {
      result = r;
      continue;
    }
    DiscardReplayData(run);
    Report();
    ++training.position;
    if (start_next(training)) trainings.push_back(training);
  }
  if (result != kDone) return result;
  if (stop_) return kStopped;
  Report();
  std::printf("[experiment] done: %zu runs; %s/table.md\n", grid.size(), dir_.c_str());
  return kDone;
}

std::string ExperimentRunner::TrainingLog(const GridRun& run) const {
  return fs::path(run.dir).parent_path().string() + "/" + run.stage->name + ".log";
}

int ExperimentRunner::StartTraining(const GridRun& run) {
  const bool resume = fs::exists(run.dir + "/config.yaml");
  std::vector<std::string> args{trackgym_, "train"};
  if (resume) {
    // A killed runner's training may still be saving its final checkpoints.
    if (Status s = RunDirectoryLock::WaitUntilFree(run.dir, 10min); !s.ok()) {
      std::fprintf(stderr, "[experiment] %s\n", s.ToString().c_str());
      return -1;
    }
    args.insert(args.end(), {"--resume", run.dir});
  } else {
    std::string init_from;
    if (!run.stage->init_from.empty()) {
      const ExperimentStage* source = nullptr;
      for (const ExperimentStage& s : spec_.stages) {
        if (s.name == run.stage->init_from) source = &s;
      }
      init_from = MarkCheckpoint(ExperimentRunDir(dir_, run.method->name, run.seed, source->name),
                                 source->max_episodes);
      if (!Complete(init_from)) {
        std::fprintf(stderr, "[experiment] %s: no complete checkpoint %s to start from\n", run.dir.c_str(),
                     init_from.c_str());
        return -1;
      }
    }
    const run::RunConfig config = ExperimentRunConfig(spec_, *run.method, *run.stage, run.seed, init_from);
    const std::string config_path = fs::path(run.dir).parent_path().string() + "/" + run.stage->name + ".yaml";
    fs::create_directories(fs::path(run.dir).parent_path());
    if (Status s = ReplaceFileAtomically(config_path, ConfigToYaml(config)); !s.ok()) {
      std::fprintf(stderr, "[experiment] %s\n", s.ToString().c_str());
      return -1;
    }
    args.insert(args.end(), {"--config", config_path, "--run-dir", run.dir});
  }
  args.insert(args.end(), {"--duration", run.stage->duration});
  if (spec_.actors > 0) args.insert(args.end(), {"--actors", std::to_string(spec_.actors)});

  // Side by side, each training writes to its own log instead of the terminal.
  int log_fd = -1;
  if (spec_.parallel > 1) {
    const std::string log = TrainingLog(run);
    log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) {
      std::fprintf(stderr, "[experiment] cannot open %s: %s\n", log.c_str(), std::strerror(errno));
      return -1;
    }
  }
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::fprintf(stderr, "[experiment] fork: %s\n", std::strerror(errno));
    if (log_fd >= 0) ::close(log_fd);
    return -1;
  }
  if (pid == 0) {
    // Its own process group: a terminal's Ctrl-C reaches only this runner,
    // which then stops the training with one SIGTERM.
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    if (log_fd >= 0 && (::dup2(log_fd, STDOUT_FILENO) < 0 || ::dup2(log_fd, STDERR_FILENO) < 0)) ::_exit(127);
    sigset_t all;
    sigfillset(&all);
    ::sigprocmask(SIG_UNBLOCK, &all, nullptr);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "cannot execute %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  if (log_fd >= 0) ::close(log_fd);
  return pid;
}

int ExperimentRunner::TrainingResult(const GridRun& run, int exit_code) const {
  if (exit_code != 0) {
    std::fprintf(stderr, "[experiment] trackgym train for %s exited with code %d (its logs: %s/logs%s)\n",
                 run.dir.c_str(), exit_code, run.dir.c_str(),
                 spec_.parallel > 1 ? (", " + TrainingLog(run)).c_str() : "");
    return kFailed;
  }
  if (!Complete(MarkCheckpoint(run.dir, run.stage->max_episodes))) {
    std::fprintf(stderr,
                 "[experiment] %s ended before %lld episodes (the stage's duration %s?); "
                 "continue it with trackgym experiment --resume %s\n",
                 run.dir.c_str(), static_cast<long long>(run.stage->max_episodes), run.stage->duration.c_str(),
                 dir_.c_str());
    return kFailed;
  }
  return kDone;
}

std::pair<size_t, int> ExperimentRunner::WaitForAny(std::vector<Training>& trainings, bool stop_all,
                                                     const std::vector<GridRun>& grid) {
  auto next_progress = std::chrono::steady_clock::now() + kProgressPeriod;
  while (true) {
    for (size_t i = 0; i < trainings.size(); ++i) {
      int status = 0;
      const pid_t r = ::waitpid(trainings[i].pid, &status, WNOHANG);
      if (r == trainings[i].pid) return {i, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)};
      if (r < 0 && errno != EINTR) return {i, 1};
    }
    if (stop_ || stop_all) {
      for (Training& t : trainings) {
        if (!t.signalled) ::kill(-t.pid, SIGTERM);
        t.signalled = true;
      }
    }
    if (spec_.parallel > 1 && std::chrono::steady_clock::now() >= next_progress) {
      for (const Training& t : trainings) {
        const GridRun& run = grid[t.run];
        std::printf("[experiment] %s, seed %llu, %s: %s\n", run.method->name.c_str(),
                    static_cast<unsigned long long>(run.seed), run.stage->name.c_str(),
                    LastLine(TrainingLog(run)).c_str());
      }
      std::fflush(stdout);
      next_progress += kProgressPeriod;
    }
    std::this_thread::sleep_for(200ms);
  }
}

int ExperimentRunner::Evaluate(const GridRun& run) {
  const run::RunConfig config = LoadConfig<run::RunConfig>(run.dir + "/config.yaml");
  EvaluationOptions options;
  options.episodes = spec_.evaluation.episodes;
  options.seed = spec_.evaluation.seed;
  std::vector<MarkEvaluation> marks;
  for (int64_t episodes : run.stage->EvaluatedMarks()) {
    const std::string checkpoint = MarkCheckpoint(run.dir, episodes);
    MarkEvaluation m;
    m.episodes = episodes;
    learner::LoadedPolicy policy;
    if (Status s = learner::LoadPolicy(checkpoint, run::ActingModel(config), options.seed, &policy); !s.ok()) {
      std::fprintf(stderr, "[experiment] %s\n", s.ToString().c_str());
      return kFailed;
    }
    m.update = policy.updates;
    m.result = EvaluatePolicy(EvaluationEnv(config), run::ActingModel(config), policy.policy.get(), options,
                              [this] { return !stop_; });
    if (stop_) return kStopped;
    std::printf("[experiment] %s, seed %llu, %s at %lld episodes: success %.0f%%, reward %.1f\n",
                run.method->name.c_str(), static_cast<unsigned long long>(run.seed), run.stage->name.c_str(),
                static_cast<long long>(episodes), 100 * m.result.success_rate(), m.result.mean_return());
    marks.push_back(m);
  }
  if (Status s = WriteMarkEvaluations(run.dir + "/marks.csv", marks); !s.ok()) {
    std::fprintf(stderr, "[experiment] %s\n", s.ToString().c_str());
    return kFailed;
  }
  if (Status s = ReplaceFileAtomically(run.dir + "/" + kDoneMarker,
                                      "train_seconds " + std::to_string(RunTrainSeconds(run.dir)) + "\n");
      !s.ok()) {
    std::fprintf(stderr, "[experiment] %s\n", s.ToString().c_str());
    return kFailed;
  }
  return kDone;
}

void ExperimentRunner::DiscardReplayData(const GridRun& run) const {
  if (spec_.keep_replay || !fs::exists(run.dir + "/config.yaml")) return;
  const run::RunConfig config = LoadConfig<run::RunConfig>(run.dir + "/config.yaml");
  const fs::path run_dir = fs::absolute(run.dir).lexically_normal();
  for (const std::string& dir : {config.replay.checkpoint_dir, config.replay.log_dir}) {
    if (dir.empty() || !fs::exists(dir)) continue;
    // Only what the run itself owns: a replay directory configured elsewhere may be shared.
    const fs::path path = fs::absolute(dir).lexically_normal();
    const fs::path relative = path.lexically_relative(run_dir);
    if (relative.empty() || relative == "." || *relative.begin() == "..") continue;
    std::error_code error;
    fs::remove_all(path, error);
    if (error) std::fprintf(stderr, "[experiment] cannot delete %s: %s\n", path.c_str(), error.message().c_str());
  }
}

void ExperimentRunner::Report() const {
  if (Status s = WriteExperimentTable(spec_, dir_); !s.ok()) {
    std::fprintf(stderr, "[experiment] table: %s\n", s.ToString().c_str());
  }
  if (Status s = WriteExperimentFigures(spec_, dir_); !s.ok()) {
    std::fprintf(stderr, "[experiment] figures: %s\n", s.ToString().c_str());
  }
}

}  // namespace trackgym::launcher
