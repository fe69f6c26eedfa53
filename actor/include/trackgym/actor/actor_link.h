#pragma once
// ActorLink: what an actor exchanges with the rest of a cluster — experience
// sequences out (replay server, flow-controlled by its acknowledgements),
// weights and the curriculum level in (learner), episode results and a
// status heartbeat out. ActorService talks only to this interface:
// DdsActorLink is the cluster's (Fast DDS), and a test can drive the service
// with an in-process one.
//
// Called from the service's thread only. Weights and curricula handed out
// are valid (message_validation.h): the link drops and counts the rest.

#include <trackgym/msg/Experience.h>
#include <trackgym/msg/Telemetry.h>
#include <trackgym/msg/Weights.h>

#include <chrono>
#include <cstdint>

#include "trackgym/common/status.h"

namespace trackgym::actor {

class ActorLink {
 public:
  virtual ~ActorLink() = default;

  // Whether a replay server that acknowledges experience is there; waits up
  // to `timeout`.
  virtual bool ReplayServerFound(std::chrono::milliseconds timeout) = 0;
  // Sends one sequence once the replay server's flow control has room:
  // kTimeout when it had none by `timeout` (nothing sent); any other error
  // is final.
  virtual Status PublishSequence(const msg::Sequence& sequence, std::chrono::milliseconds timeout) = 0;
  // Waits up to `timeout` until the replay server acknowledged everything sent.
  virtual Status WaitForAcknowledgments(std::chrono::milliseconds timeout) = 0;
  // Waits up to `timeout` for weights; not ok when none came.
  virtual Status TakeWeights(std::chrono::milliseconds timeout, msg::Weights* weights) = 0;
  // Never blocks; false when no curriculum message is waiting.
  virtual bool TakeCurriculum(msg::Curriculum* curriculum) = 0;
  virtual Status PublishEpisodeResult(const msg::EpisodeResult& result) = 0;
  virtual void PublishStatus(const msg::ProcessStatus& status) = 0;

  // Weights and curriculum samples dropped so far because they did not
  // decode or were invalid.
  virtual uint64_t rejected_samples() const = 0;
};

}  // namespace trackgym::actor
