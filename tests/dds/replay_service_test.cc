// trackgym-replay as a process, fed by two actor-like publishers and a
// malformed one, sampled by a learner-like process (this test), with
// priority updates, a final checkpoint on SIGTERM and a restore.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>
#include <thread>

#include "child_process.h"
#include "log_guard.h"
#include "message_kinds.h"
#include "test_domains.h"
#include "text_file.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"
#include "trackgym/replay/experience_log.h"
#include "trackgym/replay/experience_log_player.h"
#include "trackgym/replay/replay_config.h"
#include "trackgym/replay/replay_service.h"
#include "trackgym/replay/table.h"
#include "trackgym/replay/table_restore.h"

namespace trackgym::testing {
namespace {

using namespace std::chrono_literals;

double Counter(const msg::ProcessStatus& s, const std::string& name) {
  for (const auto& c : s.counters()) {
    if (c.name() == name) return c.value();
  }
  return -1;
}

// Takes status heartbeats until `done(status)` holds; false on timeout.
template <typename Done>
bool AwaitStatus(TopicReader<msg::ProcessStatus>& reader, Done&& done, std::chrono::seconds timeout,
                 msg::ProcessStatus* last) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (reader.Take(500ms, last).ok() && last->role() == "replay" && done(*last)) return true;
  }
  return false;
}

// The nice value of every thread of process `pid` (field 19 of
// /proc/PID/task/TID/stat, counted after the command name's parenthesis),
// the main thread's first.
std::vector<int> ThreadNiceValues(pid_t pid) {
  const std::string tasks = "/proc/" + std::to_string(pid) + "/task/";
  auto nice_of = [&](const std::string& tid) {
    const std::string stat = ReadTextFile(tasks + tid + "/stat");
    std::istringstream fields(stat.substr(stat.rfind(')') + 1));
    std::string field = "gone";
    for (int i = 3; i <= 19; ++i) fields >> field;
    return field;
  };
  std::vector<int> nice{std::stoi(nice_of(std::to_string(pid)))};
  for (const auto& task : std::filesystem::directory_iterator(tasks)) {
    const std::string tid = task.path().filename().string();
    const std::string value = nice_of(tid);
    if (tid != std::to_string(pid) && value != "gone") nice.push_back(std::stoi(value));
  }
  return nice;
}

// The model our test sequences fit: the server refuses the others.
const std::string kSampleModelConfig = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/sample_model.yaml";

std::vector<std::string> ReplayArgs(const std::string& dir, bool restore,
                                    const std::string& checkpoint_period = "600") {
  std::vector<std::string> args{REPLAY_SERVER_PATH,
                                "--set", "transport.domain_id=" + std::to_string(domains::kReplayService),
                                "--set", "replay.table.min_size_to_sample=10",
                                "--set", "replay.table.samples_per_insert=1",
                                "--set", "replay.table.error_buffer=100000",
                                "--set", "replay.status_period_s=0.2",
                                "--set", "replay.checkpoint_dir=" + dir,
                                "--set", "replay.checkpoint_period_s=" + checkpoint_period,
                                "--set", "replay.log_dir=" + dir + "/log",
                                "--config", kSampleModelConfig};
  if (restore) args.push_back("--restore");
  return args;
}

// A replay server on its own domain, checkpointing into `dir`, fed `count`
// sequences by one dds_peer actor, and a reader of its status heartbeats.
struct FedReplayServer {
  FedReplayServer(const std::string& dir, int domain, const std::string& checkpoint_period, const char* seed,
                  int count, bool restore = false, const std::vector<std::string>& more_args = {})
      : replay(WithDomain(ReplayArgs(dir, restore, checkpoint_period), domain, more_args)),
        actor({DDS_PEER_PATH, "publish", "--domain", std::to_string(domain), "--kind", "sequence", "--seed", seed,
               "--count", std::to_string(count)}),
        participant(std::make_shared<DdsParticipant>(Transport(domain), "observer")),
        status(participant, topics::kStatus, &Kind<msg::ProcessStatus>::Validate) {}

