#include "trackgym/launcher/experiment_runner.h"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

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

int ExperimentRunner::Run() {
  const std::vector<GridRun> grid = Grid();
  for (size_t i = 0; i < grid.size(); ++i) {
    const GridRun& run = grid[i];
    if (fs::exists(run.dir + "/" + kDoneMarker)) {
      DiscardReplayData(run);
      continue;
    }
    const double eta = RemainingSeconds(grid);
    std::printf("\n[experiment] run %zu of %zu: %s, seed %llu, stage %s%s\n", i + 1, grid.size(),
                run.method->name.c_str(), static_cast<unsigned long long>(run.seed), run.stage->name.c_str(),
                eta > 0 ? (" (the rest of the experiment: ~" + FormatHms(eta) + ")").c_str() : "");
    std::fflush(stdout);
    if (const int code = Train(run); code != kDone) return code;
    if (const int code = Evaluate(run); code != kDone) return code;
    DiscardReplayData(run);
    Report();
  }
  Report();
  std::printf("[experiment] done: %zu runs; %s/table.md\n", grid.size(), dir_.c_str());
  return kDone;
}

int ExperimentRunner::Train(const GridRun& run) {
  const bool resume = fs::exists(run.dir + "/config.yaml");
  std::vector<std::string> args{trackgym_, "train"};
  if (resume) {
    // A killed runner's training may still be saving its final checkpoints.
    if (Status s = RunDirectoryLock::WaitUntilFree(run.dir, 10min); !s.ok()) {
      std::fprintf(stderr, "[experiment] %s\n", s.ToString().c_str());
      return kFailed;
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
        return kFailed;
      }
    }
    const run::RunConfig config = ExperimentRunConfig(spec_, *run.method, *run.stage, run.seed, init_from);
    const std::string config_path = fs::path(run.dir).parent_path().string() + "/" + run.stage->name + ".yaml";
    fs::create_directories(fs::path(run.dir).parent_path());
    if (Status s = ReplaceFileAtomically(config_path, ConfigToYaml(config)); !s.ok()) {
      std::fprintf(stderr, "[experiment] %s\n", s.ToString().c_str());
      return kFailed;
    }
    args.insert(args.end(), {"--config", config_path, "--run-dir", run.dir});
  }
  args.insert(args.end(), {"--duration", run.stage->duration});
  if (spec_.actors > 0) args.insert(args.end(), {"--actors", std::to_string(spec_.actors)});

  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    std::fprintf(stderr, "[experiment] fork: %s\n", std::strerror(errno));
    return kFailed;
  }
  if (pid == 0) {
    // Its own process group: a terminal's Ctrl-C reaches only this runner,
    // which then stops the training with one SIGTERM.
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    sigset_t all;
    sigfillset(&all);
    ::sigprocmask(SIG_UNBLOCK, &all, nullptr);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "cannot execute %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  const int code = WaitFor(pid);
  if (stop_) return kStopped;
  if (code != 0) {
    std::fprintf(stderr, "[experiment] trackgym train for %s exited with code %d (its logs: %s/logs)\n",
                 run.dir.c_str(), code, run.dir.c_str());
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

int ExperimentRunner::WaitFor(int pid) {
  bool signalled = false;
  while (true) {
    int status = 0;
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (r < 0 && errno != EINTR) return 1;
    if (stop_ && !signalled) {
      ::kill(-pid, SIGTERM);
      signalled = true;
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
