// trackgym: the one command of TrackGym.
//
//   trackgym train --config configs/basic.yaml [--actors N] [--duration 30m] [--run-dir DIR] [--set k=v]
//   trackgym train --resume DIR [--duration 30m]
//   trackgym eval  --checkpoint RUN_OR_CHECKPOINT [--env complex] [--episodes 100] [--level L] [--record DIR [--frames]]
//   trackgym play  --log DIR [--rate R] ...      (runs trackgym-play)
//   trackgym experiment SPEC.yaml --dir DIR | --resume DIR
//
// train starts a replay server, a learner and N actors on this machine, keeps
// them alive (a dead actor is restarted; a dead learner or replay server is
// restarted from its newest checkpoint), shows progress on one line, and
// stops everything in order on Ctrl-C or at the end of the duration: actors,
// then the learner (final checkpoint), then the replay server (final
// checkpoint). Each learner checkpoint is evaluated as it appears (see
// CheckpointEvaluator), the final one after the learner stops. The run
// directory then holds config.yaml, logs/, metrics.jsonl, episodes.csv,
// checkpoints/, best/, evaluations.csv, replay_checkpoints/, reward.png,
// success.png.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <torch/torch.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <thread>

#include "trackgym/common/application.h"
#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/config_error.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/common/host_port.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/process_status.h"
#include "trackgym/common/run_directory_lock.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/config/trackgym_config.h"
#include "trackgym/actor/episode_runner.h"
#include "trackgym/launcher/checkpoint_evaluator.h"
#include "trackgym/launcher/cluster_progress.h"
#include "trackgym/launcher/crash_loop_detector.h"
#include "trackgym/launcher/experiment_runner.h"
#include "trackgym/launcher/learning_curves.h"
#include "trackgym/launcher/lobby_client.h"
#include "trackgym/launcher/lobby_server.h"
#include "trackgym/launcher/policy_evaluation.h"
#include "trackgym/launcher/process_supervisor.h"
#include "trackgym/launcher/shm_janitor.h"
#include "trackgym/launcher/socket_buffer_check.h"
#include "trackgym/policy/acting_policy.h"
#include "trackgym/learner/load_policy.h"
#include "trackgym/learner/r2d2_learner.h"
#include "trackgym/replay/experience_log.h"

namespace trackgym::launcher {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }


// Next to this executable when installed, else where the build put it.
std::string ToolPath(const std::string& name, const char* build_path) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(self.parent_path() / name)) return (self.parent_path() / name).string();
  return build_path;
}

// "90", "90s", "30m", "1h", "1h30m" → seconds; throws ConfigError otherwise.
double ParseDuration(const std::string& text) {
  static const std::regex kPattern(R"(^(?:(\d+)h)?(?:(\d+)m)?(?:(\d+(?:\.\d+)?)s?)?$)");
  std::smatch m;
  if (text.empty() || !std::regex_match(text, m, kPattern)) {
    throw ConfigError("--duration", text, "must look like 90s, 30m, 1h or 1h30m");
  }
  double s = 0;
  if (m[1].matched) s += 3600 * std::stod(m[1]);
  if (m[2].matched) s += 60 * std::stod(m[2]);
  if (m[3].matched) s += std::stod(m[3]);
  if (s <= 0) throw ConfigError("--duration", text, "must be positive");
  return s;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  if (Status s = ReplaceFileAtomically(path, text); !s.ok()) throw std::runtime_error(s.message());
}

// A server that keeps dying has a cause that restarting will not fix: five
// exits of one within ten minutes end the run (one killed now and then does not).
constexpr int kCrashLoopExits = 5;
constexpr std::chrono::minutes kCrashLoopWindow{10};

std::vector<std::string> WithFlag(std::vector<std::string> argv, const std::string& flag) {
  if (!flag.empty()) argv.push_back(flag);
  return argv;
}

std::string TimestampedRunDir() {
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof(buf), "runs/train-%Y%m%d-%H%M%S", std::localtime(&now));
  return buf;
}

// A checkpoint-N directory, or a checkpoints/ directory, or a run directory.
// The directory of checkpoints `given` names (a run directory, its best/,
// or a checkpoints/ directory); "" when `given` is one checkpoint.
std::string CheckpointDirOf(const std::string& given) {
  if (fs::exists(fs::path(given) / "MANIFEST")) return "";
  for (const std::string& dir : {given + "/checkpoints", given}) {
    if (!NewestCheckpoint(dir, "MANIFEST").empty()) return dir;
  }
  throw std::runtime_error(given + ": no learner checkpoint there");
}

std::string ResolveCheckpoint(const std::string& given) {
  const std::string dir = CheckpointDirOf(given);
  return dir.empty() ? given : NewestCheckpoint(dir, "MANIFEST");
}

struct TrainOptions {
  std::string config_path = "configs/basic.yaml";
  std::vector<std::string> overrides;
  std::optional<int> actors;  // default: one per core (the rate limiter keeps them from starving the learner)
  std::string duration = "60m";
  std::string run_dir;
  std::string resume;
  std::optional<uint64_t> seed;
  std::string init_from;
  std::string from_log;
  bool log_experience = false;
  std::optional<int> listen_port;  // also serve the run to joining hosts (trackgym actors --join)
  int remote_actors = 4;           // actor ids kept for them
  bool secure = false;             // DDS Security with a run-local CA and identities
};

