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
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "child_process.h"
#include "log_guard.h"
#include "test_domains.h"
#include "text_file.h"
#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/poll_until.h"
#include "trackgym/common/process_status.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/launcher/shm_janitor.h"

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

// Fast DDS shared-memory files left behind since `before` (tests running
// beside this one may hold files of their own, but those are in use).
std::vector<std::string> NewShmFiles(const std::set<std::string>& before) {
  const auto orphaned = launcher::OrphanedShmFiles(before);
  return {orphaned.begin(), orphaned.end()};
}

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
  explicit StatusWatcher(int domain)
      : participant_(std::make_shared<DdsParticipant>(UdpOnly(domain), "cluster-test")),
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
  static TransportConfig UdpOnly(int domain) {
    TransportConfig transport;
    transport.domain_id = domain;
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

class ClusterTest : public TrackGymTest {};

TEST_F(ClusterTest, TrainsSurvivesAKilledActorStopsCleanlyResumesAndEvaluates) {
  TempDir tmp;
  const std::string run = tmp.path() + "/run";
  const std::string config = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
  const std::string domain = "--set transport.domain_id=" + std::to_string(domains::kCluster);
  const auto shm_before = launcher::FastDdsShmFiles();

  StatusWatcher status(domains::kCluster);
  auto train = Launch("train --config " + config + " " + domain + " --actors 2 --duration 240s --run-dir " + run,
                      tmp.path() + "/train.out");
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
  }, 90s)) << ReadTextFile(tmp.path() + "/train.out");
  const auto all = ReadProcesses(run + "/processes");

  // Ctrl-C: everything stops in order, exit 0, nothing left behind.
  train->Signal(SIGINT);
  const auto code = train->Wait(180s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << ReadTextFile(tmp.path() + "/train.out");
  for (const auto& [name, pid] : all) EXPECT_FALSE(Alive(pid)) << name;
  EXPECT_FALSE(Alive(killed));
  EXPECT_EQ(NewShmFiles(shm_before), std::vector<std::string>{});
  const std::string out = ReadTextFile(tmp.path() + "/train.out");
  EXPECT_NE(out.find("actor-0 exited with code 137; restarting it"), std::string::npos) << out;
  EXPECT_NE(out.find("1 actor restarts"), std::string::npos) << out;
  for (const char* file : {"config.yaml", "metrics.jsonl", "episodes.csv", "reward.png", "success.png",
                           "logs/learner.log", "logs/replay.log", "logs/actor-1.log"}) {
    EXPECT_TRUE(fs::exists(run + "/" + file)) << file;
  }
  EXPECT_FALSE(fs::exists(run + "/processes"));
  const double updates = LastMetric(run + "/metrics.jsonl", "updates");
  EXPECT_GT(updates, 10);
  ASSERT_TRUE(fs::exists(run + "/checkpoints"));
  EXPECT_FALSE(fs::is_empty(run + "/checkpoints"));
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
  EXPECT_EQ(NewShmFiles(shm_before), std::vector<std::string>{});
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
}

// SIGKILL the learner, then the replay server: the launcher restarts each
// from its newest checkpoint while the actor keeps going, and training goes on.
TEST_F(ClusterTest, AKilledLearnerOrReplayServerIsRestartedFromItsCheckpointAndTrainingGoesOn) {
  TempDir tmp;
  const std::string run = tmp.path() + "/run";
  const std::string config = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
  const auto shm_before = launcher::FastDdsShmFiles();
  StatusWatcher status(domains::kServerKills);
  auto train = Launch("train --config " + config + " --set transport.domain_id=" +
                          std::to_string(domains::kServerKills) +
                          " --set training.checkpoint_period_s=4 --set replay.checkpoint_period_s=4"
                          " --set training.evaluation.episodes=0 --actors 1 --duration 300s --run-dir " + run,
                      tmp.path() + "/train.out");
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
  const pid_t learner = ReadProcesses(run + "/processes").at("learner");
  ASSERT_EQ(::kill(learner, SIGKILL), 0);
  const double checkpointed = static_cast<double>(CompleteCheckpoints(run + "/checkpoints", "MANIFEST").back().first);
  ASSERT_TRUE(await([&] {
    const auto now = ReadProcesses(run + "/processes");
    return now.count("learner") && now.at("learner") != learner && from("learner", now.at("learner")) &&
           counter("learner", "updates") > checkpointed + 5;
  }, 120s)) << train_out();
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
  EXPECT_EQ(NewShmFiles(shm_before), std::vector<std::string>{});
}

}  // namespace
}  // namespace trackgym::testing
