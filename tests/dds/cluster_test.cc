// `trackgym train` as users run it, on a tiny network: replay server, learner
// and two actors as real processes over Fast DDS. Sequences flow, the
// learner's updates reach the actors as new weights versions, priorities come
// back to the replay server, an actor killed with SIGKILL is restarted while
// training goes on, Ctrl-C stops everything and leaves no process and no
// shared-memory file behind; then the run resumes from its checkpoints and a
// checkpoint evaluates.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "child_process.h"
#include "log_guard.h"
#include "shm_check.h"
#include "small_disk.h"
#include "test_domains.h"
#include "text_file.h"
#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/poll_until.h"
#include "trackgym/common/process_status.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/run_directory_lock.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"
#include "trackgym/run/run_config.h"
#include "trackgym/launcher/shm_janitor.h"
#include "trackgym/replay/experience_log.h"

namespace trackgym::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::map<std::string, pid_t> ReadProcesses(const std::string& path) {
  std::map<std::string, pid_t> out;
  std::ifstream in(path);
  std::string name;
  pid_t pid;
  while (in >> name >> pid) out[name] = pid;
  return out;
}

bool Alive(pid_t pid) { return ::kill(pid, 0) == 0; }


// The launcher with its output in `log`; `exec` keeps its pid.
std::unique_ptr<ChildProcess> Launch(const std::string& args, const std::string& log) {
  return std::make_unique<ChildProcess>(
      std::vector<std::string>{"/bin/sh", "-c", std::string("exec ") + TRACKGYM_PATH + " " + args + " > " + log + " 2>&1"});
}

double LastMetric(const std::string& metrics_path, const std::string& name) {
  std::ifstream in(metrics_path);
  double value = -1;
  for (std::string line; std::getline(in, line);) {
    const size_t at = line.find("\"" + name + "\":");
    if (at != std::string::npos) value = std::stod(line.substr(at + name.size() + 3));
  }
  return value;
}

// Status heartbeats of a cluster's processes, heard over UDP only (so that
// any file in /dev/shm is the cluster's): the newest of each instance and of
// each role.
class StatusWatcher {
 public:
  // Heartbeats of the processes of run `run_id` (its DDS partition).
  StatusWatcher(int domain, const std::string& run_id)
      : participant_(std::make_shared<DdsParticipant>(UdpOnly(domain, run_id), "cluster-test")),
        status_(participant_, topics::kStatus, [](const msg::ProcessStatus& s) { return ValidateProcessStatus(s); },
                256) {}

  // Takes heartbeats until `done()` holds; false on timeout.
  template <typename Done>
  bool Await(Done&& done, std::chrono::seconds timeout) {
    return PollUntil([&] {
      msg::ProcessStatus s;
      while (status_.Take(0ms, &s).ok()) {
        by_instance_[s.instance()] = s;
        by_role_[s.role()] = s;
      }
      return done();
    }, timeout);
  }
  double Counter(const std::string& instance, const std::string& name) const { return Find(by_instance_, instance, name); }
  double RoleCounter(const std::string& role, const std::string& name) const { return Find(by_role_, role, name); }
  const std::map<std::string, msg::ProcessStatus>& by_instance() const { return by_instance_; }
  const std::map<std::string, msg::ProcessStatus>& by_role() const { return by_role_; }

 private:
  static TransportConfig UdpOnly(int domain, const std::string& run_id) {
    TransportConfig transport;
    transport.domain_id = domain;
    transport.run_id = run_id;
    transport.shared_memory = false;
    return transport;
  }
  static double Find(const std::map<std::string, msg::ProcessStatus>& statuses, const std::string& key,
                     const std::string& name) {
    auto it = statuses.find(key);
    return it == statuses.end() ? -1.0 : CounterValue(it->second, name, -1);
  }

  std::shared_ptr<DdsParticipant> participant_;
  TopicReader<msg::ProcessStatus> status_;
  std::map<std::string, msg::ProcessStatus> by_instance_, by_role_;
};

// The identity `trackgym train` gave the run in `run` (its config.yaml).
std::string RunIdOf(const std::string& run) {
  if (!WaitForFile(run + "/config.yaml", 60s)) return "";
  return LoadConfig<run::RunConfig>(run + "/config.yaml").transport.run_id;
}

class ClusterTest : public TrackGymTest {};