// --seed and --init-from as config overrides, before the user's own --set.
std::vector<std::string> CommandLineOverrides(const TrainOptions& options) {
  std::vector<std::string> overrides;
  if (options.seed) {
    const std::string s = std::to_string(*options.seed);
    overrides = {"actor.seed=" + s, "learner.seed=" + s, "replay.table.seed=" + s};
  }
  if (!options.init_from.empty()) {
    overrides.push_back("training.init_from=" + fs::absolute(ResolveCheckpoint(options.init_from)).string());
  }
  if (!options.from_log.empty()) {
    if (replay::LogSegments(options.from_log).empty()) {
      throw ConfigError("--from-log", options.from_log, "no experience-log segment there (segment-*.log)");
    }
    overrides.push_back("replay.feed_log_dir=" + fs::absolute(options.from_log).string());
  }
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  return overrides;
}

class TrainApp : public Application {
 public:
  explicit TrainApp(const TrainOptions& options) : options_(options) {
    duration_s_ = ParseDuration(options.duration);
    if (!options.resume.empty()) {
      run_dir_ = options.resume;
      if (!fs::exists(run_dir_ + "/config.yaml")) {
        throw std::runtime_error("--resume " + run_dir_ + ": no config.yaml there (not a run directory)");
      }
      config_ = LoadConfig<TrackGymConfig>(run_dir_ + "/config.yaml", CommandLineOverrides(options));
      if (NewestCheckpoint(run_dir_ + "/checkpoints", "MANIFEST").empty()) {
        std::printf("--resume %s: no complete learner checkpoint there; the learner starts from update 0\n",
                    run_dir_.c_str());
      }
    } else {
      run_dir_ = options.run_dir.empty() ? TimestampedRunDir() : options.run_dir;
      if (fs::exists(run_dir_ + "/config.yaml")) {
        throw std::runtime_error(run_dir_ + " already holds a run; continue it with --resume " + run_dir_);
      }
      config_ = LoadConfig<TrackGymConfig>(options.config_path, CommandLineOverrides(options));
    }
    if (options.resume.empty() && !config_.training.init_from.empty()) {
      // Refused here, before anything starts, rather than by the learner later.
      learner::R2d2Learner probe(config_.model, config_.learner);
      if (Status s = probe.LoadWeights(config_.training.init_from); !s.ok()) {
        throw std::runtime_error("--init-from: " + s.message());
      }
    }
    fs::create_directories(run_dir_);
    if (Status s = RunDirectoryLock::Acquire(run_dir_, &lock_); !s.ok()) throw std::runtime_error(s.message());
    if (options.secure && config_.transport.security.dir.empty()) {
      const std::string dir = fs::absolute(run_dir_ + "/security").lexically_normal().string();
      if (!fs::exists(dir + "/ca.cert.pem")) CreateSecurityFiles(dir);
      config_.transport.security.dir = dir;  // in config.yaml: --resume stays secure
    }
    // The run's identity scopes all its DDS traffic; config.yaml keeps it for --resume.
    if (config_.transport.run_id.empty()) config_.transport.run_id = NewRunId();
    if (config_.replay.checkpoint_dir.empty()) config_.replay.checkpoint_dir = run_dir_ + "/replay_checkpoints";
    if (config_.replay.log_dir.empty()) {
      // A recovery log: a restarted replay server replays what arrived
      // after its checkpoint; pruned to what the checkpoints do not hold,
      // unless the whole stream is wanted (--log-experience).
      config_.replay.log_dir = run_dir_ + "/experience_log";
      config_.replay.log_prune = !options.log_experience;
    }
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    actors_ = options.actors.value_or(cores);
    fs::create_directories(run_dir_ + "/logs");
    config_path_ = run_dir_ + "/config.yaml";
    WriteFileAtomically(config_path_, ConfigToYaml(config_));
    // The launcher only reads small heartbeats: UDP is enough, and it then
    // owns no shared-memory file that could outlive it.
    TransportConfig transport = config_.transport;
    transport.shared_memory = false;
    if (options.listen_port) {
      // Where this host's processes find the discovery server; not in
      // config.yaml, which joining hosts get and --resume may run without it.
      transport.discovery_server = "127.0.0.1:" + std::to_string(*options.listen_port);
      child_overrides_ = {"--set", "transport.discovery_server=" + transport.discovery_server};
      if (const std::string w = SocketBufferWarning(config_.transport.udp_buffer_kb); !w.empty()) {
        spdlog::warn("{}", w);
      }
    }
    launcher_transport_ = transport;
    participant_ = std::make_shared<DdsParticipant>(transport, "trackgym-train", SecurityRole::kLauncher);
    status_ = std::make_unique<TopicReader<msg::ProcessStatus>>(
        participant_, topics::kStatus, [](const msg::ProcessStatus& s) { return ValidateProcessStatus(s); }, 256);
    if (config_.training.evaluation.episodes > 0) evaluator_ = std::make_unique<CheckpointEvaluator>(config_, run_dir_);
  }

