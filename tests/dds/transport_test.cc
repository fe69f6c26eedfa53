// Multi-process tests of the DDS transport layer: real Fast DDS, real
// processes (dds_peer), no mocks.

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "child_process.h"
#include "log_guard.h"
#include "message_kinds.h"
#include "shm_check.h"
#include "test_domains.h"
#include "trackgym/common/experience_acknowledger.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"

namespace trackgym::testing {
namespace {

using namespace std::chrono_literals;

std::vector<std::string> PeerArgs(const std::string& mode, int domain,
                                  std::vector<std::string> extra) {
  std::vector<std::string> args{DDS_PEER_PATH, mode, "--domain", std::to_string(domain)};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::shared_ptr<DdsParticipant> Participant(int domain, const std::string& discovery = "") {
  TransportConfig config;
  config.domain_id = domain;
  config.discovery_server = discovery;
  return std::make_shared<DdsParticipant>(config, "transport_test");
}

// Resident memory of this process in bytes.
size_t ResidentBytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  }
  return 0;
}

// --- every message type crosses between two processes bit-exact ---

struct KindCase {
  std::string kind;
  int count;  // latest-value topics keep only the newest sample: send one
  int domain;
};

void PrintTo(const KindCase& c, std::ostream* os) { *os << c.kind; }

class MessageTypesTest : public TrackGymTest, public ::testing::WithParamInterface<KindCase> {};

template <typename Message>
void ExpectBitExact(const KindCase& c, int domain) {
  auto participant = Participant(domain);
  TopicReader<Message> reader(participant, Kind<Message>::topic, &Kind<Message>::Validate);
  ChildProcess peer(PeerArgs("publish", domain,
                             {"--kind", c.kind, "--seed", "7", "--count", std::to_string(c.count)}));
  PeerOptions options;
  options.kind = c.kind;
  options.seed = 7;
  for (int i = 0; i < c.count; ++i) {
    Message received;
    ASSERT_TRUE(reader.Take(30s, &received).ok()) << c.kind << " message " << i;
    EXPECT_EQ(SerializeToBytes(received), SerializeToBytes(Kind<Message>::Make(options, i)))
        << c.kind << " message " << i << " differs";
  }
  EXPECT_EQ(peer.Wait(30s), 0);
  EXPECT_EQ(reader.counters().rejected, 0u);
}

TEST_P(MessageTypesTest, ArrivesBitExactFromAnotherProcess) {
  DispatchKind(GetParam().kind, [&](auto prototype) {
    ExpectBitExact<decltype(prototype)>(GetParam(), GetParam().domain);
  });
}

INSTANTIATE_TEST_SUITE_P(AllKinds, MessageTypesTest,
                         ::testing::Values(
                             KindCase{"sequence", 20, domains::kMessageTypesBase + 0},
                             KindCase{"weights", 1, domains::kMessageTypesBase + 1},
                             KindCase{"sample_request", 16, domains::kMessageTypesBase + 2},
                             KindCase{"sample_batch", 5, domains::kMessageTypesBase + 3},
                             KindCase{"priority_update", 16, domains::kMessageTypesBase + 4},
                             KindCase{"episode_result", 20, domains::kMessageTypesBase + 5},
                             KindCase{"status", 1, domains::kMessageTypesBase + 6},
                             KindCase{"curriculum", 1, domains::kMessageTypesBase + 7}),
                         [](const auto& info) { return info.param.kind; });

// --- a late reader gets the latest 15 MB weights, complete ---

class TransportTest : public TrackGymTest {};

TEST_F(TransportTest, LateJoinerReceivesLargeWeightsComplete) {
  TempDir dir;
  const std::string ready = dir.path() + "/ready";
  const size_t floats = 15u << 18;  // 15 MiB of float32
  ChildProcess peer(PeerArgs("publish", domains::kLateJoinerWeights,
                             {"--kind", "weights", "--seed", "3", "--count", "1", "--floats",
                              std::to_string(floats), "--no-wait-reader", "--linger",
                              "--ready-file", ready}));
  ASSERT_TRUE(WaitForFile(ready, 30s)) << "publisher never published";

  auto participant = Participant(domains::kLateJoinerWeights);
  TopicReader<msg::Weights> reader(participant, topics::kWeights,
                                   [](const msg::Weights& w) { return ValidateWeights(w); });
  msg::Weights received;
  ASSERT_TRUE(reader.Take(60s, &received).ok());
  EXPECT_EQ(received.blob().size(), floats * 4);
  EXPECT_EQ(SerializeToBytes(received), SerializeToBytes(MakeWeights(3, 0, floats)));
  EXPECT_EQ(reader.counters().rejected, 0u);  // checksum verified by the validator

  peer.Signal(SIGTERM);
  EXPECT_EQ(peer.Wait(30s), 0) << "publisher did not stop cleanly on SIGTERM";
}

// --- a reader created where another process already publishes: a
// restarted replay server's situation (its participant discovers the
// cluster while it restores, then creates its readers into live traffic) ---

TEST_F(TransportTest, ReadersCreatedIntoLiveTrafficFromAnotherProcessReceiveAndDoNotCrash) {
  // Latest-value status samples: each new reader is sent the writer's last
  // sample as soon as it matches, besides the stream of new ones.
  ChildProcess peer(PeerArgs("publish", domains::kReaderIntoTraffic,
                             {"--kind", "status", "--seed", "5", "--count", "100000000", "--no-wait-reader",
                              "--period-ms", "0.5"}));
  // The peer's writer leaves our readers as it shuts down while its last
  // samples are still arriving; Fast DDS warns about those.
  ExpectLogContaining("Data received when NO readers are listening");
  auto participant = Participant(domains::kReaderIntoTraffic);
  std::this_thread::sleep_for(2s);  // the peer's writer discovered before the first reader exists
  // Kept alive: a deleted reader's late samples only make Fast DDS warn.
  std::vector<std::unique_ptr<TopicReader<msg::ProcessStatus>>> readers;
  for (int round = 0; round < 40; ++round) {
    readers.push_back(std::make_unique<TopicReader<msg::ProcessStatus>>(participant, topics::kStatus,
                                                                        &Kind<msg::ProcessStatus>::Validate));
    msg::ProcessStatus received;
    ASSERT_TRUE(readers.back()->Take(20s, &received).ok()) << "reader " << round;
    EXPECT_EQ(readers.back()->counters().rejected, 0u);
  }
  peer.Signal(SIGTERM);
  EXPECT_EQ(peer.Wait(30s), 0);
}

// --- 10,000 experience messages of ~60 KB, two writers, one reader that
// acknowledges as the replay server does (the writers' KEEP_LAST histories
// would otherwise replace what a slower reader has not received) ---

TEST_F(TransportTest, TenThousandExperienceMessagesNoneLostMemoryBounded) {
  constexpr int kPerWriter = 5000;
  // 4 steps + 3 history + 1 → 8 depth + 8 RGB frames of 25×75: 60,000 raw bytes.
  const std::vector<std::string> shape{"--steps", "4", "--height", "25", "--width", "75", "--raw"};
  auto participant = Participant(domains::kExperienceStream);
  TopicReader<msg::Sequence> reader(participant, topics::kExperience,
                                    [](const msg::Sequence& s) { return ValidateSequence(s); });
  ExperienceAcknowledger acknowledger(participant);
  const size_t baseline = ResidentBytes();

  std::vector<std::unique_ptr<ChildProcess>> writers;
  for (int seed : {1, 2}) {
    auto args = PeerArgs("publish", domains::kExperienceStream,
                         {"--kind", "sequence", "--seed", std::to_string(seed), "--count",
                          std::to_string(kPerWriter), "--timeout", "120"});
    args.insert(args.end(), shape.begin(), shape.end());
    writers.push_back(std::make_unique<ChildProcess>(args));
  }

  SequenceShape expected_shape;
  expected_shape.num_steps = 4;
  expected_shape.height = 25;
  expected_shape.width = 75;
  expected_shape.zstd = false;
  std::map<uint32_t, uint64_t> next_index;  // per writer (actor_id = seed)
  size_t peak = baseline;
  for (int i = 0; i < 2 * kPerWriter; ++i) {
    msg::Sequence s;
    ASSERT_TRUE(reader.Take(60s, &s).ok()) << "only " << i << " messages arrived";
    ASSERT_TRUE(acknowledger.Acknowledge(s.actor_id(), s.episode_id(), s.sequence_index()).ok());
    const uint64_t index = s.episode_id() * 10 + s.sequence_index();
    ASSERT_EQ(index, next_index[s.actor_id()]++) << "lost or reordered from writer " << s.actor_id();
    if (i % 97 == 0) {  // spot-check content; sizes and order are checked for all
      ASSERT_EQ(SerializeToBytes(s), SerializeToBytes(MakeSequence(s.actor_id(), index, expected_shape)));
    }
    if (i == 0) {
      EXPECT_GE(SerializeToBytes(s).size(), 60000u);
    }
    peak = std::max(peak, ResidentBytes());
  }
  for (auto& w : writers) EXPECT_EQ(w->Wait(60s), 0);
  EXPECT_EQ(reader.counters().accepted, 2u * kPerWriter);
  // 600 MB went through; the reader holds at most its DDS history and queue.
  EXPECT_LT(peak - baseline, size_t{150} << 20) << "reader memory grew by " << ((peak - baseline) >> 20)
                                               << " MB";
}

// --- malformed samples are rejected, counted, and the reader carries on ---

TEST_F(TransportTest, MalformedSamplesAreCountedAndDropped) {
  ExpectLogContaining("dropped invalid sample");
  auto participant = Participant(domains::kMalformed);
  TopicReader<msg::Sequence> reader(participant, topics::kExperience,
                                    [](const msg::Sequence& s) { return ValidateSequence(s); });
  ChildProcess peer(PeerArgs("publish-malformed", domains::kMalformed, {"--seed", "5"}));
  for (uint64_t index : {0, 2, 4, 6, 8}) {
    msg::Sequence s;
    ASSERT_TRUE(reader.Take(30s, &s).ok()) << "valid sample " << index << " missing";
    EXPECT_EQ(SerializeToBytes(s), SerializeToBytes(MakeSequence(5, index)));
  }
  EXPECT_EQ(peer.Wait(30s), 0);
  const ReaderCounters counters = reader.counters();
  EXPECT_EQ(counters.accepted, 5u);
  EXPECT_EQ(counters.rejected, 4u);
  EXPECT_EQ(counters.rejected_by_reason.at("frame raw_size does not match shape"), 1u);
  EXPECT_EQ(counters.rejected_by_reason.at("wrong rewards length"), 1u);
  EXPECT_EQ(counters.rejected_by_reason.at("NaN or infinite reward"), 1u);
  EXPECT_EQ(counters.rejected_by_reason.at("bad schema version"), 1u);
}

// --- processes stop on SIGTERM / SIGINT and leave no shared memory behind ---

std::vector<std::string> ReadLines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST_F(TransportTest, CleanShutdownLeavesNoSharedMemorySegments) {
  TempDir dir;
  const std::string ready = dir.path() + "/receiver_ready";
  ChildProcess receiver(PeerArgs("receive", domains::kCleanShutdown,
                                 {"--kind", "sequence", "--count", "3", "--ready-file", ready,
                                  "--shm-report", dir.path() + "/receiver_shm"}));
  ASSERT_TRUE(WaitForFile(ready, 30s));
  ChildProcess publisher(PeerArgs("publish", domains::kCleanShutdown,
                                  {"--kind", "sequence", "--count", "3", "--linger",
                                   "--ready-file", dir.path() + "/published", "--shm-report",
                                   dir.path() + "/publisher_shm"}));
  EXPECT_EQ(receiver.Wait(60s), 0);
  ASSERT_TRUE(WaitForFile(dir.path() + "/published", 30s));
  publisher.Signal(SIGINT);
  EXPECT_EQ(publisher.Wait(30s), 0) << "publisher did not stop cleanly on SIGINT";

  for (const auto& report : {"/receiver_shm", "/publisher_shm"}) {
    const auto files = ReadLines(dir.path() + report);
    EXPECT_FALSE(files.empty()) << report << ": shared memory transport was not used";
    for (const auto& file : files) {
      EXPECT_FALSE(std::filesystem::exists(file)) << file << " left behind";
    }
  }
}

// --- discovery through a Fast DDS discovery server ---

TEST_F(TransportTest, DiscoveryServerConnectsProcessesAndLeavesNoSharedMemory) {
  const std::string port = "21811";
  const auto shm_before = launcher::FastDdsShmFiles();
  // As `trackgym train --listen` runs it; the server's participant is on domain 0.
  ChildProcess server({DISCOVERY_SERVER_PATH, "-i", "0", "-l", "127.0.0.1", "-p", port, "-x",
                       std::string("discovery_server@") + DDS_PROFILES_PATH});
  std::this_thread::sleep_for(500ms);  // the server binds its port
  const std::string address = "127.0.0.1:" + port;
  auto participant = Participant(domains::kDiscoveryServer, address);
  TopicReader<msg::EpisodeResult> reader(participant, topics::kEpisodeResults,
                                         [](const auto& r) { return ValidateEpisodeResult(r); });
  ChildProcess peer(PeerArgs("publish", domains::kDiscoveryServer,
                             {"--kind", "episode_result", "--seed", "9", "--count", "5",
                              "--discovery", address}));
  for (uint64_t i = 0; i < 5; ++i) {
    msg::EpisodeResult r;
    ASSERT_TRUE(reader.Take(30s, &r).ok()) << "result " << i << " missing";
    EXPECT_EQ(SerializeToBytes(r), SerializeToBytes(MakeEpisodeResult(9, i)));
  }
  EXPECT_EQ(peer.Wait(30s), 0);
  server.Signal(SIGINT);
  EXPECT_EQ(server.Wait(10s), 0);
  EXPECT_EQ(LeftBehindPortFiles(shm_before, 0), std::vector<std::string>{});
}

}  // namespace
}  // namespace trackgym::testing
