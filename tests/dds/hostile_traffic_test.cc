// Samples whose bytes do not decode, sent by a raw-CDR writer (our types'
// names, arbitrary bodies) the way a buggy or hostile participant of another
// DDS vendor would: nothing crashes or balloons, every drop is counted with
// its reason, and well-formed samples around them are handled normally.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstring>
#include <fstream>
#include <random>

#include "child_process.h"
#include "log_guard.h"
#include "message_kinds.h"
#include "raw_cdr.h"
#include "sample_messages.h"
#include "test_domains.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"

namespace trackgym::testing {
namespace {

using namespace std::chrono_literals;

// UDP only: participants of this process that use shared memory warn when
// one of them is deleted while the others still send to its port.
TransportConfig UdpOnly(int domain, const std::string& run_id = "") {
  TransportConfig transport;
  transport.domain_id = domain;
  transport.shared_memory = false;
  transport.run_id = run_id;
  return transport;
}

std::shared_ptr<DdsParticipant> Participant(int domain, const std::string& name) {
  return std::make_shared<DdsParticipant>(UdpOnly(domain), name);
}

template <typename Message>
RawSample<Message> Raw(const Message& message) {
  return {SerializeMessage(message)};
}

template <typename Message>
RawSample<Message> Truncated(const Message& message, size_t cut) {
  RawSample<Message> raw = Raw(message);
  raw.bytes.resize(raw.bytes.size() - cut);
  return raw;
}

// The reader's next messages are `expected`, in order.
void ExpectToTake(TopicReader<msg::EpisodeResult>& reader, std::initializer_list<msg::EpisodeResult> expected) {
  for (const msg::EpisodeResult& message : expected) {
    msg::EpisodeResult received;
    ASSERT_TRUE(reader.Take(30s, &received).ok());
    EXPECT_EQ(received, message);
  }
}

class HostileTrafficTest : public TrackGymTest {};

TEST_F(HostileTrafficTest, AnUndecodableSampleIsCountedByReasonAndTheReaderGoesOn) {
  ExpectLogContaining("dropped invalid sample");
  auto sender = Participant(domains::kUndecodable, "raw-writer");
  auto receiver = Participant(domains::kUndecodable, "reader");
  TopicReader<msg::EpisodeResult> reader(receiver, topics::kEpisodeResults, &Kind<msg::EpisodeResult>::Validate);
  TopicWriter<RawSample<msg::EpisodeResult>> raw(sender, topics::kEpisodeResults);
  ASSERT_TRUE(raw.WaitForReaders(1, 30s).ok());

  const msg::EpisodeResult first = MakeEpisodeResult(4, 1);
  const msg::EpisodeResult last = MakeEpisodeResult(4, 2);
  RawSample<msg::EpisodeResult> bad_boolean = Raw(first);
  bad_boolean.bytes[4 + 4 + 4 + 8 + 8 + 4] = 7;  // `success`, which the generated code throws on
  RawSample<msg::EpisodeResult> bad_encapsulation = Raw(first);
  bad_encapsulation.bytes[1] = 9;
  for (const RawSample<msg::EpisodeResult>& sample :
       {Raw(first), bad_boolean, Truncated(first, 4), RawSample<msg::EpisodeResult>{{0, 1, 0, 0}},
        bad_encapsulation, Raw(last)}) {
    ASSERT_TRUE(raw.Write(sample).ok());
  }
  ExpectToTake(reader, {first, last});
  const ReaderCounters counters = reader.counters();
  EXPECT_EQ(counters.accepted, 2u);
  EXPECT_EQ(counters.rejected, 4u);
  EXPECT_EQ(counters.rejected_by_reason.at("undecodable: success: boolean neither 0 nor 1"), 1u);
  EXPECT_EQ(counters.rejected_by_reason.at("undecodable: curriculum_level: ends early"), 1u);
  EXPECT_EQ(counters.rejected_by_reason.at("undecodable: schema_version: ends early"), 1u);
  EXPECT_EQ(counters.rejected_by_reason.at("undecodable: not a plain CDR encapsulation"), 1u);
}

// Samples that arrive while the reader's queue is full wait in the DDS
// history; one take then meets the undecodable ones and the good one after
// them together.
TEST_F(HostileTrafficTest, UndecodableSamplesTakenTogetherDoNotCostTheGoodOneAfterThem) {
  ExpectLogContaining("dropped invalid sample");
  auto sender = Participant(domains::kUndecodableTogether, "raw-writer");
  auto receiver = Participant(domains::kUndecodableTogether, "reader");
  TopicReader<msg::EpisodeResult> reader(receiver, topics::kEpisodeResults,
                                         &Kind<msg::EpisodeResult>::Validate, /*queue_capacity=*/1);
  TopicWriter<RawSample<msg::EpisodeResult>> raw(sender, topics::kEpisodeResults);
  ASSERT_TRUE(raw.WaitForReaders(1, 30s).ok());
  ASSERT_TRUE(reader.WaitForWriters(1, 30s).ok());

  const msg::EpisodeResult first = MakeEpisodeResult(4, 1);
  const msg::EpisodeResult last = MakeEpisodeResult(4, 2);
  ASSERT_TRUE(raw.Write(Raw(first)).ok());
  ASSERT_TRUE(raw.WaitForAcknowledgments(30s).ok());
  for (const RawSample<msg::EpisodeResult>& sample :
       {Truncated(first, 4), RawSample<msg::EpisodeResult>{{0, 1, 0, 0}}, Truncated(first, 8), Raw(last)}) {
    ASSERT_TRUE(raw.Write(sample).ok());
  }
  ASSERT_TRUE(raw.WaitForAcknowledgments(30s).ok());
  ExpectToTake(reader, {first, last});
  const ReaderCounters counters = reader.counters();
  EXPECT_EQ(counters.accepted, 2u);
  EXPECT_EQ(counters.rejected, 3u);
}

std::shared_ptr<DdsParticipant> RunParticipant(int domain, const std::string& run_id) {
  return std::make_shared<DdsParticipant>(UdpOnly(domain, run_id), "run-" + run_id);
}

TEST_F(HostileTrafficTest, TheTrafficOfAnotherRunOnTheSameDomainIsNeverSeen) {
  const int domain = domains::kTwoRuns;
  auto run_a = RunParticipant(domain, "run_a");
  auto run_b = RunParticipant(domain, "run_b");
  TopicReader<msg::EpisodeResult> reader_a(run_a, topics::kEpisodeResults, &Kind<msg::EpisodeResult>::Validate);
  TopicWriter<msg::EpisodeResult> writer_b(run_b, topics::kEpisodeResults);
  auto run_a_again = RunParticipant(domain, "run_a");
  TopicWriter<msg::EpisodeResult> writer_a(run_a_again, topics::kEpisodeResults);
  ASSERT_TRUE(writer_a.WaitForReaders(1, 30s).ok());
  EXPECT_EQ(writer_b.matched_readers(), 0u);
  ASSERT_TRUE(writer_b.Write(MakeEpisodeResult(2, 1)).ok());
  ASSERT_TRUE(writer_a.Write(MakeEpisodeResult(1, 1)).ok());
  msg::EpisodeResult received;
  ASSERT_TRUE(reader_a.Take(30s, &received).ok());
  EXPECT_EQ(received, MakeEpisodeResult(1, 1));
  EXPECT_EQ(reader_a.Take(1s, &received).code(), StatusCode::kTimeout);
  EXPECT_EQ(reader_a.matched_writers(), 1u);
}

size_t PeakResidentBytes(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoull(line.substr(6)) * 1024;
  }
  return 0;
}

double Counter(const msg::ProcessStatus& s, const std::string& name) {
  for (const auto& c : s.counters()) {
    if (c.name() == name) return c.value();
  }
  return -1;
}

double CountersStartingWith(const msg::ProcessStatus& s, const std::string& prefix) {
  double sum = 0;
  for (const auto& c : s.counters()) {
    if (c.name().rfind(prefix, 0) == 0) sum += c.value();
  }
  return sum;
}

// The newest replay heartbeat once `done` holds for it; false on timeout.
template <typename Done>
bool AwaitReplayStatus(TopicReader<msg::ProcessStatus>& reader, Done&& done, msg::ProcessStatus* last) {
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (reader.Take(500ms, last).ok() && last->role() == "replay" && done(*last)) return true;
  }
  return false;
}