TEST_F(ClusterTest, TrainsSurvivesAKilledActorStopsCleanlyResumesAndEvaluates) {
  TempDir tmp;
  const std::string run = tmp.path() + "/run";
  const std::string config = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
  const std::string domain = "--set transport.domain_id=" + std::to_string(domains::kCluster);
  const auto shm_before = launcher::FastDdsShmFiles();

  // Over the default transport (UDP loopback). Over shared memory a restarted
  // actor may never hear from the others: Fast DDS 2.9.1 marks the dead
  // one's port "not ok" for good (docs/transport.md), and this test failed
  // that way once in CI. The janitor that clears a killed process's segments
  // is tested on its own (ShmJanitorTest).
  auto train = Launch("train --config " + config + " " + domain +
                          " --actors 2 --duration 240s --run-dir " + run,
                      tmp.path() + "/train.out");
  const std::string run_id = RunIdOf(run);
  ASSERT_EQ(run_id.size(), 16u) << "a fresh run id in config.yaml";
  StatusWatcher status(domains::kCluster, run_id);
  const auto& latest = status.by_instance();
  auto await = [&](auto&& done, std::chrono::seconds timeout) { return status.Await(done, timeout); };
  auto counter = [&](const std::string& instance, const std::string& name) { return status.Counter(instance, name); };

  // Sequences flow into the replay server, the learner trains, new weights
  // reach both actors, priorities come back.
  ASSERT_TRUE(await([&] {
    return counter("learner", "updates") >= 10 && counter("actor-0", "weights_version") > 1 &&
           counter("actor-1", "weights_version") > 1 && counter("actor-0", "sequences") > 0;
  }, 120s)) << ReadTextFile(tmp.path() + "/train.out");
  std::string replay_instance;
  ASSERT_TRUE(await([&] {
    for (const auto& [instance, s] : latest) {
      if (s.role() == "replay" && CounterValue(s, "priority_updates") > 0 && CounterValue(s, "inserts") > 0) {
        replay_instance = instance;
        return true;
      }
    }
    return false;
  }, 30s));
  EXPECT_EQ(counter(replay_instance, "rejected_sequences"), 0);
  EXPECT_EQ(counter("learner", "bad_batches"), 0);

  // SIGKILL an actor: the launcher restarts it and training goes on.
  const auto before_kill = ReadProcesses(run + "/processes");
  ASSERT_EQ(before_kill.size(), 4u) << ReadTextFile(run + "/processes");
  const pid_t killed = before_kill.at("actor-0");
  ASSERT_EQ(::kill(killed, SIGKILL), 0);
  const double updates_at_kill = counter("learner", "updates");
  ASSERT_TRUE(await([&] {
    const auto now = ReadProcesses(run + "/processes");
    return now.count("actor-0") && now.at("actor-0") != killed && latest.count("actor-0") &&
           static_cast<pid_t>(latest.at("actor-0").pid()) == now.at("actor-0") &&
           counter("actor-0", "env_steps") > 0 && counter("learner", "updates") > updates_at_kill + 5;
  }, 90s)) << ReadTextFile(tmp.path() + "/train.out") << "\n--- logs/actor-0.log (both processes) ---\n"
           << ReadTextFile(run + "/logs/actor-0.log") << "\n--- logs/replay.log ---\n"
           << ReadTextFile(run + "/logs/replay.log");
  const auto all = ReadProcesses(run + "/processes");

  // Ctrl-C twice (an impatient user): the stop hurries but stays orderly,
  // exit 0, final checkpoints, nothing left behind.
  const double updates_at_stop = counter("learner", "updates");
  train->Signal(SIGINT);
  std::this_thread::sleep_for(200ms);
  train->Signal(SIGINT);
  const auto code = train->Wait(180s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << ReadTextFile(tmp.path() + "/train.out");
  for (const auto& [name, pid] : all) EXPECT_FALSE(Alive(pid)) << name;
  EXPECT_FALSE(Alive(killed));
  EXPECT_EQ(LeftBehindShmFiles(shm_before, domains::kCluster), std::vector<std::string>{});
  const std::string out = ReadTextFile(tmp.path() + "/train.out");
  EXPECT_NE(out.find("actor-0 exited with code 137; restarting it"), std::string::npos) << out;
  EXPECT_NE(out.find("1 actor restarts"), std::string::npos) << out;
  EXPECT_NE(out.find("stopping sooner"), std::string::npos) << out;
  for (const char* file : {"config.yaml", "metrics.jsonl", "episodes.csv", "reward.png", "success.png",
                           "logs/learner.log", "logs/replay.log", "logs/actor-1.log"}) {
    EXPECT_TRUE(fs::exists(run + "/" + file)) << file;
  }
  EXPECT_FALSE(fs::exists(run + "/processes"));
  const double updates = LastMetric(run + "/metrics.jsonl", "updates");
  EXPECT_GT(updates, 10);
  const auto final_checkpoints = CompleteCheckpoints(run + "/checkpoints", "MANIFEST");
  ASSERT_FALSE(final_checkpoints.empty());
  EXPECT_GE(static_cast<double>(final_checkpoints.back().first), updates_at_stop) << "the final checkpoint";
  EXPECT_FALSE(fs::is_empty(run + "/replay_checkpoints"));
  // The final checkpoint was evaluated and kept as the best so far.
  const auto lines = [](const std::string& text) { return std::count(text.begin(), text.end(), '\n'); };
  const std::string evaluations = ReadTextFile(run + "/evaluations.csv");
  EXPECT_EQ(lines(evaluations), 2) << evaluations << out;  // header + the final checkpoint
  EXPECT_EQ(CompleteCheckpoints(run + "/best", "MANIFEST").size(), 1u);
  EXPECT_NE(out.find("best checkpoint: " + run + "/best/checkpoint-"), std::string::npos) << out;

  // --resume continues from the checkpoints, not from scratch.
  auto resumed = Launch("train --resume " + run + " " + domain + " --actors 1 --duration 40s",
                        tmp.path() + "/resume.out");
  const auto resumed_code = resumed->Wait(180s);
  ASSERT_TRUE(resumed_code.has_value());
  EXPECT_EQ(*resumed_code, 0) << ReadTextFile(tmp.path() + "/resume.out");
  const std::string learner_log = ReadTextFile(run + "/logs/learner.log");
  EXPECT_NE(learner_log.find("resumed from " + run + "/checkpoints/checkpoint-"), std::string::npos) << learner_log;
  EXPECT_NE(ReadTextFile(run + "/logs/replay.log").find("restored"), std::string::npos);
  EXPECT_GT(LastMetric(run + "/metrics.jsonl", "updates"), updates);
  // The summary's rate counts this run's updates, not those it resumed from.
  const std::string resume_out = ReadTextFile(tmp.path() + "/resume.out");
  const auto summary = resume_out.rfind("trackgym train: ");
  ASSERT_NE(summary, std::string::npos) << resume_out;
  double seconds = 0, total_updates = 0, rate = 0;
  ASSERT_EQ(std::sscanf(resume_out.c_str() + summary,
                        "trackgym train: %lf s, %*f env steps (%*f steps/s), %lf updates (%lf/s)", &seconds,
                        &total_updates, &rate), 3) << resume_out;
  EXPECT_GT(total_updates, updates) << "the total counts the resumed run's updates too";
  EXPECT_LE(rate * seconds, total_updates - updates + 0.01 * seconds + rate + 1) << resume_out;
  EXPECT_EQ(RunIdOf(run), run_id) << "--resume keeps the run's identity";
  EXPECT_EQ(LeftBehindShmFiles(shm_before, domains::kCluster), std::vector<std::string>{});
  // 40 s with a checkpoint every 20 s: one evaluated while training, then the final one.
  const std::string resumed_evaluations = ReadTextFile(run + "/evaluations.csv");
  EXPECT_GE(lines(resumed_evaluations), 4) << resumed_evaluations;
  EXPECT_EQ(CompleteCheckpoints(run + "/best", "MANIFEST").size(), 1u);

  // eval prints the Table I row for the newest checkpoint.
  auto eval = Launch("eval --checkpoint " + run + " --episodes 3 --record " + tmp.path() + "/videos",
                     tmp.path() + "/eval.out");
  const auto eval_code = eval->Wait(120s);
  ASSERT_TRUE(eval_code.has_value());
  const std::string table = ReadTextFile(tmp.path() + "/eval.out");
  EXPECT_EQ(*eval_code, 0) << table;
  EXPECT_NE(table.find("| algorithm | success % | mean interception steps | mean reward |"), std::string::npos)
      << table;
  EXPECT_NE(table.find("| double_dueling | "), std::string::npos) << table;
  EXPECT_TRUE(fs::exists(tmp.path() + "/videos/episode_0/episode.avi"));

  auto best = Launch("eval --checkpoint " + run + "/best --episodes 2", tmp.path() + "/eval_best.out");
  const auto best_code = best->Wait(120s);
  ASSERT_TRUE(best_code.has_value());
  const std::string best_table = ReadTextFile(tmp.path() + "/eval_best.out");
  EXPECT_EQ(*best_code, 0) << best_table;
  EXPECT_NE(best_table.find("checkpoint " + run + "/best/checkpoint-"), std::string::npos) << best_table;

  // A damaged newest checkpoint (a file that no longer matches its MANIFEST):
  // eval of the run takes the one before it, and says which it skipped.
  const auto checkpoints = CompleteCheckpoints(run + "/checkpoints", "MANIFEST");
  ASSERT_GE(checkpoints.size(), 2u);
  const fs::path newest = checkpoints.back().second;
  for (const auto& file : fs::directory_iterator(newest)) {
    if (file.path().filename() != "MANIFEST") fs::resize_file(file.path(), fs::file_size(file.path()) / 2);
  }
  auto fallback = Launch("eval --checkpoint " + run + " --episodes 1", tmp.path() + "/eval_fallback.out");
  const auto fallback_code = fallback->Wait(120s);
  ASSERT_TRUE(fallback_code.has_value());
  const std::string fallback_out = ReadTextFile(tmp.path() + "/eval_fallback.out");
  EXPECT_EQ(*fallback_code, 0) << fallback_out;
  EXPECT_NE(fallback_out.find(newest.string()), std::string::npos) << "names the skipped one: " << fallback_out;
  EXPECT_NE(fallback_out.find("checkpoint " + checkpoints[checkpoints.size() - 2].second + " (update"),
            std::string::npos)
      << fallback_out;
}

// SIGKILL the learner, then the replay server: the launcher restarts each
// from its newest checkpoint while the actor keeps going, and training goes on.
// Two runs on one domain and one host: each sees only its own processes and
// its table gets only its own experience and priorities (the other
// learner's keys would be unknown here).
TEST_F(ClusterTest, TwoRunsOnOneDomainTrainSideBySideUnawareOfEachOther) {
  TempDir tmp;
  const std::string config = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
  std::vector<std::unique_ptr<ChildProcess>> trains;
  std::vector<std::unique_ptr<StatusWatcher>> watchers;
  for (const char* name : {"a", "b"}) {
    const std::string run = tmp.path() + "/" + name;
    trains.push_back(Launch("train --config " + config + " --set transport.domain_id=" +
                                std::to_string(domains::kTwoClusters) +
                                " --set training.evaluation.episodes=0 --set replay.table.max_steps=1000000"
                                " --actors 1 --duration 90s --run-dir " + run,
                            tmp.path() + "/" + name + ".out"));
    watchers.push_back(std::make_unique<StatusWatcher>(domains::kTwoClusters, RunIdOf(run)));
  }
  for (auto& watcher : watchers) {
    ASSERT_TRUE(watcher->Await([&] {
      return watcher->RoleCounter("learner", "updates") >= 10 && watcher->RoleCounter("replay", "priority_updates") > 0 &&
             watcher->RoleCounter("actor", "weights_version") > 1;
    }, 150s)) << ReadTextFile(tmp.path() + "/a.out") << ReadTextFile(tmp.path() + "/b.out");
  }
  for (auto& watcher : watchers) {
    std::set<std::string> instances;
    for (const auto& [instance, s] : watcher->by_instance()) instances.insert(instance);
    EXPECT_EQ(instances.size(), 3u) << "one replay server, one learner, one actor";
    // Nothing is evicted from a table this large: an unknown key is the other learner's.
    EXPECT_EQ(watcher->RoleCounter("replay", "unknown_priority_keys"), 0);
    EXPECT_EQ(watcher->RoleCounter("replay", "dropped_samples"), 0);
  }
  for (auto& train : trains) {
    train->Signal(SIGINT);
    EXPECT_EQ(train->Wait(180s), 0);
  }
  for (const char* name : {"a", "b"}) {
    const std::string out = ReadTextFile(tmp.path() + "/" + name + ".out");
    EXPECT_EQ(out.find("(2 actors)"), std::string::npos) << out;
  }
}

TEST_F(ClusterTest, AKilledLearnerOrReplayServerIsRestartedFromItsCheckpointAndTrainingGoesOn) {
  TempDir tmp;
  const std::string run = tmp.path() + "/run";
  const std::string config = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
  const auto shm_before = launcher::FastDdsShmFiles();
  auto train = Launch("train --config " + config + " --set transport.domain_id=" +
                          std::to_string(domains::kServerKills) +
                          " --set training.checkpoint_period_s=4 --set replay.checkpoint_period_s=4"
                          " --set training.evaluation.episodes=0 --actors 1 --duration 300s --run-dir " + run,
                      tmp.path() + "/train.out");
  StatusWatcher status(domains::kServerKills, RunIdOf(run));
  const auto& by_role = status.by_role();
  auto await = [&](auto&& done, std::chrono::seconds timeout) { return status.Await(done, timeout); };
  auto counter = [&](const std::string& role, const std::string& name) { return status.RoleCounter(role, name); };
  auto from = [&](const std::string& role, pid_t pid) {
    return by_role.count(role) && static_cast<pid_t>(by_role.at(role).pid()) == pid;
  };
  const auto train_out = [&] { return ReadTextFile(tmp.path() + "/train.out"); };

  // Training, with a learner and a replay checkpoint on disk.
  ASSERT_TRUE(await([&] {
    return counter("learner", "updates") >= 10 && !CompleteCheckpoints(run + "/checkpoints", "MANIFEST").empty() &&
           !CompleteCheckpoints(run + "/replay_checkpoints", "DONE").empty();
  }, 150s)) << train_out();

  // The learner: restarted with --resume, it continues from its checkpoint.
  // It comes back publishing versions below the one the actor acts with,
  // and the actor takes them up.
  const pid_t learner = ReadProcesses(run + "/processes").at("learner");
  ASSERT_EQ(::kill(learner, SIGKILL), 0);
  const double checkpointed = static_cast<double>(CompleteCheckpoints(run + "/checkpoints", "MANIFEST").back().first);
  ASSERT_TRUE(await([&] {
    const auto now = ReadProcesses(run + "/processes");
    return now.count("learner") && now.at("learner") != learner && from("learner", now.at("learner")) &&
           counter("learner", "updates") > checkpointed + 5;
  }, 120s)) << train_out();
  EXPECT_TRUE(await([&] { return ReadTextFile(run + "/logs/actor-0.log").find("of a new learner replace") !=
                                   std::string::npos; }, 60s))
      << ReadTextFile(run + "/logs/actor-0.log");
  EXPECT_NE(ReadTextFile(run + "/logs/learner.log").find("resumed from " + run + "/checkpoints/checkpoint-"),
            std::string::npos);

  // The replay server: restarted with --restore, the actor's experience and
  // the learner's requests find it again.
  const pid_t replay = ReadProcesses(run + "/processes").at("replay");
  ASSERT_EQ(::kill(replay, SIGKILL), 0);
  const double updates_at_kill = counter("learner", "updates");
  ASSERT_TRUE(await([&] {
    const auto now = ReadProcesses(run + "/processes");
    return now.count("replay") && now.at("replay") != replay && from("replay", now.at("replay"));
  }, 60s)) << train_out();
  const double inserts_at_restart = counter("replay", "inserts");
  ASSERT_TRUE(await([&] {
    return counter("replay", "inserts") > inserts_at_restart && counter("learner", "updates") > updates_at_kill + 5;
  }, 120s)) << train_out();
  const std::string replay_log = ReadTextFile(run + "/logs/replay.log");
  EXPECT_NE(replay_log.find("restored"), std::string::npos) << replay_log;
  EXPECT_NE(replay_log.find("sequences logged after " + run + "/replay_checkpoints/checkpoint-"), std::string::npos)
      << replay_log;

  train->Signal(SIGINT);
  const auto code = train->Wait(180s);
  ASSERT_TRUE(code.has_value());
  const std::string out = train_out();
  EXPECT_EQ(*code, 0) << out;
  EXPECT_NE(out.find("learner exited with code 137; restarting it"), std::string::npos) << out;
  EXPECT_NE(out.find("replay exited with code 137; restarting it"), std::string::npos) << out;
  EXPECT_NE(out.find("1 learner, 1 replay restarts"), std::string::npos) << out;
  EXPECT_EQ(LeftBehindShmFiles(shm_before, domains::kServerKills), std::vector<std::string>{});
}

// Every entry of a checkpoint directory is a complete checkpoint: nothing
// half-written, no temporary directory left.
std::vector<std::string> IncompleteEntries(const std::string& dir, const std::string& marker) {
  std::set<std::string> complete;
  for (const auto& [number, path] : CompleteCheckpoints(dir, marker)) complete.insert(fs::path(path).filename());
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!complete.count(entry.path().filename())) out.push_back(entry.path().filename());
  }
  return out;
}