  int run() override {
    shm_before_ = FastDdsShmFiles();
    const bool resume = !options_.resume.empty();
    start_ = Clock::now();
    std::printf("trackgym train: %d actors, %s, run directory %s\n", actors_, FormatClock(duration_s_).c_str(),
                run_dir_.c_str());
    // A server that dies is restarted from its own newest checkpoint; one
    // that finishes (the learner at max_episodes) is not.
    if (options_.listen_port) {
      supervisor_.Start({"discovery",
                         {TRACKGYM_DISCOVERY_SERVER_PATH, "-i", "0", "-l", "0.0.0.0", "-p",
                          std::to_string(*options_.listen_port)},
                         run_dir_ + "/logs/discovery.log", RestartPolicy::kAlways, {}});
      lobby_ = std::make_unique<LobbyServer>(launcher_transport_, ConfigToYaml(config_), actors_,
                                             options_.remote_actors);
      std::printf("serving the run on port %d: on other hosts, trackgym actors --join %s:%d --count N "
                  "(%d actor ids kept for them)\n",
                  *options_.listen_port, HostName().c_str(), *options_.listen_port, options_.remote_actors);
    }
    const int ladder = lobby_ ? lobby_->num_actors() : actors_;
    const std::vector<std::string> replay = WithOverrides(
        {ToolPath("trackgym-replay", TRACKGYM_REPLAY_PATH), "--config", config_path_});
    supervisor_.Start({"replay", WithFlag(replay, resume ? "--restore" : ""), run_dir_ + "/logs/replay.log",
                       RestartPolicy::kOnFailure, WithFlag(replay, "--restore")});
    const std::vector<std::string> learner = WithOverrides(
        {ToolPath("trackgym-learner", TRACKGYM_LEARNER_PATH), "--config", config_path_, "--run-dir", run_dir_});
    supervisor_.Start({"learner", WithFlag(learner, resume ? "--resume" : ""), run_dir_ + "/logs/learner.log",
                       RestartPolicy::kOnFailure, WithFlag(learner, "--resume")});
    for (int i = 0; i < actors_; ++i) {
      const std::string name = "actor-" + std::to_string(i);
      supervisor_.Start({name,
                         WithOverrides({ToolPath("trackgym-actor", TRACKGYM_ACTOR_PATH), "--config", config_path_,
                                        "--actor-id", std::to_string(i), "--num-actors", std::to_string(ladder)}),
                         run_dir_ + "/logs/" + name + ".log", RestartPolicy::kAlways, {}});
    }
    WriteFileAtomically(run_dir_ + "/processes", supervisor_.Table());
    if (evaluator_) evaluation_thread_ = std::thread([this] { EvaluateWhileTraining(); });
    const int code = Supervise();
    StopEvaluationThread();
    Shutdown();
    if (evaluator_) {
      std::printf("evaluating the final checkpoint (%d episodes)\n", config_.training.evaluation.episodes);
      std::fflush(stdout);
      EvaluateNewestCheckpoint([] { return true; });
    }
    const int removed = RemoveOrphanedShm(shm_before_, "/dev/shm", config_.transport.domain_id);
    if (removed > 0) spdlog::info("removed {} shared-memory files left by killed processes", removed);
    Summarize();
    return code;
  }

  // Also when run() leaves by an exception: a joinable thread must not be destroyed.
  ~TrainApp() override { StopEvaluationThread(); }

  void stop() override { stop_.Stop(); }
  void hurry() override {
    if (hurry_.exchange(true)) return;
    std::printf("\nstopping sooner: actors within 5 s, the learner within 60 s and the replay server within 120 s; "
                "both still write their final checkpoints\n");
    std::fflush(stdout);
  }

 private:
  double Now() const { return Seconds(Clock::now() - start_); }

  std::vector<std::string> WithOverrides(std::vector<std::string> argv) const {
    argv.insert(argv.end(), child_overrides_.begin(), child_overrides_.end());
    return argv;
  }

  // "  joined: worker-1 2, worker-2 1" while hosts hold actor ids of a served run.
  std::string JoinedText() const {
    if (!lobby_) return "";
    std::string text;
    for (const auto& [host, n] : lobby_->RemoteActorsByHost()) {
      text += (text.empty() ? "  joined: " : ", ") + host + " " + std::to_string(n);
    }
    return text;
  }

  void StopEvaluationThread() {
    evaluation_stop_.Stop();
    if (evaluation_thread_.joinable()) evaluation_thread_.join();
  }

  // Evaluates each learner checkpoint soon after it appears (one every
  // training.checkpoint_period_s), until Supervise() returns. Runs on its own
  // thread: an evaluation takes seconds.
  void EvaluateWhileTraining() {
    while (!evaluation_stop_.WaitFor(5s)) {
      EvaluateNewestCheckpoint([this] { return !evaluation_stop_.stopped(); });
    }
  }

  void EvaluateNewestCheckpoint(const std::function<bool()>& keep_going) {
    CheckpointEvaluation e;
    const Status s = evaluator_->EvaluateNewest(Now(), keep_going, &e);
    if (s.code() == StatusCode::kNotFound || s.code() == StatusCode::kUnavailable) return;
    if (!s.ok()) {
      spdlog::warn("checkpoint evaluation: {}", s.ToString());
      return;
    }
    char summary[96];
    std::snprintf(summary, sizeof(summary), "  eval %.0f%% (best %.0f%%)", 100 * e.result.success_rate(),
                  100 * evaluator_->best()->result.success_rate());
    std::lock_guard<std::mutex> lock(evaluation_mu_);
    evaluation_summary_ = summary;
  }

  std::string EvaluationSummary() const {
    std::lock_guard<std::mutex> lock(evaluation_mu_);
    return evaluation_summary_;
  }