// Offset of Sequence.depth_frames' length in the encoding of a sequence
// without LSTM state (tests/common/cdr_layout_test.cc explains it).
constexpr size_t kDepthFramesLengthOffset = 4 + 40 + 4 + 4;

// 8 MiB whose depth_frames length claims one Frame per remaining byte:
// fastcdr alone would allocate ~40 bytes (sizeof(Frame)) per payload byte.
RawSample<msg::Sequence> AmplifyingSequence() {
  msg::Sequence sequence = MakeSequence(9, 5);
  sequence.lstm_h().clear();
  sequence.lstm_c().clear();
  sequence.actions().assign(8 << 20, 1);
  RawSample<msg::Sequence> raw = Raw(sequence);
  const uint32_t rest = static_cast<uint32_t>(raw.bytes.size() - kDepthFramesLengthOffset - 4);
  std::memcpy(raw.bytes.data() + kDepthFramesLengthOffset, &rest, 4);
  return raw;
}

template <typename Message>
RawSample<Message> Garbage(size_t size, uint32_t seed) {
  std::mt19937 rng(seed);
  RawSample<Message> raw{std::vector<uint8_t>(size)};
  for (auto& b : raw.bytes) b = static_cast<uint8_t>(rng());
  raw.bytes[0] = 0;
  raw.bytes[1] = 1;  // a plain little-endian header, so the body is what is tried
  return raw;
}