// The number right after the first `prefix` in `text`; -1 if there is none.
double NumberAfter(const std::string& text, const std::string& prefix) {
  const size_t at = text.find(prefix);
  return at == std::string::npos ? -1 : std::atof(text.c_str() + at + prefix.size());
}

// Lines of a JSON-lines file that are not one whole object.
int TornLines(const std::string& path) {
  std::ifstream in(path);
  int torn = 0;
  for (std::string line; std::getline(in, line);) torn += line.empty() || line.front() != '{' || line.back() != '}';
  return torn;
}

// The run directory on a disk that fills up mid-run: the checkpoints that
// cannot be written are left out whole (nothing half-written published, no
// temporary directory), training goes on and the progress line names the
// servers that cannot write; once there is room again the checkpoints and
// the held-back records come back, and the run resumes from its newest
// complete checkpoint.
TEST_F(ClusterTest, OnAFullDiskTrainingGoesOnNothingBrokenIsPublishedAndTheRunResumes) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs";
  TempDir tmp;
  const SmallDisk disk(tmp.path() + "/disk", "1g");
  ASSERT_TRUE(disk.mounted());
  const std::string run = tmp.path() + "/disk/run";
  const std::string config = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
  const std::string domain = "--set transport.domain_id=" + std::to_string(domains::kFullDisk);
  const auto shm_before = launcher::FastDdsShmFiles();
  auto train = Launch("train --config " + config + " " + domain +
                          " --set training.checkpoint_period_s=3 --set replay.checkpoint_period_s=3"
                          " --set training.evaluation.episodes=0 --actors 1 --duration 300s --run-dir " + run,
                      tmp.path() + "/train.out");
  StatusWatcher status(domains::kFullDisk, RunIdOf(run));
  auto await = [&](auto&& done, std::chrono::seconds timeout) { return status.Await(done, timeout); };
  auto counter = [&](const std::string& role, const std::string& name) { return status.RoleCounter(role, name); };
  const auto train_out = [&] { return ReadTextFile(tmp.path() + "/train.out"); };
  const std::string learner_dir = run + "/checkpoints", replay_dir = run + "/replay_checkpoints";
  ASSERT_TRUE(await([&] {
    return counter("learner", "updates") >= 10 && !CompleteCheckpoints(learner_dir, "MANIFEST").empty() &&
           !CompleteCheckpoints(replay_dir, "DONE").empty();
  }, 150s)) << train_out();

  disk.Fill();
  const double updates_when_full = counter("learner", "updates");
  ASSERT_TRUE(await([&] {
    return counter("learner", "failed_checkpoints") >= 2 && counter("replay", "failed_checkpoints") >= 2 &&
           counter("learner", "writes_failing") == 1 && counter("replay", "writes_failing") == 1 &&
           counter("learner", "updates") > updates_when_full + 10;
  }, 120s)) << train_out();
  EXPECT_TRUE(PollUntil([&] { return train_out().find("writes failing: learner, replay") != std::string::npos; },
                        60s))
      << train_out();
  EXPECT_EQ(IncompleteEntries(learner_dir, "MANIFEST"), std::vector<std::string>{});
  EXPECT_EQ(IncompleteEntries(replay_dir, "DONE"), std::vector<std::string>{});
  EXPECT_EQ(TornLines(run + "/metrics.jsonl"), 0);

  disk.Unfill();
  const uint64_t learner_newest = CompleteCheckpoints(learner_dir, "MANIFEST").back().first;
  const uint64_t replay_newest = CompleteCheckpoints(replay_dir, "DONE").back().first;
  ASSERT_TRUE(await([&] {
    return counter("learner", "writes_failing") == 0 && counter("replay", "writes_failing") == 0 &&
           CompleteCheckpoints(learner_dir, "MANIFEST").back().first > learner_newest &&
           CompleteCheckpoints(replay_dir, "DONE").back().first > replay_newest;
  }, 60s)) << train_out() << ReadTextFile(run + "/logs/replay.log");
  // The records held back while the disk was full are written, whole.
  EXPECT_GT(LastMetric(run + "/metrics.jsonl", "updates"), updates_when_full + 10);
  EXPECT_EQ(TornLines(run + "/metrics.jsonl"), 0);

  train->Signal(SIGINT);
  const auto code = train->Wait(180s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << train_out();
  const auto newest = CompleteCheckpoints(learner_dir, "MANIFEST").back().second;
  auto resumed = Launch("train --resume " + run + " " + domain + " --actors 1 --duration 20s",
                        tmp.path() + "/resume.out");
  const auto resumed_code = resumed->Wait(180s);
  ASSERT_TRUE(resumed_code.has_value());
  EXPECT_EQ(*resumed_code, 0) << ReadTextFile(tmp.path() + "/resume.out");
  const std::string learner_log = ReadTextFile(run + "/logs/learner.log");
  EXPECT_NE(learner_log.find("resumed from " + newest + " "), std::string::npos) << learner_log;
  EXPECT_NE(ReadTextFile(run + "/logs/replay.log").find("restored"), std::string::npos);
  EXPECT_EQ(LeftBehindShmFiles(shm_before, domains::kFullDisk), std::vector<std::string>{});
}

