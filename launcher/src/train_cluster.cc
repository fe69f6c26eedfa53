#include "trackgym/launcher/train_cluster.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "trackgym/common/config_loader.h"
#include "trackgym/common/dds_profiles.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/process_status.h"
#include "trackgym/launcher/duration.h"
#include "trackgym/launcher/learning_curves.h"
#include "trackgym/launcher/lobby_server.h"
#include "trackgym/launcher/shm_janitor.h"
#include "trackgym/launcher/socket_buffer_check.h"

namespace trackgym::launcher {

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

double Seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

// A server that keeps dying has a cause that restarting will not fix: five
// exits of one within ten minutes end the run (one killed now and then does not).
constexpr int kCrashLoopExits = 5;
constexpr std::chrono::minutes kCrashLoopWindow{10};

std::vector<std::string> WithFlag(std::vector<std::string> argv, const std::string& flag) {
  if (!flag.empty()) argv.push_back(flag);
  return argv;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  if (Status s = ReplaceFileAtomically(path, text); !s.ok()) throw std::runtime_error(s.message());
}

}  // namespace

TrainCluster::TrainCluster(TrainRun run, const TrainOptions& options, ClusterTools tools,
                           std::chrono::milliseconds restart_delay)
    : run_(std::move(run)),
      options_(options),
      tools_(std::move(tools)),
      duration_s_(ParseDuration(options.duration)),
      supervisor_(restart_delay),
      crash_loops_(kCrashLoopExits, kCrashLoopWindow) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  actors_ = options_.actors.value_or(cores);
  // The launcher only reads small heartbeats: UDP is enough, and it then
  // owns no shared-memory file that could outlive it.
  TransportConfig transport = run_.config.transport;
  transport.shared_memory = false;
  if (options_.listen_port) {
    // Where this host's processes find the discovery server; not in
    // config.yaml, which joining hosts get and --resume may run without it.
    transport.discovery_server = "127.0.0.1:" + std::to_string(*options_.listen_port);
    child_overrides_ = {"--set", "transport.discovery_server=" + transport.discovery_server};
    if (const std::string w = SocketBufferWarning(run_.config.transport.udp_buffer_kb); !w.empty()) {
      spdlog::warn("{}", w);
    }
  }
  launcher_transport_ = transport;
  participant_ = std::make_shared<DdsParticipant>(transport, "trackgym-train", SecurityRole::kLauncher);
  if (options_.listen_port && !DefinesParticipantProfile(participant_->profiles_file(), kDiscoveryServerProfile)) {
    throw std::runtime_error(participant_->profiles_file() + " has no participant profile '" +
                             kDiscoveryServerProfile + "', which the discovery server of --listen runs with " +
                             "(the installed trackgym_profiles.xml has it)");
  }
  status_ = std::make_unique<TopicReader<msg::ProcessStatus>>(
      participant_, topics::kStatus, [](const msg::ProcessStatus& s) { return ValidateProcessStatus(s); }, 256);
  if (run_.config.training.evaluation.episodes > 0) evaluator_ = std::make_unique<CheckpointEvaluator>(run_.config, run_.dir);
}

TrainCluster::~TrainCluster() { StopEvaluationThread(); }

