// The experience stream's flow control over real Fast DDS, in one process:
// an ExperiencePublisher (an actor's side) keeps at most its window of
// sequences unacknowledged by an ExperienceAcknowledger (the replay
// server's side), forgets them when a new server appears, and waits for
// nothing when no server acknowledges.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>

#include "log_guard.h"
#include "sample_messages.h"
#include "test_domains.h"
#include "trackgym/common/experience_acknowledger.h"
#include "trackgym/common/experience_publisher.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/poll_until.h"

namespace trackgym::testing {
namespace {

using namespace std::chrono_literals;

std::shared_ptr<DdsParticipant> Participant(int domain, const std::string& name) {
  TransportConfig config;
  config.domain_id = domain;
  config.shared_memory = false;
  return std::make_shared<DdsParticipant>(config, name);
}

// What the replay server does with experience, minus the table.
struct Server {
  explicit Server(int domain)
      : participant(Participant(domain, "server")),
        reader(participant, topics::kExperience, [](const msg::Sequence& s) { return ValidateSequence(s); }, 64),
        acknowledger(std::make_unique<ExperienceAcknowledger>(participant)) {}
  // Takes the next sequence; acknowledges it when `acknowledge`.
  msg::Sequence Take(bool acknowledge) {
    msg::Sequence s;
    EXPECT_TRUE(reader.Take(10s, &s).ok());
    if (acknowledge) {
      EXPECT_TRUE(acknowledger->Acknowledge(s.actor_id(), s.episode_id(), s.sequence_index()).ok());
    }
    return s;
  }
  std::shared_ptr<DdsParticipant> participant;
  TopicReader<msg::Sequence> reader;
  std::unique_ptr<ExperienceAcknowledger> acknowledger;
};

class ExperiencePublisherTest : public TrackGymTest {};

TEST_F(ExperiencePublisherTest, AtMostTheWindowIsInFlightUntilTheServerAcknowledges) {
  Server server(domains::kFlowWindow);
  ExperiencePublisher publisher(Participant(domains::kFlowWindow, "actor"), 4);
  ASSERT_TRUE(publisher.WaitForAcknowledgingReader(30s).ok());
  for (uint64_t i = 0; i < 4; ++i) ASSERT_TRUE(publisher.Publish(MakeSequence(1, i), 5s).ok()) << i;
  EXPECT_EQ(publisher.in_flight(), 4u);
  const Status full = publisher.Publish(MakeSequence(1, 4), 300ms);
  EXPECT_EQ(full.code(), StatusCode::kTimeout) << full.ToString();

  // The server takes all four but acknowledges only the second: it and the
  // first leave the window.
  server.Take(false);
  const msg::Sequence second = server.Take(true);
  EXPECT_EQ(second.sequence_index(), MakeSequence(1, 1).sequence_index());
  server.Take(false);
  server.Take(false);
  ASSERT_TRUE(publisher.Publish(MakeSequence(1, 4), 5s).ok());
  EXPECT_EQ(publisher.in_flight(), 3u);
  EXPECT_EQ(publisher.WaitForAcknowledgments(300ms).code(), StatusCode::kTimeout);

  // Acknowledging the newest empties the window.
  EXPECT_EQ(server.Take(true).episode_id(), MakeSequence(1, 4).episode_id());
  EXPECT_TRUE(publisher.WaitForAcknowledgments(5s).ok());
  EXPECT_EQ(publisher.in_flight(), 0u);
}

TEST_F(ExperiencePublisherTest, ANewServerProcessReleasesWhatWasInFlightToThePreviousOne) {
  Server server(domains::kFlowNewServer);
  ExperiencePublisher publisher(Participant(domains::kFlowNewServer, "actor"), 2);
  ASSERT_TRUE(publisher.WaitForAcknowledgingReader(30s).ok());
  ASSERT_TRUE(publisher.Publish(MakeSequence(2, 0), 5s).ok());
  ASSERT_TRUE(publisher.Publish(MakeSequence(2, 1), 5s).ok());
  EXPECT_EQ(publisher.Publish(MakeSequence(2, 2), 300ms).code(), StatusCode::kTimeout);
  // A restarted server, while the previous one's writer is still matched:
  // only its new incarnation can release the window.
  ExperienceAcknowledger restarted(server.participant);
  EXPECT_NE(restarted.incarnation(), server.acknowledger->incarnation());
  ASSERT_TRUE(publisher.Publish(MakeSequence(2, 2), 10s).ok());
  EXPECT_EQ(publisher.in_flight(), 1u);
}

TEST_F(ExperiencePublisherTest, WithoutAnAcknowledgingServerNothingIsWaitedForAndNothingHeld) {
  auto participant = Participant(domains::kFlowNoServer, "reader");
  TopicReader<msg::Sequence> bare(participant, topics::kExperience,
                                  [](const msg::Sequence& s) { return ValidateSequence(s); }, 64);
  ExperiencePublisher publisher(Participant(domains::kFlowNoServer, "actor"), 2);
  ASSERT_TRUE(publisher.WaitForReaders(1, 30s).ok());
  for (uint64_t i = 0; i < 20; ++i) ASSERT_TRUE(publisher.Publish(MakeSequence(3, i), 100ms).ok()) << i;
  EXPECT_LE(publisher.in_flight(), 1u);
  EXPECT_TRUE(publisher.WaitForAcknowledgments(10s).ok()) << "the bare reader receives all; nothing else to wait for";
  for (uint64_t i = 0; i < 20; ++i) {
    msg::Sequence s;
    ASSERT_TRUE(bare.Take(10s, &s).ok()) << "a history of 32 keeps all 20 for a matched reader: " << i;
  }
}

TEST_F(ExperiencePublisherTest, AWindowTheWriterHistoryCannotHoldIsRefused) {
  auto participant = Participant(domains::kFlowNoServer, "actor");
  EXPECT_THROW(ExperiencePublisher(participant, 32), std::runtime_error);
  EXPECT_THROW(ExperiencePublisher(participant, 0), std::runtime_error);
}

}  // namespace
}  // namespace trackgym::testing
