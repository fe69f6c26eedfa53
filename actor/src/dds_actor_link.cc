#include "trackgym/actor/dds_actor_link.h"

#include "trackgym/common/message_validation.h"

namespace trackgym::actor {

using namespace std::chrono_literals;

DdsActorLink::DdsActorLink(std::shared_ptr<DdsParticipant> participant)
    : participant_(std::move(participant)),
      experience_(participant_),
      results_(participant_, topics::kEpisodeResults),
      status_(participant_, topics::kStatus),
      // Only the newest weights matter; two cover one arriving while the
      // other is taken.
      weights_(participant_, topics::kWeights, [](const msg::Weights& w) { return ValidateWeights(w); }, 2),
      curriculum_(participant_, topics::kCurriculum,
                  [](const msg::Curriculum& c) { return ValidateCurriculum(c); }, 4) {}

bool DdsActorLink::ReplayServerFound(std::chrono::milliseconds timeout) {
  return experience_.WaitForAcknowledgingReader(timeout).ok();
}

Status DdsActorLink::PublishSequence(const msg::Sequence& sequence, std::chrono::milliseconds timeout) {
  return experience_.Publish(sequence, timeout);
}

Status DdsActorLink::WaitForAcknowledgments(std::chrono::milliseconds timeout) {
  return experience_.WaitForAcknowledgments(timeout);
}

Status DdsActorLink::TakeWeights(std::chrono::milliseconds timeout, msg::Weights* weights) {
  return weights_.Take(timeout, weights);
}

bool DdsActorLink::TakeCurriculum(msg::Curriculum* curriculum) { return curriculum_.Take(0ms, curriculum).ok(); }

Status DdsActorLink::PublishEpisodeResult(const msg::EpisodeResult& result) { return results_.Write(result, 1000ms); }

void DdsActorLink::PublishStatus(const msg::ProcessStatus& status) { (void)status_.Write(status, 500ms); }

}  // namespace trackgym::actor