int TrainCluster::run() {
  shm_before_ = FastDdsShmFiles();
  const bool resume = run_.resume;
  start_ = Clock::now();
  std::printf("trackgym train: %d actors, %s, run directory %s\n", actors_, FormatClock(duration_s_).c_str(),
              run_.dir.c_str());
  // A server that dies is restarted from its own newest checkpoint; one
  // that finishes (the learner at max_episodes) is not.
  if (options_.listen_port) {
    // UDP only (the profile says why): otherwise it leaves shared-memory
    // port files of domain 0 behind, which no janitor of this run's domain takes.
    supervisor_.Start({"discovery",
                       {tools_.discovery_server, "-i", "0", "-l", "0.0.0.0", "-p",
                        std::to_string(*options_.listen_port), "-x",
                        std::string(kDiscoveryServerProfile) + "@" + participant_->profiles_file()},
                       run_.dir + "/logs/discovery.log", RestartPolicy::kAlways, {}});
    lobby_ = std::make_unique<LobbyServer>(launcher_transport_, ConfigToYaml(run_.config), actors_,
                                           options_.remote_actors);
    std::printf("serving the run on port %d: on other hosts, trackgym actors --join %s:%d --count N "
                "(%d actor ids kept for them)\n",
                *options_.listen_port, HostName().c_str(), *options_.listen_port, options_.remote_actors);
  }
  const int ladder = lobby_ ? lobby_->num_actors() : actors_;
  const std::vector<std::string> replay = WithOverrides(
      {tools_.replay, "--config", run_.config_path});
  supervisor_.Start({"replay", WithFlag(replay, resume ? "--restore" : ""), run_.dir + "/logs/replay.log",
                     RestartPolicy::kOnFailure, WithFlag(replay, "--restore")});
  const std::vector<std::string> learner = WithOverrides(
      {tools_.learner, "--config", run_.config_path, "--run-dir", run_.dir});
  supervisor_.Start({"learner", WithFlag(learner, resume ? "--resume" : ""), run_.dir + "/logs/learner.log",
                     RestartPolicy::kOnFailure, WithFlag(learner, "--resume")});
  for (int i = 0; i < actors_; ++i) {
    const std::string name = "actor-" + std::to_string(i);
    supervisor_.Start({name,
                       WithOverrides({tools_.actor, "--config", run_.config_path,
                                      "--actor-id", std::to_string(i), "--num-actors", std::to_string(ladder)}),
                       run_.dir + "/logs/" + name + ".log", RestartPolicy::kAlways, {}});
  }
  WriteFileAtomically(run_.dir + "/processes", supervisor_.Table());
  if (evaluator_) evaluation_thread_ = std::thread([this] { EvaluateWhileTraining(); });
  const int code = Supervise();
  StopEvaluationThread();
  Shutdown();
  if (evaluator_) {
    std::printf("evaluating the final checkpoint (%d episodes)\n", run_.config.training.evaluation.episodes);
    std::fflush(stdout);
    EvaluateNewestCheckpoint([] { return true; });
  }
  const int removed = RemoveOrphanedShm(shm_before_, "/dev/shm", run_.config.transport.domain_id);
  if (removed > 0) spdlog::info("removed {} shared-memory files left by killed processes", removed);
  Summarize();
  return code;
}

void TrainCluster::hurry() {
  if (hurry_.exchange(true)) return;
  std::printf("\nstopping sooner: actors within 5 s, the learner within 60 s and the replay server within 120 s; "
              "both still write their final checkpoints\n");
  std::fflush(stdout);
}

double TrainCluster::Now() const { return Seconds(Clock::now() - start_); }

std::vector<std::string> TrainCluster::WithOverrides(std::vector<std::string> argv) const {
  argv.insert(argv.end(), child_overrides_.begin(), child_overrides_.end());
  return argv;
}

// "  joined: worker-1 2, worker-2 1" while hosts hold actor ids of a served run.
std::string TrainCluster::JoinedText() const {
  if (!lobby_) return "";
  std::string text;
  for (const auto& [host, n] : lobby_->RemoteActorsByHost()) {
    text += (text.empty() ? "  joined: " : ", ") + host + " " + std::to_string(n);
  }
  return text;
}

void TrainCluster::StopEvaluationThread() {
  evaluation_stop_.Stop();
  if (evaluation_thread_.joinable()) evaluation_thread_.join();
}

// Evaluates each learner checkpoint soon after it appears (one every
// training.checkpoint_period_s), until Supervise() returns. Runs on its own
// thread: an evaluation takes seconds.
void TrainCluster::EvaluateWhileTraining() {
  while (!evaluation_stop_.WaitFor(5s)) {
    EvaluateNewestCheckpoint([this] { return !evaluation_stop_.stopped(); });
  }
}