// The launcher SIGKILLed mid-run (a closed terminal, an OOM kill): a second
// launcher on the run directory is refused while any process of the run
// lives; the children stop in order on their own with final checkpoints
// that hold every update and every sequence they had; --resume continues
// from there.
TEST_F(ClusterTest, AKilledLauncherLeavesFinalCheckpointsAndTheRunDirectoryBusyUntilItsChildrenAreGone) {
  TempDir tmp;
  const std::string run = tmp.path() + "/run";
  const std::string config = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
  const std::string domain = "--set transport.domain_id=" + std::to_string(domains::kKilledLauncher);
  const auto shm_before = launcher::FastDdsShmFiles();
  // Checkpoints only at the stop: whatever is on disk afterwards is the final one.
  auto train = Launch("train --config " + config + " " + domain +
                          " --set training.checkpoint_period_s=3600 --set replay.checkpoint_period_s=3600"
                          " --set training.evaluation.episodes=0 --actors 1 --duration 300s --run-dir " + run,
                      tmp.path() + "/train.out");
  StatusWatcher status(domains::kKilledLauncher, RunIdOf(run));
  auto counter = [&](const std::string& role, const std::string& name) { return status.RoleCounter(role, name); };
  ASSERT_TRUE(status.Await([&] { return counter("learner", "updates") >= 20 && counter("replay", "inserts") > 0; },
                           150s))
      << ReadTextFile(tmp.path() + "/train.out");

  auto second = Launch("train --resume " + run + " " + domain + " --actors 1 --duration 20s",
                       tmp.path() + "/second.out");
  const auto second_code = second->Wait(60s);
  ASSERT_TRUE(second_code.has_value());
  const std::string second_out = ReadTextFile(tmp.path() + "/second.out");
  EXPECT_NE(*second_code, 0) << second_out;
  EXPECT_NE(second_out.find(run + " is in use by another run (pid " + std::to_string(train->pid())),
            std::string::npos)
      << second_out;

  const auto children = ReadProcesses(run + "/processes");
  ASSERT_EQ(children.size(), 3u);
  train->Signal(SIGKILL);
  ASSERT_TRUE(train->Wait(30s).has_value());
  // Their newest heartbeats before they stopped: what the final checkpoints must hold.
  (void)status.Await([] { return false; }, 3s);
  const double updates = counter("learner", "updates");
  const double items = counter("replay", "items");
  ASSERT_TRUE(RunDirectoryLock::WaitUntilFree(run, 180s).ok());
  for (const auto& [name, pid] : children) EXPECT_FALSE(Alive(pid)) << name;
  const auto learner_checkpoints = CompleteCheckpoints(run + "/checkpoints", "MANIFEST");
  ASSERT_EQ(learner_checkpoints.size(), 1u);
  EXPECT_GE(static_cast<double>(learner_checkpoints.back().first), updates);
  ASSERT_EQ(CompleteCheckpoints(run + "/replay_checkpoints", "DONE").size(), 1u);
  const std::string replay_log = ReadTextFile(run + "/logs/replay.log");
  const double checkpointed_items =
      NumberAfter(replay_log, "replay checkpoint " + run + "/replay_checkpoints/checkpoint-1 (");
  EXPECT_GE(checkpointed_items, items) << replay_log;

  auto resumed = Launch("train --resume " + run + " " + domain + " --actors 1 --duration 20s",
                        tmp.path() + "/resume.out");
  const auto resumed_code = resumed->Wait(180s);
  ASSERT_TRUE(resumed_code.has_value());
  EXPECT_EQ(*resumed_code, 0) << ReadTextFile(tmp.path() + "/resume.out");
  EXPECT_NE(ReadTextFile(run + "/logs/learner.log").find("resumed from " + learner_checkpoints.back().second + " "),
            std::string::npos);
  EXPECT_EQ(NumberAfter(ReadTextFile(run + "/logs/replay.log"), "restored "), checkpointed_items);
  EXPECT_EQ(LeftBehindShmFiles(shm_before, domains::kKilledLauncher), std::vector<std::string>{});
}