  int Supervise() {
    const bool tty = ::isatty(STDOUT_FILENO) != 0;
    auto last_line = Clock::now() - 1h;
    int restarts_written = 0;
    while (!stop_.WaitFor(200ms)) {
      if (lobby_) lobby_->Poll(Clock::now());
      msg::ProcessStatus s;
      while (status_->Take(0ms, &s).ok()) {
        progress_.Observe(s, Now());
        if (s.role() == "actor") {
          const ClusterTotals t = progress_.Totals(Now());
          latency_samples_ms_.push_back(t.max_weights_latency_ms);
        }
        if (s.role() == "learner" && CounterValue(s, "updates") > 0) {
          wait_fraction_sum_ += CounterValue(s, "data_wait_fraction");
          ++wait_fraction_samples_;
        }
      }
      for (const ChildExit& e : supervisor_.Poll()) {
        if (e.restarted && (e.name == "learner" || e.name == "replay") &&
            crash_loops_.RecordExit(e.name, Clock::now())) {
          if (tty) std::printf("\n");
          spdlog::error("{} exited with code {}, its {}th exit within {} minutes; stopping the run (see {}/logs/{}.log)",
                        e.name, e.code, kCrashLoopExits, kCrashLoopWindow.count(), run_dir_, e.name);
          return 1;
        }
        if (e.restarted) {
          if (tty) std::printf("\n");
          spdlog::warn("{} exited with code {}; restarting it", e.name, e.code);
          // Its data segments; its ports are the live processes' business
          // (see ShmScope) and Fast DDS replaces them when its successor opens them.
          RemoveOrphanedShm(shm_before_, "/dev/shm", config_.transport.domain_id, ShmScope::kDataSegmentsOnly);
        } else if (e.name == "learner" && e.code == 0) {
          if (tty) std::printf("\n");
          spdlog::info("learner finished (training.max_updates or training.max_episodes reached)");
          return 0;
        } else {
          if (tty) std::printf("\n");
          spdlog::error("{} exited with code {}; stopping the run (see {}/logs/{}.log)", e.name, e.code, run_dir_,
                        e.name);
          return 1;
        }
      }
      if (supervisor_.restarts() != restarts_written) {
        restarts_written = supervisor_.restarts();
        // Mid-run (a full disk, say) the old table stays; the run goes on.
        if (Status s = ReplaceFileAtomically(run_dir_ + "/processes", supervisor_.Table()); !s.ok()) {
          spdlog::error("{}", s.ToString());
        }
      }
      if (Now() >= duration_s_) break;
      const auto since = Clock::now() - last_line;
      if ((tty && since >= 1s) || since >= 30s) {
        const std::string line =
            progress_.Line(Now(), duration_s_, RestartsText(), Now()) + JoinedText() + EvaluationSummary();
        if (tty) {
          std::printf("\r\033[K%s", line.c_str());
        } else {
          std::printf("%s\n", line.c_str());
        }
        std::fflush(stdout);
        last_line = Clock::now();
      }
    }
    if (tty) std::printf("\n");
    return 0;
  }

  // Actors, then the learner (final checkpoint), then the replay server
  // (final checkpoint); a second Ctrl-C shortens the waits still to come.
  void Shutdown() {
    const auto wait = [this](std::chrono::seconds normal, std::chrono::seconds hurried) {
      return hurry_ ? hurried : normal;
    };
    if (lobby_) lobby_->End(wait(5s, 2s));  // joined hosts stop their actors
    std::vector<std::string> actors;
    for (int i = 0; i < actors_; ++i) actors.push_back("actor-" + std::to_string(i));
    supervisor_.Stop(actors, wait(15s, 5s));
    supervisor_.Stop({"learner"}, wait(120s, 60s));
    supervisor_.Stop({"replay"}, wait(300s, 120s));
    supervisor_.Stop({"discovery"}, 5s);
    fs::remove(run_dir_ + "/processes");
  }

  // "0", or "3 (actor 2, learner 1)".
  std::string RestartsText() const {
    const auto by_role = supervisor_.RestartsByRole();
    if (by_role.empty()) return "0";
    std::string text = std::to_string(supervisor_.restarts()) + " (";
    for (const auto& [role, n] : by_role) text += (text.back() == '(' ? "" : ", ") + role + " " + std::to_string(n);
    return text + ")";
  }

  // "no restarts", or "2 actor, 1 learner restarts".
  std::string RolesRestarted() const {
    std::string text;
    for (const auto& [role, n] : supervisor_.RestartsByRole()) {
      text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + role;
    }
    return text.empty() ? "no restarts" : text + " restarts";
  }

  void Summarize() {
    const ClusterTotals t = progress_.Totals(Now());
    const double elapsed = Now();
    std::printf(
        "trackgym train: %.0f s, %.0f env steps (%.1f steps/s), %.0f updates (%.2f/s), data wait %.1f%%, "
        "%.0f episodes, recent success %.0f%%, curriculum level %.0f, %s\n",
        elapsed, t.env_steps, t.env_steps / std::max(elapsed, 1.0), t.updates, t.updates / std::max(elapsed, 1.0),
        wait_fraction_samples_ ? 100 * wait_fraction_sum_ / wait_fraction_samples_ : 0.0, t.episodes,
        100 * t.success_rate, t.curriculum_level, RolesRestarted().c_str());
    if (!latency_samples_ms_.empty()) {
      std::vector<double> sorted = latency_samples_ms_;
      std::sort(sorted.begin(), sorted.end());
      std::printf("weights broadcast, publish to the slowest actor applying it: median %.1f ms, "
                  "weights_latency_ms_max %.1f\n",
                  sorted[sorted.size() / 2], sorted.back());
    }
    if (lobby_ && !lobby_->JoinedHosts().empty()) {
      std::string hosts;
      for (const auto& [host, n] : lobby_->JoinedHosts()) {
        hosts += (hosts.empty() ? "" : ", ") + host + " (" + std::to_string(n) + ")";
      }
      std::printf("actors joined from other hosts: %s\n", hosts.c_str());
    }
    if (evaluator_ && evaluator_->best()) {
      const CheckpointEvaluation& b = *evaluator_->best();
      std::printf("best checkpoint: %s (update %lld: success %.0f%% over %d greedy episodes from seed %llu; "
                  "every evaluation in %s)\n",
                  evaluator_->best_checkpoint().c_str(), static_cast<long long>(b.update),
                  100 * b.result.success_rate(), b.result.episodes,
                  static_cast<unsigned long long>(config_.training.evaluation.seed), evaluator_->csv_path().c_str());
    }
    std::vector<EpisodeRow> rows;
    if (ReadEpisodes(run_dir_ + "/episodes.csv", &rows).ok() && !rows.empty()) {
      if (Status s = PlotLearningCurves(rows, run_dir_); !s.ok()) {
        spdlog::warn("learning curves: {}", s.ToString());
      } else {
        std::printf("learning curves: %s/reward.png, %s/success.png\n", run_dir_.c_str(), run_dir_.c_str());
      }
    }
  }