  static std::vector<std::string> WithDomain(std::vector<std::string> args, int domain,
                                             const std::vector<std::string>& more_args) {
    args[2] = "transport.domain_id=" + std::to_string(domain);
    args.insert(args.end(), more_args.begin(), more_args.end());
    return args;
  }
  static TransportConfig Transport(int domain) {
    TransportConfig transport;
    transport.domain_id = domain;
    return transport;
  }

  ChildProcess replay;
  ChildProcess actor;
  std::shared_ptr<DdsParticipant> participant;
  TopicReader<msg::ProcessStatus> status;
};

class ReplayServiceTest : public TrackGymTest {};

TEST_F(ReplayServiceTest, ActorsFeedItLearnerSamplesItAndItCheckpointsOnSigterm) {
  TempDir dir;
  const int domain = domains::kReplayService;
  ChildProcess replay(ReplayArgs(dir.path(), false));
  std::vector<std::unique_ptr<ChildProcess>> actors;
  for (const char* seed : {"1", "2"}) {
    actors.push_back(std::make_unique<ChildProcess>(std::vector<std::string>{
        DDS_PEER_PATH, "publish", "--domain", std::to_string(domain), "--kind", "sequence", "--seed", seed,
        "--count", "40"}));
  }
  actors.push_back(std::make_unique<ChildProcess>(std::vector<std::string>{
      DDS_PEER_PATH, "publish-malformed", "--domain", std::to_string(domain), "--seed", "5"}));

  TransportConfig transport;
  transport.domain_id = domain;
  auto participant = std::make_shared<DdsParticipant>(transport, "learner-like");
  TopicReader<msg::ProcessStatus> status(participant, topics::kStatus, &Kind<msg::ProcessStatus>::Validate);
  msg::ProcessStatus last;
  ASSERT_TRUE(AwaitStatus(status, [](const auto& s) { return Counter(s, "inserts") == 85; }, 60s, &last))
      << "inserts " << Counter(last, "inserts");
  EXPECT_EQ(Counter(last, "rejected_sequences"), 4);
  EXPECT_EQ(Counter(last, "rejected: NaN or infinite reward"), 1);
  // The server re-executed itself to back its heap with huge pages.
  std::string environ = ReadTextFile("/proc/" + std::to_string(replay.pid()) + "/environ");
  std::replace(environ.begin(), environ.end(), '\0', '\n');
  EXPECT_NE(environ.find("glibc.malloc.hugetlb=1"), std::string::npos) << environ;
  for (auto& a : actors) EXPECT_EQ(a->Wait(30s), 0);

  // Sample three batches on credit, then send their priorities back.
  TopicWriter<msg::SampleRequest> requests(participant, topics::kSampleRequests);
  TopicReader<msg::SampleBatch> batches(participant, topics::kSampleBatches, &Kind<msg::SampleBatch>::Validate);
  TopicWriter<msg::PriorityUpdate> priorities(participant, topics::kPriorityUpdates);
  ASSERT_TRUE(requests.WaitForReaders(1, 30s).ok());
  ASSERT_TRUE(batches.WaitForWriters(1, 30s).ok());
  msg::SampleRequest request = MakeSampleRequest(3, 1);
  request.learner_id("learner-like");
  request.batch_size(8);
  request.credits(3);
  ASSERT_TRUE(requests.Write(request).ok());
  msg::PriorityUpdate update = MakePriorityUpdate(3, 1, 0);
  std::set<uint32_t> actors_seen;
  for (int i = 0; i < 3; ++i) {
    msg::SampleBatch batch;
    ASSERT_TRUE(batches.Take(30s, &batch).ok()) << "batch " << i;
    EXPECT_EQ(batch.learner_id(), "learner-like");
    EXPECT_EQ(batch.table_size(), 85u);
    ASSERT_EQ(batch.keys().size(), 8u);
    for (size_t k = 0; k < batch.keys().size(); ++k) {
      actors_seen.insert(batch.sequences()[k].actor_id());
      update.keys().push_back(batch.keys()[k]);
      update.priorities().push_back(0.5 + k);
    }
  }
  EXPECT_EQ(batches.counters().rejected, 0u);
  for (uint32_t a : actors_seen) EXPECT_TRUE(a == 1 || a == 2 || a == 5) << a;
  ASSERT_TRUE(priorities.Write(update).ok());
  ASSERT_TRUE(AwaitStatus(status, [](const auto& s) { return Counter(s, "priority_updates") >= 24; }, 30s, &last));
  EXPECT_EQ(Counter(last, "batches_sent"), 3);

  replay.Signal(SIGTERM);
  ASSERT_EQ(replay.Wait(30s), 0) << "clean stop with a final checkpoint";
  const std::string checkpoint = replay::LatestCheckpoint(dir.path());
  ASSERT_FALSE(checkpoint.empty());
  replay::Table restored(replay::TableConfig{});
  ASSERT_TRUE(restored.Restore(checkpoint).ok());
  EXPECT_EQ(restored.stats().items, 85u);
  replay::LogReadReport log;
  ASSERT_TRUE(replay::ReadExperienceLog(dir.path() + "/log", [](msg::Sequence&&) { return true; }, &log).ok());
  EXPECT_EQ(log.records, 85u) << "every valid sequence logged";

  // A restarted server with --restore serves the same table.
  ChildProcess again(ReplayArgs(dir.path(), true));
  ASSERT_TRUE(AwaitStatus(status, [](const auto& s) { return Counter(s, "items") == 85; }, 60s, &last));
  again.Signal(SIGINT);
  EXPECT_EQ(again.Wait(30s), 0);
}