// Logged experience as a stream: a run that keeps its whole experience log
// (--log-experience), then a run that trains from that log alone
// (--from-log, --actors 0). The log is fed at the rate limiter's pace,
// round after round, so the learner never waits for actors that are not
// there: its updates keep rising into the log's second round, and its
// checkpoint evaluates.
TEST_F(ClusterTest, TrainsFromALoggedStreamAloneWithoutStalling) {
  TempDir tmp;
  const std::string config = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
  const std::string domain = "--set transport.domain_id=" + std::to_string(domains::kFromLog);
  auto refused = Launch("train --config " + config + " " + domain + " --from-log " + tmp.path() +
                            "/nothing --actors 0 --duration 10s --run-dir " + tmp.path() + "/refused",
                        tmp.path() + "/refused.out");
  EXPECT_EQ(refused->Wait(60s), 2);
  EXPECT_NE(ReadTextFile(tmp.path() + "/refused.out").find(tmp.path() + "/nothing"), std::string::npos);

  const std::string logged = tmp.path() + "/logged";
  auto first = Launch("train --config " + config + " " + domain +
                          " --set training.evaluation.episodes=0 --log-experience --actors 1 --duration 15s --run-dir " +
                          logged,
                      tmp.path() + "/first.out");
  ASSERT_EQ(first->Wait(180s), 0) << ReadTextFile(tmp.path() + "/first.out");
  uint64_t logged_records = 0;
  replay::LogReadReport report;
  ASSERT_TRUE(replay::ReadExperienceLog(logged + "/experience_log", [&](msg::Sequence&&) {
    ++logged_records;
    return true;
  }, &report).ok());
  ASSERT_GT(logged_records, 100u) << "--log-experience keeps the whole log";

  const std::string run = tmp.path() + "/from_log";
  auto train = Launch("train --config " + config + " " + domain + " --from-log " + logged +
                          "/experience_log --actors 0 --duration 300s --run-dir " + run,
                      tmp.path() + "/train.out");
  StatusWatcher status(domains::kFromLog, RunIdOf(run));
  auto counter = [&](const std::string& role, const std::string& name) { return status.RoleCounter(role, name); };
  const auto train_out = [&] { return ReadTextFile(tmp.path() + "/train.out"); };
  ASSERT_TRUE(status.Await([&] { return counter("learner", "updates") >= 20 && counter("replay", "log_fed") > 0; },
                           120s))
      << train_out();
  const double updates_in_round_one = counter("learner", "updates");
  ASSERT_TRUE(status.Await([&] {
    return counter("replay", "log_epoch") >= 2 && counter("learner", "updates") > updates_in_round_one + 50;
  }, 120s)) << train_out() << ReadTextFile(run + "/logs/replay.log");
  EXPECT_EQ(counter("replay", "log_records_per_epoch"), static_cast<double>(logged_records));
  EXPECT_EQ(counter("replay", "log_skipped"), 0);
  EXPECT_EQ(status.by_instance().size(), 2u) << "a replay server and a learner, no actor";

  train->Signal(SIGINT);
  const auto code = train->Wait(180s);
  ASSERT_TRUE(code.has_value());
  const std::string out = train_out();
  EXPECT_EQ(*code, 0) << out;
  EXPECT_FALSE(CompleteCheckpoints(run + "/best", "MANIFEST").empty()) << "the final checkpoint was evaluated";
}