  TrainOptions options_;
  TrackGymConfig config_;
  std::string run_dir_;
  std::unique_ptr<RunDirectoryLock> lock_;  // held by the children too
  std::atomic<bool> hurry_{false};
  std::set<std::string> shm_before_;  // Fast DDS files that were there before the run
  std::string config_path_;
  double duration_s_ = 0;
  int actors_ = 1;
  std::shared_ptr<DdsParticipant> participant_;
  std::unique_ptr<TopicReader<msg::ProcessStatus>> status_;
  ProcessSupervisor supervisor_;
  CrashLoopDetector crash_loops_{kCrashLoopExits, kCrashLoopWindow};
  ClusterProgress progress_;
  StopToken stop_;
  TransportConfig launcher_transport_;         // this launcher's: UDP, and the discovery server with --listen
  std::vector<std::string> child_overrides_;  // --set flags every child gets (the discovery server)
  std::unique_ptr<LobbyServer> lobby_;       // with --listen
  std::unique_ptr<CheckpointEvaluator> evaluator_;
  StopToken evaluation_stop_;
  std::thread evaluation_thread_;
  mutable std::mutex evaluation_mu_;
  std::string evaluation_summary_;  // guarded by evaluation_mu_
  Clock::time_point start_;
  std::vector<double> latency_samples_ms_;
  double wait_fraction_sum_ = 0;
  int wait_fraction_samples_ = 0;
};

struct ActorsOptions {
  std::string join;  // HOST:PORT of a `trackgym train --listen PORT`
  int count = 1;
  std::string dir;     // default: runs/join-<run id>
  int domain_id = 0;   // the server's transport.domain_id
  std::string run_id;  // which run, when several are served there
  std::string timeout = "10s";
};

// The actor side of a multi-machine run: finds the run through the server's
// discovery server, takes its config and actor ids from it, runs that many
// actors (restarted when they die) until the run ends or Ctrl-C.
class ActorsApp : public Application {
 public:
  explicit ActorsApp(const ActorsOptions& options) : options_(options) {
    const auto server = ParseHostPort(options.join);
    if (!server) throw ConfigError("--join", options.join, "must be HOST:PORT");
    const auto ip = ResolveIpv4(server->host);
    if (!ip) throw ConfigError("--join", options.join, "cannot resolve host '" + server->host + "'");
    discovery_server_ = *ip + ":" + std::to_string(server->port);
    timeout_s_ = ParseDuration(options.timeout);
  }