TEST_F(ReplayServiceTest, Kill9LosesNothingBeforeTheLastCheckpoint) {
  // Fast DDS reports the killed process's shared-memory ports as unhealthy.
  ExpectLogContaining("[RTPS_TRANSPORT_SHM]");
  TempDir dir;
  const int domain = domains::kReplayKill;
  FedReplayServer server(dir.path(), domain, "0.3", "1", 20);
  ChildProcess& replay = server.replay;
  ChildProcess& actor = server.actor;
  auto& status = server.status;
  msg::ProcessStatus last;
  ASSERT_TRUE(AwaitStatus(status, [](const auto& s) { return Counter(s, "inserts") == 20; }, 60s, &last));
  const double checkpoints_then = Counter(last, "checkpoints");
  // A checkpoint written after all 20 arrived.
  ASSERT_TRUE(AwaitStatus(status, [&](const auto& s) { return Counter(s, "checkpoints") > checkpoints_then; },
                          30s, &last));
  // Periodic checkpoints yield the CPU to everything else; nothing else does.
  const std::vector<int> nice = ThreadNiceValues(replay.pid());
  const int process = nice.front();
  const int checkpoints = std::min(process + replay::ReplayService::kCheckpointNiceIncrement, 19);
  EXPECT_EQ(std::count(nice.begin(), nice.end(), checkpoints), 1) << "server at nice " << process;
  EXPECT_EQ(std::count(nice.begin(), nice.end(), process), static_cast<long>(nice.size()) - 1);
  replay.Signal(SIGKILL);
  ASSERT_EQ(replay.Wait(10s), 128 + SIGKILL);
  // The killed process could not remove its shared memory: clean its
  // segments at once (tests beside this one check /dev/shm), and the port
  // files of this test's own domain (7400 + 250·d) once the actor is done.
  EXPECT_EQ(std::system("fastdds shm clean > /dev/null 2>&1"), 0);
  EXPECT_EQ(actor.Wait(30s), 0);
  replay::Table restored(replay::TableConfig{});
  ASSERT_TRUE(restored.Restore(replay::LatestCheckpoint(dir.path())).ok());
  EXPECT_EQ(restored.stats().items, 20u);
  for (int port = 7400 + 250 * domain; port < 7400 + 250 * (domain + 1); ++port) {
    std::error_code ec;
    std::filesystem::remove("/dev/shm/fastrtps_port" + std::to_string(port), ec);
    std::filesystem::remove("/dev/shm/sem.fastrtps_port" + std::to_string(port) + "_mutex", ec);
  }
}