// An actor host pointed at an address where no run is served says so within
// its timeout, naming the address; one that cannot even be resolved, at once.
TEST_F(ClusterTest, AnActorHostPointedAtADeadAddressFailsFastNamingIt) {
  TempDir tmp;
  const std::string log = tmp.path() + "/actors.log";
  const auto start = std::chrono::steady_clock::now();
  auto actors = Launch("actors --join 127.0.0.1:9 --count 1 --timeout 3s --domain " +
                           std::to_string(domains::kDeadServer) + " --dir " + tmp.path() + "/join",
                       log);
  EXPECT_EQ(actors->Wait(30s), 1) << ReadTextFile(log);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 15s);
  EXPECT_NE(ReadTextFile(log).find("no TrackGym run answered at 127.0.0.1:9 (domain " +
                                   std::to_string(domains::kDeadServer) + ") within 0:03"),
            std::string::npos)
      << ReadTextFile(log);
  EXPECT_FALSE(fs::exists(tmp.path() + "/join"));  // nothing written for a run it never found

  auto unresolvable = Launch("actors --join no-such-host.invalid:11811", log);
  EXPECT_EQ(unresolvable->Wait(30s), 2) << ReadTextFile(log);
  EXPECT_NE(ReadTextFile(log).find("cannot resolve host 'no-such-host.invalid'"), std::string::npos)
      << ReadTextFile(log);
}