void TrainCluster::EvaluateNewestCheckpoint(const std::function<bool()>& keep_going) {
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

std::string TrainCluster::EvaluationSummary() const {
  std::lock_guard<std::mutex> lock(evaluation_mu_);
  return evaluation_summary_;
}

int TrainCluster::Supervise() {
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
      if (s.role() == "learner" && !first_learner_updates_) {
        first_learner_updates_ = CounterValue(s, "updates");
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
                      e.name, e.code, kCrashLoopExits, kCrashLoopWindow.count(), run_.dir, e.name);
        return 1;
      }
      if (e.restarted) {
        if (tty) std::printf("\n");
        spdlog::warn("{} exited with code {}; restarting it", e.name, e.code);
        // Its data segments; its ports are the live processes' business
        // (see ShmScope) and Fast DDS replaces them when its successor opens them.
        RemoveOrphanedShm(shm_before_, "/dev/shm", run_.config.transport.domain_id, ShmScope::kDataSegmentsOnly);
      } else if (e.name == "learner" && e.code == 0) {
        if (tty) std::printf("\n");
        spdlog::info("learner finished (training.max_updates or training.max_episodes reached)");
        return 0;
      } else {
        if (tty) std::printf("\n");
        spdlog::error("{} exited with code {}; stopping the run (see {}/logs/{}.log)", e.name, e.code, run_.dir,
                      e.name);
        return 1;
      }
    }
    if (supervisor_.restarts() != restarts_written) {
      restarts_written = supervisor_.restarts();
      // Mid-run (a full disk, say) the old table stays; the run goes on.
      if (Status s = ReplaceFileAtomically(run_.dir + "/processes", supervisor_.Table()); !s.ok()) {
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
void TrainCluster::Shutdown() {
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
  fs::remove(run_.dir + "/processes");
}

// "0", or "3 (actor 2, learner 1)".
std::string TrainCluster::RestartsText() const {
  const auto by_role = supervisor_.RestartsByRole();
  if (by_role.empty()) return "0";
  std::string text = std::to_string(supervisor_.restarts()) + " (";
  for (const auto& [role, n] : by_role) text += (text.back() == '(' ? "" : ", ") + role + " " + std::to_string(n);
  return text + ")";
}

// "no restarts", or "2 actor, 1 learner restarts".
std::string TrainCluster::RolesRestarted() const {
  std::string text;
  for (const auto& [role, n] : supervisor_.RestartsByRole()) {
    text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + role;
  }
  return text.empty() ? "no restarts" : text + " restarts";
}

void TrainCluster::Summarize() {
  const ClusterTotals t = progress_.Totals(Now());
  const double elapsed = Now();
  const double updates_this_run = t.updates - first_learner_updates_.value_or(0);
  std::printf(
      "trackgym train: %.0f s, %.0f env steps (%.1f steps/s), %.0f updates (%.2f/s), data wait %.1f%%, "
      "%.0f episodes, recent success %.0f%%, curriculum level %.0f, %s\n",
      elapsed, t.env_steps, t.env_steps / std::max(elapsed, 1.0), t.updates,
      updates_this_run / std::max(elapsed, 1.0),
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
                static_cast<unsigned long long>(run_.config.training.evaluation.seed), evaluator_->csv_path().c_str());
  }
  std::vector<EpisodeRow> rows;
  if (ReadEpisodes(run_.dir + "/episodes.csv", &rows).ok() && !rows.empty()) {
    if (Status s = PlotLearningCurves(rows, run_.dir); !s.ok()) {
      spdlog::warn("learning curves: {}", s.ToString());
    } else {
      std::printf("learning curves: %s/reward.png, %s/success.png\n", run_.dir.c_str(), run_.dir.c_str());
    }
  }
}

}  // namespace trackgym::launcher