// With the experience log, a kill -9 loses nothing inserted: a restore
// takes the newest checkpoint and replays what was logged after it.
TEST_F(ReplayServiceTest, ARestoreReplaysTheExperienceLoggedAfterTheCheckpoint) {
  ExpectLogContaining("[RTPS_TRANSPORT_SHM]");  // the killed server's ports
  TempDir dir;
  const int domain = domains::kLogTail;
  const std::vector<std::string> prune{"--set", "replay.log_prune=true"};
  msg::ProcessStatus last;
  {
    // 20 sequences, then a clean stop: a checkpoint that holds all of them.
    FedReplayServer first(dir.path(), domain, "600", "1", 20, false, prune);
    ASSERT_TRUE(AwaitStatus(first.status, [](const auto& s) { return Counter(s, "inserts") == 20; }, 60s, &last));
    EXPECT_EQ(first.actor.Wait(30s), 0);
    first.replay.Signal(SIGTERM);
    ASSERT_EQ(first.replay.Wait(30s), 0);
  }
  const std::string checkpoint = replay::LatestCheckpoint(dir.path());
  const auto log_from = replay::LogFrom(checkpoint);
  ASSERT_TRUE(log_from.has_value());
  for (const auto& segment : replay::LogSegments(dir.path() + "/log")) {
    EXPECT_GE(replay::SegmentNumber(segment), *log_from) << segment << ": held by the checkpoint, pruned";
  }
  {
    // Restored, 15 more, then SIGKILL long before the next checkpoint.
    FedReplayServer second(dir.path(), domain, "600", "2", 15, true, prune);
    ASSERT_TRUE(AwaitStatus(second.status, [](const auto& s) { return Counter(s, "items") == 35; }, 60s, &last));
    EXPECT_EQ(second.actor.Wait(30s), 0);
    second.replay.Signal(SIGKILL);
    ASSERT_EQ(second.replay.Wait(10s), 128 + SIGKILL);
    EXPECT_EQ(std::system("fastdds shm clean > /dev/null 2>&1"), 0);
  }
  EXPECT_EQ(replay::LatestCheckpoint(dir.path()), checkpoint) << "no checkpoint after the 15";
  ChildProcess third(FedReplayServer::WithDomain(ReplayArgs(dir.path(), true), domain, prune));
  TransportConfig transport;
  transport.domain_id = domain;
  auto participant = std::make_shared<DdsParticipant>(transport, "observer");
  TopicReader<msg::ProcessStatus> status(participant, topics::kStatus, &Kind<msg::ProcessStatus>::Validate);
  ASSERT_TRUE(AwaitStatus(status, [](const auto& s) { return Counter(s, "items") >= 0; }, 60s, &last));
  EXPECT_EQ(Counter(last, "items"), 35) << "20 from the checkpoint, 15 from the log";
  third.Signal(SIGINT);
  EXPECT_EQ(third.Wait(30s), 0);
  for (int port = 7400 + 250 * domain; port < 7400 + 250 * (domain + 1); ++port) {
    std::error_code ec;
    std::filesystem::remove("/dev/shm/fastrtps_port" + std::to_string(port), ec);
    std::filesystem::remove("/dev/shm/sem.fastrtps_port" + std::to_string(port) + "_mutex", ec);
  }
}

