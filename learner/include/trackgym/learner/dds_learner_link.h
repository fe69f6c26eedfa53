#pragma once
// DdsLearnerLink: LearnerLink over Fast DDS, the cluster's topics (topics.h)
// with their QoS profiles. Construction throws std::runtime_error when DDS
// refuses; the entities are deleted with the link.

#include <memory>

#include "trackgym/common/dds_participant.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"
#include "trackgym/learner/learner_link.h"

namespace trackgym::learner {

class DdsLearnerLink : public LearnerLink {
 public:
  // `prefetch_batches`: credits the learner gives, so the batch queue holds them.
  DdsLearnerLink(std::shared_ptr<DdsParticipant> participant, int prefetch_batches);

  bool ReplayServerFound(std::chrono::milliseconds timeout) override;
  Status RequestBatches(const msg::SampleRequest& request) override;
  Status TakeBatch(std::chrono::milliseconds timeout, msg::SampleBatch* batch) override;
  Status SendPriorities(const msg::PriorityUpdate& update) override;
  Status PublishWeights(const msg::Weights& weights) override;
  bool TakeEpisodeResult(msg::EpisodeResult* result) override;
  Status PublishCurriculum(const msg::Curriculum& curriculum) override;
  void PublishStatus(const msg::ProcessStatus& status) override;
  uint64_t rejected_batches() const override { return batches_.counters().rejected; }
  uint64_t rejected_results() const override { return results_.counters().rejected; }

 private:
  std::shared_ptr<DdsParticipant> participant_;
  TopicWriter<msg::SampleRequest> requests_;
  TopicReader<msg::SampleBatch> batches_;
  TopicWriter<msg::PriorityUpdate> priorities_;
  TopicWriter<msg::Weights> weights_;
  TopicReader<msg::EpisodeResult> results_;
  TopicWriter<msg::Curriculum> curriculum_;
  TopicWriter<msg::ProcessStatus> status_;
};

}  // namespace trackgym::learner
