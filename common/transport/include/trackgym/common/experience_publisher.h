#pragma once
// ExperiencePublisher: an actor's experience stream, flow-controlled by the
// replay server's acknowledgements (like Reverb's max_in_flight_items).
//
// The experience writer is KEEP_LAST, so that no reader — a foreign one that
// never takes, or a stuck process — can block it. Loss-freedom towards the
// replay server comes from here instead: at most `max_in_flight` sequences
// are written and not yet acknowledged (ExperienceAcks, which the server
// publishes after each insert), fewer than the writer's history keeps, so no
// sequence leaves the history before the server has it. While the server's
// rate limiter holds inserts back, acknowledgements pause and Publish()
// waits: the back-pressure of a KEEP_ALL stream, now from the server alone.
//
// With no replay server (no acknowledging writer matched) nothing is waited
// for or held, as DDS keeps nothing for readers that do not exist.
// Acknowledgements of a new server process (another incarnation) release
// what was in flight to the previous one; an acknowledgement releases every
// sequence written before the one it names (one writer's samples arrive in
// order), so a sequence lost to a reader that matched late holds no room
// for long.
//
// One thread calls every method.

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>

#include "trackgym/common/dds_participant.h"
#include "trackgym/common/status.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"

namespace trackgym {

class ExperiencePublisher {
 public:
  static constexpr size_t kDefaultMaxInFlight = 8;

  // Throws std::runtime_error when DDS refuses the writer or the reader, or
  // when the writer's history (experience_writer profile) keeps no more than
  // `max_in_flight` samples.
  explicit ExperiencePublisher(std::shared_ptr<DdsParticipant> participant,
                               size_t max_in_flight = kDefaultMaxInFlight);

  // Writes `sequence` once fewer than max_in_flight are unacknowledged.
  // kTimeout when there was no room by `timeout` (nothing written),
  // kInternal when DDS fails.
  Status Publish(const msg::Sequence& sequence, std::chrono::milliseconds timeout);

  // Blocks until every sequence in flight is acknowledged by the replay
  // server and every matched reader has received what was written (kOk), or
  // `timeout` (kTimeout; always beside a reader that stopped acknowledging).
  // Before exiting: samples a reader has not received die with the process.
  Status WaitForAcknowledgments(std::chrono::milliseconds timeout);

  size_t in_flight() const { return in_flight_.size(); }
  Status WaitForReaders(size_t count, std::chrono::milliseconds timeout) const {
    return writer_.WaitForReaders(count, timeout);
  }
  // Blocks until an experience reader and an acknowledging replay server
  // (ExperienceAcknowledger) matched (kOk) or `timeout` (kTimeout).
  Status WaitForAcknowledgingReader(std::chrono::milliseconds timeout) const;

 private:
  struct InFlight {
    uint32_t actor_id;
    uint64_t episode_id;
    uint32_t sequence_index;
    uint64_t server_incarnation;  // the newest server heard of when written (0: none yet)
  };

  // Takes acknowledgements (waiting up to `wait` for the first) and forgets
  // what they cover.
  void TakeAcknowledgments(std::chrono::milliseconds wait);
  void Apply(const msg::ExperienceAcks& acks);
  // True when room was made (or nothing can acknowledge); false at the deadline.
  bool WaitUntil(std::chrono::steady_clock::time_point deadline, size_t most_in_flight);

  TopicWriter<msg::Sequence> writer_;
  TopicReader<msg::ExperienceAcks> acks_;
  size_t max_in_flight_;
  std::deque<InFlight> in_flight_;  // oldest first, in writing order
  uint64_t server_incarnation_ = 0;
};

}  // namespace trackgym