// DDS Security (trackgym train --secure): the run trains authenticated and
// encrypted; a participant without an identity from the run's CA hears
// nothing and matches nothing; an actor's identity cannot publish weights.
TEST_F(ClusterTest, ASecureRunTrainsWhileOutsidersReachNothingAndActorsCannotPublishWeights) {
  TempDir tmp;
  const std::string run = tmp.path() + "/run";
  auto train = Launch("train --config " + std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml" +
                          " --set transport.domain_id=" + std::to_string(domains::kSecure) +
                          " --set training.evaluation.episodes=0 --secure --actors 1 --duration 10m --run-dir " + run,
                      tmp.path() + "/train.out");
  const auto out = [&] { return ReadTextFile(tmp.path() + "/train.out") + ReadTextFile(run + "/logs/learner.log"); };
  ASSERT_TRUE(PollUntil([&] { return train->Wait(0ms) || LastMetric(run + "/metrics.jsonl", "updates") >= 5; }, 180s));
  ASSERT_FALSE(train->Wait(0ms).has_value()) << out();
  const auto config = LoadConfig<run::RunConfig>(run + "/config.yaml");
  ASSERT_EQ(config.transport.security.dir, fs::absolute(run + "/security").lexically_normal().string());

  TransportConfig outsider = config.transport;
  outsider.security.dir.clear();
  outsider.shared_memory = false;
  auto plain = std::make_shared<DdsParticipant>(outsider, "outsider");
  TopicReader<msg::ProcessStatus> status(plain, topics::kStatus,
                                         [](const msg::ProcessStatus& s) { return ValidateProcessStatus(s); });
  TopicWriter<msg::Weights> weights(plain, topics::kWeights);
  std::this_thread::sleep_for(5s);
  msg::ProcessStatus heard;
  EXPECT_FALSE(status.Take(0ms, &heard).ok()) << "an unauthenticated reader heard " << heard.instance();
  EXPECT_EQ(weights.matched_readers(), 0u);

  TransportConfig insider = config.transport;
  insider.shared_memory = false;
  // On a loaded machine the authentication handshake is retried, and Fast DDS's stateless writers see the
  // same remote reader again; they update its locators and say so (seen once in a clean-clone CI).
  ExpectLogContaining("Attempting to add existing reader, updating information");
  auto actor = std::make_shared<DdsParticipant>(insider, "rogue-actor", SecurityRole::kActor);
  TopicWriter<msg::Sequence> experience(actor, topics::kExperience);  // what an actor may do
  // Authentication, then secure discovery: the whole test takes 12 s on a quiet machine, but once in a
  // loaded CI this match took more than 30 s.
  EXPECT_TRUE(experience.WaitForReaders(1, 90s).ok()) << "the replay server reads authenticated actors";
  ExpectLogContaining("trackgym/weights topic not found in allow rule");  // Fast DDS says why it refused
  ExpectLogContaining("Problem creating associated Writer");
  EXPECT_THROW(TopicWriter<msg::Weights>(actor, topics::kWeights), std::runtime_error);

  train->Signal(SIGINT);
  EXPECT_EQ(train->Wait(180s), 0) << out();
}