  int run() override {
    TransportConfig transport;
    transport.domain_id = options_.domain_id;
    transport.discovery_server = discovery_server_;
    transport.Validate();
    if (const std::string w = SocketBufferWarning(transport.udp_buffer_kb); !w.empty()) spdlog::warn("{}", w);
    LobbyClient lobby(transport, HostName());
    const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(1000 * timeout_s_));
    msg::RunInvitation invitation;
    if (Status s = lobby.FindRun(options_.run_id, timeout, &invitation); !s.ok()) {
      std::fprintf(stderr,
                   "trackgym actors: no TrackGym run answered at %s (domain %d) within %s: %s. Is `trackgym train "
                   "--listen PORT` running there, and are UDP port PORT and the DDS ports (7400 + 250 * domain "
                   "and up) open between the hosts?\n",
                   options_.join.c_str(), options_.domain_id, FormatClock(timeout_s_).c_str(),
                   s.message().c_str());
      return 1;
    }
    const std::string dir = options_.dir.empty() ? "runs/join-" + invitation.run_id() : options_.dir;
    fs::create_directories(dir + "/logs");
    std::unique_ptr<RunDirectoryLock> lock;
    if (Status s = RunDirectoryLock::Acquire(dir, &lock); !s.ok()) throw std::runtime_error(s.message());
    const std::string config_path = WriteRunConfig(invitation, dir);
    msg::JoinGrant grant;
    if (Status s = lobby.Join(static_cast<uint32_t>(options_.count), timeout, &grant); !s.ok()) {
      std::fprintf(stderr, "trackgym actors: run %s on %s did not give actor ids: %s\n", invitation.run_id().c_str(),
                   options_.join.c_str(), s.message().c_str());
      return 1;
    }
    std::vector<std::string> names;
    ProcessSupervisor supervisor;
    for (uint32_t id : grant.actor_ids()) {
      names.push_back("actor-" + std::to_string(id));
      supervisor.Start({names.back(),
                        {ToolPath("trackgym-actor", TRACKGYM_ACTOR_PATH), "--config", config_path, "--actor-id",
                         std::to_string(id), "--num-actors", std::to_string(grant.num_actors())},
                        dir + "/logs/" + names.back() + ".log", RestartPolicy::kAlways, {}});
    }
    std::printf("trackgym actors: %zu actors (ids %s of %u) for run %s served by %s (%s); logs in %s/logs\n",
                names.size(), ActorIdsText(grant.actor_ids()).c_str(), grant.num_actors(), invitation.run_id().c_str(),
                invitation.server_host().c_str(), options_.join.c_str(), dir.c_str());
    std::fflush(stdout);
    const int code = Supervise(&lobby, &supervisor, dir);
    lobby.Leave();
    supervisor.Stop(names, 15s);
    fs::remove(dir + "/processes");
    return code;
  }

  void stop() override { stop_.Stop(); }

 private:
  // The run's config as its server's processes read it, with this host's way
  // to the discovery server; validated like any config file.
  std::string WriteRunConfig(const msg::RunInvitation& invitation, const std::string& dir) const {
    const std::string received = dir + "/config.received.yaml";
    WriteFileAtomically(received, invitation.config_yaml());
    const auto config = LoadConfig<TrackGymConfig>(received, {"transport.discovery_server=" + discovery_server_});
    if (config.transport.run_id != invitation.run_id()) {
      throw std::runtime_error("run " + invitation.run_id() + " sent a config of run '" + config.transport.run_id + "'");
    }
    const std::string path = dir + "/config.yaml";
    WriteFileAtomically(path, ConfigToYaml(config));
    fs::remove(received);
    return path;
  }

  // 0 when the run ended or on Ctrl-C; 1 when the server went silent.
  int Supervise(LobbyClient* lobby, ProcessSupervisor* supervisor, const std::string& dir) {
    constexpr auto kServerSilence = 30s;
    int restarts_written = -1;
    auto last_line = Clock::now();
    const auto start = Clock::now();
    while (!stop_.WaitFor(200ms)) {
      const auto now = Clock::now();
      lobby->Poll(now);
      if (lobby->run_ended()) {
        std::printf("trackgym actors: the run ended; stopping the actors\n");
        return 0;
      }
      if (lobby->SinceHeard(now) > kServerSilence) {
        std::fprintf(stderr, "trackgym actors: the server at %s has not been heard for %lld s; stopping\n",
                     options_.join.c_str(), static_cast<long long>(kServerSilence.count()));
        return 1;
      }
      for (const ChildExit& e : supervisor->Poll()) {
        spdlog::warn("{} exited with code {}; restarting it", e.name, e.code);
      }
      if (supervisor->restarts() != restarts_written) {
        restarts_written = supervisor->restarts();
        if (Status s = ReplaceFileAtomically(dir + "/processes", supervisor->Table()); !s.ok()) {
          spdlog::error("{}", s.ToString());
        }
      }
      if (now - last_line >= 30s) {
        std::printf("%s  actors running, %d restarts\n", FormatClock(Seconds(now - start)).c_str(),
                    supervisor->restarts());
        std::fflush(stdout);
        last_line = now;
      }
    }
    return 0;
  }

  ActorsOptions options_;
  std::string discovery_server_;  // resolved IPv4:port
  double timeout_s_ = 10;
  StopToken stop_;
};

struct ExperimentOptions {
  std::string spec;
  std::string dir;
  std::string resume;
};

// trackgym experiment: the grid of an ExperimentSpec, one training at a time.
class ExperimentApp : public Application {
 public:
  explicit ExperimentApp(const ExperimentOptions& o) : runner_(Prepare(o), SelfPath()) {}
  int run() override { return runner_.Run(); }
  void stop() override { runner_.Stop(); }

 private:
  static std::string Prepare(const ExperimentOptions& o) {
    if (!o.resume.empty()) return o.resume;
    if (o.spec.empty() || o.dir.empty()) throw ConfigError("", "", "give SPEC.yaml and --dir DIR, or --resume DIR");
    ExperimentRunner::Create(LoadExperimentSpec(o.spec), o.dir);
    return o.dir;
  }
  static std::string SelfPath() { return fs::read_symlink("/proc/self/exe").string(); }

  ExperimentRunner runner_;
};

struct EvalOptions {
  std::string checkpoint;
  std::string config_path;  // default: the run's config.yaml
  std::vector<std::string> overrides;
  std::string env;          // basic | complex | complex_indoor: the scene to evaluate in
  int episodes = 100;
  int level = -1;           // -1: the config's training.evaluation.level, else env.curriculum.level
  double epsilon = 0.0;
  uint64_t seed = 1000000;  // far from the actors' seeds
  std::string record;
  bool frames = false;      // with --record: also every step as a PNG
};

std::string FindRunConfig(const std::string& checkpoint) {
  for (fs::path p = fs::absolute(checkpoint); !p.empty() && p != p.root_path(); p = p.parent_path()) {
    if (fs::exists(p / "config.yaml")) return (p / "config.yaml").string();
  }
  throw std::runtime_error("no config.yaml above " + checkpoint + "; pass --config");
}

class EvalApp : public Application {
 public:
  explicit EvalApp(const EvalOptions& o) : options_(o), checkpoint_(ResolveCheckpoint(o.checkpoint)) {
    std::vector<std::string> overrides = o.overrides;
    if (o.env == "complex" || o.env == "complex_indoor") {
      overrides.push_back("env.scene.kind=complex");
      overrides.push_back(std::string("env.scene.variant=") + (o.env == "complex" ? "outdoor" : "indoor"));
    } else if (o.env == "basic") {
      overrides.push_back("env.scene.kind=basic");
    }
    config_ = LoadConfig<TrackGymConfig>(o.config_path.empty() ? FindRunConfig(checkpoint_) : o.config_path,
                                         overrides);
    config_.env = EvaluationEnv(config_);
    if (o.level >= 0) config_.env.curriculum.level = std::min(o.level, config_.env.curriculum.max_level);
  }