// A launcher that dies makes PR_SET_PDEATHSIG send its children one SIGTERM
// per launcher thread, within a millisecond; a user may press Ctrl-C twice.
// Either way the stop is one orderly stop with its final checkpoint.
TEST_F(ReplayServiceTest, ABurstOfSignalsIsOneOrderlyStopWithAFinalCheckpoint) {
  TempDir dir;
  FedReplayServer server(dir.path(), domains::kSignalBurst, "600", "4", 12);
  ChildProcess& replay = server.replay;
  ChildProcess& actor = server.actor;
  auto& status = server.status;
  msg::ProcessStatus last;
  ASSERT_TRUE(AwaitStatus(status, [](const auto& s) { return Counter(s, "inserts") == 12; }, 60s, &last));
  EXPECT_EQ(actor.Wait(30s), 0);
  for (int i = 0; i < 5; ++i) replay.Signal(i % 2 ? SIGINT : SIGTERM);
  ASSERT_EQ(replay.Wait(60s), 0) << "not an exit at the second signal";
  replay::Table restored(replay::TableConfig{});
  ASSERT_TRUE(restored.Restore(replay::LatestCheckpoint(dir.path())).ok());
  EXPECT_EQ(restored.stats().items, 12u) << "the final checkpoint holds everything inserted";
}

TEST_F(ReplayServiceTest, PlayRepublishesALoggedStreamBitExact) {
  TempDir dir;
  {
    replay::ExperienceLogWriter log(dir.path() + "/log", 50000);
    for (int i = 0; i < 30; ++i) ASSERT_TRUE(log.Append(MakeSequence(4, i * 10)).ok());
  }
  const int domain = domains::kPlay;
  TransportConfig transport;
  transport.domain_id = domain;
  auto participant = std::make_shared<DdsParticipant>(transport, "listener");
  TopicReader<msg::Sequence> reader(participant, topics::kExperience, &Kind<msg::Sequence>::Validate);
  ChildProcess play({PLAY_PATH, "--log", dir.path() + "/log", "--rate", "300", "--set",
                     "transport.domain_id=" + std::to_string(domain)});
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 30; ++i) {
    msg::Sequence s;
    ASSERT_TRUE(reader.Take(30s, &s).ok()) << i;
    EXPECT_EQ(SerializeToBytes(s), SerializeToBytes(MakeSequence(4, i * 10)));
  }
  EXPECT_GE(std::chrono::steady_clock::now() - start, 90ms) << "30 at 300/s take ~0.1 s";
  EXPECT_EQ(play.Wait(30s), 0);
}

// Ctrl-C on a long trackgym-play: it stops at the next sequence instead of
// playing the rest of the log first.
TEST_F(ReplayServiceTest, APlayerStoppedMidStreamReturnsAtOnceHavingSentAPrefixInOrder) {
  TempDir dir;
  {
    replay::ExperienceLogWriter log(dir.path() + "/log", 50000);
    for (int i = 0; i < 200; ++i) ASSERT_TRUE(log.Append(MakeSequence(4, i)).ok());
  }
  TransportConfig transport;
  transport.domain_id = domains::kPlayStop;
  auto participant = std::make_shared<DdsParticipant>(transport, "player");
  TopicReader<msg::Sequence> reader(participant, topics::kExperience, &Kind<msg::Sequence>::Validate);
  replay::PlayOptions options;
  options.log_dir = dir.path() + "/log";
  options.rate = 50;
  replay::ExperienceLogPlayer player(participant, options);
  replay::PlayReport report;
  Status played = Status::Internal("Play did not return");
  std::thread playing([&] { played = player.Play(&report); });
  struct StopAndJoin {
    replay::ExperienceLogPlayer& player;
    std::thread& thread;
    ~StopAndJoin() {
      player.Stop();
      if (thread.joinable()) thread.join();
    }
  } stop_on_failure{player, playing};
  for (int i = 0; i < 5; ++i) {
    msg::Sequence s;
    ASSERT_TRUE(reader.Take(30s, &s).ok()) << i;
    EXPECT_EQ(SerializeToBytes(s), SerializeToBytes(MakeSequence(4, i)));
  }
  const auto stopped_at = std::chrono::steady_clock::now();
  player.Stop();
  playing.join();
  EXPECT_LT(std::chrono::steady_clock::now() - stopped_at, 1s) << "the rest of the log (4 s at 50/s) was not waited for";
  EXPECT_TRUE(played.ok()) << played.ToString();
  EXPECT_GE(report.sent, 5u);
  EXPECT_LT(report.sent, 50u) << "stopped, not played to the end";
}

}  // namespace
}  // namespace trackgym::testing
