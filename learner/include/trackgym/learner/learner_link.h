#pragma once
// LearnerLink: what the learner exchanges with the rest of a cluster — sample
// requests out and batches in (replay server), priorities back, weights and
// the curriculum out (actors), episode results in, a status heartbeat out.
// LearnerService talks only to this interface: DdsLearnerLink is the cluster's
// (Fast DDS), and a test can drive the service with an in-process one.
//
// Called from the service's thread only. Batches and episode results handed
// out are valid (message_validation.h): the link drops and counts the rest.

#include <trackgym/msg/Sampling.h>
#include <trackgym/msg/Telemetry.h>
#include <trackgym/msg/Weights.h>

#include <chrono>
#include <cstdint>

#include "trackgym/common/status.h"

namespace trackgym::learner {

class LearnerLink {
 public:
  virtual ~LearnerLink() = default;

  // Whether a replay server reads sample requests; waits up to `timeout`.
  virtual bool ReplayServerFound(std::chrono::milliseconds timeout) = 0;
  virtual Status RequestBatches(const msg::SampleRequest& request) = 0;
  // Waits up to `timeout` for a batch; not ok when none came.
  virtual Status TakeBatch(std::chrono::milliseconds timeout, msg::SampleBatch* batch) = 0;
  virtual Status SendPriorities(const msg::PriorityUpdate& update) = 0;
  virtual Status PublishWeights(const msg::Weights& weights) = 0;
  // Never blocks; false when no result is waiting.
  virtual bool TakeEpisodeResult(msg::EpisodeResult* result) = 0;
  virtual Status PublishCurriculum(const msg::Curriculum& curriculum) = 0;
  virtual void PublishStatus(const msg::ProcessStatus& status) = 0;

  // Samples dropped so far because they did not decode or were invalid.
  virtual uint64_t rejected_batches() const = 0;
  virtual uint64_t rejected_results() const = 0;
};

}  // namespace trackgym::learner