  int run() override {
    learner::LoadedPolicy policy;
    const auto load = [&](const std::string& path) {
      return learner::LoadPolicy(path, actor::ActingModel(config_), options_.seed, &policy);
    };
    // Of a directory, the newest checkpoint that loads: a damaged one is
    // skipped with a warning naming it.
    const std::string dir = CheckpointDirOf(options_.checkpoint);
    Status loaded;
    if (dir.empty()) {
      loaded = load(checkpoint_);
    } else {
      const std::string path = LoadNewestCheckpoint(dir, "MANIFEST", load, &loaded);
      if (!path.empty()) {
        checkpoint_ = path;
        loaded = Status::Ok();
      }
    }
    if (!loaded.ok()) {
      std::fprintf(stderr, "trackgym eval: %s: %s\n", checkpoint_.c_str(), loaded.ToString().c_str());
      return 1;
    }
    EvaluationOptions evaluation;
    evaluation.episodes = options_.episodes;
    evaluation.seed = options_.seed;
    evaluation.epsilon = options_.epsilon;
    evaluation.record_dir = options_.record;
    evaluation.record_frames = options_.frames;
    const EvaluationResult r = EvaluatePolicy(config_.env, actor::ActingModel(config_), policy.policy.get(), evaluation,
                                              [this] { return !stop_.stopped(); });
    if (r.episodes == 0) return 1;
    std::printf("checkpoint %s (update %lld), %s scene, curriculum level %d, %d episodes, epsilon %.2f\n",
                checkpoint_.c_str(), static_cast<long long>(policy.updates), config_.env.scene.kind.c_str(),
                config_.env.curriculum.level, r.episodes, options_.epsilon);
    std::printf("| algorithm | success %% | mean interception steps | mean reward |\n");
    std::printf("|---|---|---|---|\n");
    std::printf("| %s | %.1f | %s | %.1f |\n", config_.learner.algorithm.c_str(), 100.0 * r.success_rate(),
                r.successes() ? std::to_string(std::lround(r.mean_interception_steps())).c_str() : "-",
                r.mean_return());
    std::string endings;
    for (uint8_t t = 1; t <= kMaxTermination; ++t) {
      const auto how = static_cast<Termination>(t);
      endings += std::string(endings.empty() ? "" : ", ") + TerminationName(how) + " " + std::to_string(r.ended(how));
    }
    std::printf("episodes ended by: %s\n", endings.c_str());
    return 0;
  }

  void stop() override { stop_.Stop(); }

 private:
  EvalOptions options_;
  std::string checkpoint_;
  TrackGymConfig config_;
  StopToken stop_;
};

}  // namespace
}  // namespace trackgym::launcher

