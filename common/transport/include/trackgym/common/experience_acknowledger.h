#pragma once
// ExperienceAcknowledger: the replay server's half of the experience flow
// control (experience_publisher.h). Acknowledge() records the newest
// sequence inserted from an actor and publishes every actor's newest one,
// with this process's random incarnation; construction publishes an empty
// acknowledgement, so that actors forget what was in flight to a previous
// server. At most kMaxAcknowledgedActors actors are remembered; the one heard
// from least recently is forgotten first (its actor, if alive, then waits
// for its next acknowledgement instead).
//
// Publishing never blocks (a KEEP_LAST 1 writer). One thread calls
// Acknowledge(). Construction throws std::runtime_error when DDS refuses.

#include <cstdint>
#include <map>
#include <memory>

#include "trackgym/common/dds_participant.h"
#include "trackgym/common/topic_writer.h"

namespace trackgym {

class ExperienceAcknowledger {
 public:
  explicit ExperienceAcknowledger(std::shared_ptr<DdsParticipant> participant);

  // kOk, or the DDS write's failure (the acknowledgement goes with the next one).
  Status Acknowledge(uint32_t actor_id, uint64_t episode_id, uint32_t sequence_index);

  uint64_t incarnation() const { return incarnation_; }

 private:
  struct Newest {
    uint64_t episode_id;
    uint32_t sequence_index;
    uint64_t heard;  // acknowledgement count when last heard from
  };
  Status Publish();

  TopicWriter<msg::ExperienceAcks> writer_;
  const uint64_t incarnation_;
  std::map<uint32_t, Newest> newest_;  // by actor id
  uint64_t acknowledged_ = 0;
};

}  // namespace trackgym
