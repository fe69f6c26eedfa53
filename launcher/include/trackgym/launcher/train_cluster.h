#pragma once
// TrainCluster: `trackgym train` on one machine — a replay server, a learner
// and N actors as child processes of a prepared TrainRun, kept alive and
// watched until the duration ends, Stop() or the learner finishes:
//  - a dead actor is restarted as it was; a dead learner or replay server is
//    restarted from its newest checkpoint (--resume / --restore), unless it
//    exited 5 times within 10 minutes (a cause restarting will not fix: the
//    run ends with code 1); a learner that exits 0 finished its work
//    (training.max_updates or max_episodes) and ends the run with code 0;
//  - one progress line (ClusterProgress: every second on a terminal, every
//    30 s otherwise) from the processes' status heartbeats, heard over UDP,
//    so that the launcher owns no shared-memory file;
//  - each learner checkpoint is evaluated as it appears, on a thread of its
//    own (CheckpointEvaluator, with training.evaluation.episodes > 0), the
//    final one after the learner stopped;
//  - at the end the children are stopped in order — actors, the learner
//    (final checkpoint), the replay server (final checkpoint); Hurry()
//    (a second Ctrl-C) shortens the waits —, shared-memory files of killed
//    processes are removed, the summary printed and the learning curves
//    plotted;
//  - with options.listen_port, also a discovery server and the lobby that
//    serves the run to joining hosts (trackgym actors --join).
// Run() blocks and returns the exit code; Stop() and Hurry() may be called
// from any thread (the signal handler's). Construction throws
// std::runtime_error when DDS refuses.

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "trackgym/common/application.h"
#include "trackgym/common/dds_participant.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/launcher/checkpoint_evaluator.h"
#include "trackgym/launcher/cluster_progress.h"
#include "trackgym/launcher/crash_loop_detector.h"
#include "trackgym/launcher/lobby_server.h"
#include "trackgym/launcher/process_supervisor.h"
#include "trackgym/launcher/train_run.h"

namespace trackgym::launcher {

// The executables a cluster runs.
struct ClusterTools {
  std::string replay;
  std::string learner;
  std::string actor;
  std::string discovery_server;  // Fast DDS's, for options.listen_port
};

class TrainCluster : public Application {
 public:
  TrainCluster(TrainRun run, const TrainOptions& options, ClusterTools tools,
               std::chrono::milliseconds restart_delay = std::chrono::milliseconds(1000));
  // Also when Run() leaves by an exception: the evaluation thread is joined.
  ~TrainCluster() override;

  int run() override;
  void stop() override { stop_.Stop(); }
  void hurry() override;

  int actors() const { return actors_; }

 private:
  using Clock = std::chrono::steady_clock;

  double Now() const;
  std::vector<std::string> WithOverrides(std::vector<std::string> argv) const;
  std::string JoinedText() const;
  void StopEvaluationThread();
  void EvaluateWhileTraining();
  void EvaluateNewestCheckpoint(const std::function<bool()>& keep_going);
  std::string EvaluationSummary() const;
  int Supervise();
  void Shutdown();
  std::string RestartsText() const;
  std::string RolesRestarted() const;
  void Summarize();

  TrainRun run_;
  TrainOptions options_;
  ClusterTools tools_;
  std::atomic<bool> hurry_{false};
  std::set<std::string> shm_before_;  // Fast DDS files that were there before the run
  double duration_s_ = 0;
  int actors_ = 1;
  std::shared_ptr<DdsParticipant> participant_;
  std::unique_ptr<TopicReader<msg::ProcessStatus>> status_;
  ProcessSupervisor supervisor_;
  CrashLoopDetector crash_loops_;
  ClusterProgress progress_;
  StopToken stop_;
  TransportConfig launcher_transport_;        // this launcher's: UDP, and the discovery server with --listen
  std::vector<std::string> child_overrides_;  // --set flags every child gets (the discovery server)
  std::unique_ptr<LobbyServer> lobby_;        // with --listen
  std::unique_ptr<CheckpointEvaluator> evaluator_;
  StopToken evaluation_stop_;
  std::thread evaluation_thread_;
  mutable std::mutex evaluation_mu_;
  std::string evaluation_summary_;  // guarded by evaluation_mu_
  Clock::time_point start_;
  std::vector<double> latency_samples_ms_;
  double wait_fraction_sum_ = 0;
  int wait_fraction_samples_ = 0;
  // The learner's update count in its first status: a resumed run starts
  // from its checkpoint's, and the summary's rate counts this run's updates.
  std::optional<double> first_learner_updates_;
};

}  // namespace trackgym::launcher