int main(int argc, char** argv) {
  using namespace trackgym::launcher;
  trackgym::BlockShutdownSignals();
  if (argc >= 2 && std::string(argv[1]) == "play") {
    // The replay tool itself: same flags, same behaviour.
    const std::string play = ToolPath("trackgym-play", TRACKGYM_PLAY_PATH);
    std::vector<char*> args{const_cast<char*>(play.c_str())};
    for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
    args.push_back(nullptr);
    sigset_t all;
    sigfillset(&all);
    ::sigprocmask(SIG_UNBLOCK, &all, nullptr);
    ::execv(play.c_str(), args.data());
    std::perror(("trackgym play: cannot execute " + play).c_str());
    return 1;
  }
  CLI::App cli("TrackGym: train a drone to intercept another with deep RL, over DDS");
  cli.require_subcommand(1);
  TrainOptions train;
  CLI::App* train_cmd = cli.add_subcommand("train", "run a local training cluster: replay server, learner, actors");
  // A later --config / --duration / --run-dir wins, so wrappers (deploy/run.sh) can set defaults.
  train_cmd->add_option("--config", train.config_path, "run config YAML")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  train_cmd->add_option("--set", train.overrides, "override a config key, e.g. --set learner.learning_rate=3e-4");
  train_cmd->add_option("--actors", train.actors, "actor processes (default: one per core; 0 with --from-log)")
      ->check(CLI::Range(0, 256));
  train_cmd->add_option("--duration", train.duration, "wall-clock time: 90s, 30m, 1h30m")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  train_cmd->add_option("--run-dir", train.run_dir, "run directory (default: runs/train-<date>-<time>)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  train_cmd->add_option("--resume", train.resume, "continue the run in this directory from its checkpoints");
  train_cmd->add_option("--init-from", train.init_from,
                        "start from the network weights of this checkpoint, or of the newest one in this run "
                        "directory or best/ (transfer: optimizer, replay and counters start afresh)")
      ->excludes("--resume");
  train_cmd->add_option("--from-log", train.from_log,
                        "also feed this experience log into the replay table, at the rate limiter's pace, over "
                        "and over (replay.feed_epochs; 0: until the run ends); with --actors 0 it is the only data")
      ->excludes("--resume");
  train_cmd->add_flag("--log-experience", train.log_experience,
                      "keep the run's whole experience log (DIR/experience_log), for --from-log and trackgym play; "
                      "by default it holds only what the replay checkpoints do not")
      ->excludes("--resume");
  train_cmd->add_option("--seed", train.seed,
                        "seed of the whole run (network initialisation, the actors' episodes and exploration, "
                        "replay sampling): actor.seed, learner.seed and replay.table.seed");
  train_cmd->add_option("--listen", train.listen_port,
                        "also serve the run on this port (a Fast DDS discovery server) to actor hosts that "
                        "join it with trackgym actors --join THIS_HOST:PORT")
      ->check(CLI::Range(1, 65535));
  train_cmd->add_option("--remote-actors", train.remote_actors,
                        "with --listen: actor ids kept for joining hosts (the Ape-X ladder spans --actors plus these)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str()
      ->needs("--listen");
  train_cmd->add_flag("--secure", train.secure,
                      "DDS Security: make a CA and per-role identities in RUN_DIR/security (trackgym certs init) "
                      "and run every process authenticated, access-controlled and encrypted");
  std::string certs_dir;
  CLI::App* certs_cmd = cli.add_subcommand("certs", "DDS Security identities and permissions (transport.security.dir)");
  certs_cmd->require_subcommand(1);
  CLI::App* certs_init = certs_cmd->add_subcommand(
      "init", "make a CA, per-role identities (replay, learner, actor, launcher, tools), governance and permissions");
  certs_init->add_option("dir", certs_dir, "where they go")->required();
  ActorsOptions actors;
  CLI::App* actors_cmd =
      cli.add_subcommand("actors", "run actors on this host for a run served elsewhere (trackgym train --listen)");
  actors_cmd->add_option("--join", actors.join, "HOST:PORT of the server host's trackgym train --listen PORT")
      ->required();
  actors_cmd->add_option("--count", actors.count, "actors on this host")->check(CLI::Range(1, 256))->capture_default_str();
  actors_cmd->add_option("--dir", actors.dir, "where the run's config and the actors' logs go (default: runs/join-<run id>)");
  actors_cmd->add_option("--domain", actors.domain_id, "the server's DDS domain (transport.domain_id)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  actors_cmd->add_option("--run", actors.run_id, "the run id, when the server serves several");
  actors_cmd->add_option("--timeout", actors.timeout, "how long to wait for the server: 10s, 1m")->capture_default_str();
  cli.add_subcommand("play", "re-publish a logged experience stream (trackgym-play; see trackgym play --help)");
  ExperimentOptions experiment;
  CLI::App* experiment_cmd =
      cli.add_subcommand("experiment", "run a grid of methods x seeds x stages and tabulate it (Table I, Figs. 6-7)");
  experiment_cmd->add_option("spec", experiment.spec, "experiment spec YAML (e.g. experiments/table1.yaml)");
  experiment_cmd->add_option("--dir", experiment.dir, "where the runs, table.md, table.csv and figures go");
  experiment_cmd->add_option("--resume", experiment.resume, "continue the experiment in this directory")
      ->excludes("spec")
      ->excludes("--dir");
  EvalOptions eval;
  CLI::App* eval_cmd = cli.add_subcommand("eval", "evaluate a checkpoint: success %, interception steps, reward");
  eval_cmd->add_option("--checkpoint", eval.checkpoint, "run directory, checkpoints/ or checkpoint-N")->required();
  eval_cmd->add_option("--config", eval.config_path, "run config (default: the run's config.yaml)");
  eval_cmd->add_option("--set", eval.overrides, "override a config key");
  eval_cmd->add_option("--env", eval.env, "scene: basic, complex, complex_indoor (default: the run's)")
      ->check(CLI::IsMember({"basic", "complex", "complex_indoor"}));
  eval_cmd->add_option("--episodes", eval.episodes)->check(CLI::PositiveNumber)->capture_default_str();
  eval_cmd->add_option("--level", eval.level, "curriculum level (default: the config's training.evaluation.level, else env.curriculum.level)");
  eval_cmd->add_option("--epsilon", eval.epsilon, "exploration while evaluating")->check(CLI::Range(0.0, 1.0));
  eval_cmd->add_option("--seed", eval.seed, "seed of the first episode (then +1)")->capture_default_str();
  auto* record = eval_cmd->add_option("--record", eval.record, "write one video per episode into this directory");
  eval_cmd->add_flag("--frames", eval.frames, "with --record: also write every step as a PNG")->needs(record);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help exits 0; a bad flag is bad input, exit 2 like a bad config.
    return cli.exit(e) == 0 ? 0 : 2;
  }
  return trackgym::RunMain("trackgym", [&] {
    torch::set_num_threads(1);
    if (train_cmd->parsed()) {
      trackgym::InitLogging({}, "trackgym-train");
      TrainApp app(train);
      return trackgym::RunUntilShutdownSignal(app);
    }
    if (certs_init->parsed()) {
      if (fs::exists(fs::path(certs_dir) / "ca.cert.pem")) {
        throw std::runtime_error(certs_dir + " already holds a CA; a new one would lock out every identity it signed");
      }
      trackgym::CreateSecurityFiles(certs_dir);
      std::printf("DDS Security files in %s: set transport.security.dir=%s (give each host the CA certificate, "
                  "governance.p7s and its roles' .cert.pem, .key.pem and .permissions.p7s; keep ca.key.pem)\n",
                  certs_dir.c_str(), fs::absolute(certs_dir).c_str());
      return 0;
    }
    if (actors_cmd->parsed()) {
      trackgym::InitLogging({}, "trackgym-actors");
      ActorsApp app(actors);
      return trackgym::RunUntilShutdownSignal(app);
    }
    if (experiment_cmd->parsed()) {
      trackgym::InitLogging({}, "trackgym-experiment");
      ExperimentApp app(experiment);
      return trackgym::RunUntilShutdownSignal(app);
    }
    trackgym::InitLogging({}, "trackgym-eval");
    EvalApp app(eval);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
