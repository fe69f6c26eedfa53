#pragma once
// DdsActorLink: ActorLink over Fast DDS, the cluster's topics (topics.h) with
// their QoS profiles; experience goes through ExperiencePublisher (flow
// control by the replay server's acknowledgements). Construction throws
// std::runtime_error when DDS refuses; the entities are deleted with the link.

#include <memory>

#include "trackgym/actor/actor_link.h"
#include "trackgym/common/dds_participant.h"
#include "trackgym/common/experience_publisher.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"

namespace trackgym::actor {

class DdsActorLink : public ActorLink {
 public:
  explicit DdsActorLink(std::shared_ptr<DdsParticipant> participant);

  bool ReplayServerFound(std::chrono::milliseconds timeout) override;
  Status PublishSequence(const msg::Sequence& sequence, std::chrono::milliseconds timeout) override;
  Status WaitForAcknowledgments(std::chrono::milliseconds timeout) override;
  Status TakeWeights(std::chrono::milliseconds timeout, msg::Weights* weights) override;
  bool TakeCurriculum(msg::Curriculum* curriculum) override;
  Status PublishEpisodeResult(const msg::EpisodeResult& result) override;
  void PublishStatus(const msg::ProcessStatus& status) override;
  uint64_t rejected_samples() const override {
    return weights_.counters().rejected + curriculum_.counters().rejected;
  }

 private:
  std::shared_ptr<DdsParticipant> participant_;
  ExperiencePublisher experience_;
  TopicWriter<msg::EpisodeResult> results_;
  TopicWriter<msg::ProcessStatus> status_;
  TopicReader<msg::Weights> weights_;
  TopicReader<msg::Curriculum> curriculum_;
};

}  // namespace trackgym::actor