TEST_F(HostileTrafficTest, TheReplayServerSurvivesUndecodableSamplesAndItsMemoryStaysBounded) {
  const int domain = domains::kUndecodableReplay;
  TempDir dir;
  ChildProcess replay({REPLAY_SERVER_PATH, "--config", std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/sample_model.yaml",
                       "--set", "transport.domain_id=" + std::to_string(domain), "--set", "replay.status_period_s=0.2",
                       "--set", "replay.checkpoint_dir=" + dir.path()});
  // The only participant of this process: shared memory, like actors use.
  TransportConfig transport;
  transport.domain_id = domain;
  auto participant = std::make_shared<DdsParticipant>(transport, "hostile");
  TopicReader<msg::ProcessStatus> status(participant, topics::kStatus, &Kind<msg::ProcessStatus>::Validate);
  TopicWriter<RawSample<msg::Sequence>> experience(participant, topics::kExperience);
  TopicWriter<RawSample<msg::SampleRequest>> requests(participant, topics::kSampleRequests);
  TopicWriter<RawSample<msg::PriorityUpdate>> priorities(participant, topics::kPriorityUpdates);
  for (const Status& matched : {experience.WaitForReaders(1, 60s), requests.WaitForReaders(1, 60s),
                                priorities.WaitForReaders(1, 60s)}) {
    ASSERT_TRUE(matched.ok()) << matched.ToString();
  }

  msg::ProcessStatus last;
  ASSERT_TRUE(experience.Write(Raw(MakeSequence(9, 1))).ok());
  ASSERT_TRUE(AwaitReplayStatus(status, [](const auto& s) { return Counter(s, "inserts") == 1; }, &last));
  const size_t peak_before = PeakResidentBytes(replay.pid());

  // Cut by more than the padding RTPS may add to a payload's last 4 bytes.
  for (const RawSample<msg::Sequence>& sample :
       {AmplifyingSequence(), Truncated(MakeSequence(9, 3), 6), Garbage<msg::Sequence>(1 << 20, 1)}) {
    ASSERT_TRUE(experience.Write(sample).ok());
  }
  SequenceShape other_model;
  other_model.height = 24;
  ASSERT_TRUE(experience.Write(Raw(MakeSequence(9, 6, other_model))).ok());  // decodes, but not for this run
  ASSERT_TRUE(requests.Write(Garbage<msg::SampleRequest>(64, 2)).ok());
  ASSERT_TRUE(priorities.Write(Garbage<msg::PriorityUpdate>(4096, 3)).ok());
  ASSERT_TRUE(experience.Write(Raw(MakeSequence(9, 4))).ok());

  ASSERT_TRUE(AwaitReplayStatus(
      status,
      [](const auto& s) {
        // A large sample may complete after a small one written later.
        return Counter(s, "inserts") == 2 && Counter(s, "rejected_sequences") == 4 &&
               Counter(s, "rejected_requests") == 1 && Counter(s, "rejected_priority_updates") == 1;
      },
      &last))
      << "inserts " << Counter(last, "inserts") << ", rejected sequences " << Counter(last, "rejected_sequences")
      << ", requests " << Counter(last, "rejected_requests");
  EXPECT_EQ(CountersStartingWith(last, "rejected: undecodable: "), 3);
  EXPECT_EQ(Counter(last, "rejected: frame size not the model's"), 1);
  EXPECT_EQ(Counter(last, "dropped_samples"), 6);
  const size_t growth = PeakResidentBytes(replay.pid()) - peak_before;
  // The samples themselves pass through the reader's history (~10 MiB).
  EXPECT_LT(growth, size_t{64} << 20) << "peak memory grew by " << (growth >> 20) << " MiB";

  EXPECT_FALSE(replay.Wait(0ms).has_value()) << "the replay server ended";
  replay.Signal(SIGTERM);
  EXPECT_EQ(replay.Wait(60s), 0);
}

}  // namespace
}  // namespace trackgym::testing