// A RELIABLE reader in the run's partition whose history is full and which
// never takes: it acknowledges nothing more, and before flow control moved to
// the application (experience acknowledgements, KEEP_LAST writers) it froze
// every KEEP_ALL writer it matched (updates/s fell to 0).
class StuckReader {
 public:
  template <typename Message>
  static std::unique_ptr<StuckReader> On(std::shared_ptr<DdsParticipant> participant, const TopicSpec& spec) {
    namespace dds = eprosima::fastdds::dds;
    auto stuck = std::unique_ptr<StuckReader>(new StuckReader(participant));
    dds::Topic* topic =
        participant->GetTopic(spec.name, dds::TypeSupport(new typename MessageTraits<Message>::PubSubType()));
    dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
    qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_samples = 1;
    qos.resource_limits().max_instances = 1;
    qos.resource_limits().max_samples_per_instance = 1;
    qos.resource_limits().allocated_samples = 1;
    qos.data_sharing().off();
    stuck->reader_ = participant->subscriber()->create_datareader(topic, qos);
    return stuck;
  }
  ~StuckReader() {
    if (reader_ != nullptr) participant_->subscriber()->delete_datareader(reader_);
  }
  bool matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count > 0;
  }

 private:
  explicit StuckReader(std::shared_ptr<DdsParticipant> participant) : participant_(std::move(participant)) {}
  std::shared_ptr<DdsParticipant> participant_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

TEST_F(ClusterTest, ReadersThatNeverTakeCostTrainingABoundedDelayNotItsProgress) {
  TempDir tmp;
  const std::string run = tmp.path() + "/run";
  auto train = Launch("train --config " + std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml" +
                          " --set transport.domain_id=" + std::to_string(domains::kStuckReaders) +
                          " --set training.evaluation.episodes=0 --set replay.table.max_steps=1000000"
                          " --actors 1 --duration 10m --run-dir " + run,
                      tmp.path() + "/train.out");
  const auto out = [&] { return ReadTextFile(tmp.path() + "/train.out"); };
  StatusWatcher watcher(domains::kStuckReaders, RunIdOf(run));
  const auto counts = [&] {
    return std::make_pair(watcher.RoleCounter("learner", "updates"), watcher.RoleCounter("replay", "inserts"));
  };
  ASSERT_TRUE(watcher.Await([&] { return counts().first >= 5; }, 180s)) << out();
  // Progress over 20 s, unhindered...
  (void)watcher.Await([] { return false; }, 20s);
  const auto before = counts();
  (void)watcher.Await([] { return false; }, 20s);
  const double updates_alone = counts().first - before.first;
  const double inserts_alone = counts().second - before.second;

  // ...then with a stuck reader on every topic a cluster process writes loss-free.
  TransportConfig foreign = LoadConfig<run::RunConfig>(run + "/config.yaml").transport;
  foreign.shared_memory = false;
  auto participant = std::make_shared<DdsParticipant>(foreign, "stuck-readers");
  std::vector<std::unique_ptr<StuckReader>> stuck;
  stuck.push_back(StuckReader::On<msg::Sequence>(participant, topics::kExperience));
  stuck.push_back(StuckReader::On<msg::SampleBatch>(participant, topics::kSampleBatches));
  stuck.push_back(StuckReader::On<msg::SampleRequest>(participant, topics::kSampleRequests));
  stuck.push_back(StuckReader::On<msg::PriorityUpdate>(participant, topics::kPriorityUpdates));
  stuck.push_back(StuckReader::On<msg::EpisodeResult>(participant, topics::kEpisodeResults));
  ASSERT_TRUE(PollUntil([&] {
    return std::all_of(stuck.begin(), stuck.end(), [](const auto& r) { return r->matched(); });
  }, 30s)) << "the stuck readers must match the cluster's writers for this test to mean anything";
  // The bound: 10 s to settle, then at least a third of the unhindered progress.
  (void)watcher.Await([] { return false; }, 10s);
  const auto settled = counts();
  (void)watcher.Await([] { return false; }, 20s);
  const double updates_stuck = counts().first - settled.first;
  const double inserts_stuck = counts().second - settled.second;
  EXPECT_GT(updates_alone, 0) << out();
  EXPECT_GE(updates_stuck, updates_alone / 3) << "updates in 20 s: " << updates_alone << " alone, " << updates_stuck
                                             << " beside the stuck readers\n" << out();
  EXPECT_GE(inserts_stuck, inserts_alone / 3) << "inserts in 20 s: " << inserts_alone << " alone, " << inserts_stuck
                                             << " beside the stuck readers";
  // The figures of docs/transport.md ("Readers that stop acknowledging").
  std::printf("updates in 20 s: %.0f alone, %.0f beside the stuck readers; inserts: %.0f, %.0f\n", updates_alone,
              updates_stuck, inserts_alone, inserts_stuck);
  train->Signal(SIGINT);
  EXPECT_EQ(train->Wait(180s), 0) << out();
  // Only now: deleted while the cluster still sends them data, they make
  // this process log "Data received when NO readers are listening".
  stuck.clear();
}

}  // namespace
}  // namespace trackgym::testing
