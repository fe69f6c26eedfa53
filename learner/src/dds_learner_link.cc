#include "trackgym/learner/dds_learner_link.h"

#include "trackgym/common/message_validation.h"

namespace trackgym::learner {

using namespace std::chrono_literals;

DdsLearnerLink::DdsLearnerLink(std::shared_ptr<DdsParticipant> participant, int prefetch_batches)
    : participant_(std::move(participant)),
      requests_(participant_, topics::kSampleRequests),
      batches_(participant_, topics::kSampleBatches,
               [](const msg::SampleBatch& b) { return ValidateSampleBatch(b); },
               static_cast<size_t>(prefetch_batches) + 2),
      priorities_(participant_, topics::kPriorityUpdates),
      weights_(participant_, topics::kWeights),
      results_(participant_, topics::kEpisodeResults,
               [](const msg::EpisodeResult& r) { return ValidateEpisodeResult(r); }, 1024),
      curriculum_(participant_, topics::kCurriculum),
      status_(participant_, topics::kStatus) {}

bool DdsLearnerLink::ReplayServerFound(std::chrono::milliseconds timeout) {
  return requests_.WaitForReaders(1, timeout).ok();
}

Status DdsLearnerLink::RequestBatches(const msg::SampleRequest& request) { return requests_.Write(request, 1000ms); }

Status DdsLearnerLink::TakeBatch(std::chrono::milliseconds timeout, msg::SampleBatch* batch) {
  return batches_.Take(timeout, batch);
}

Status DdsLearnerLink::SendPriorities(const msg::PriorityUpdate& update) { return priorities_.Write(update, 1000ms); }

Status DdsLearnerLink::PublishWeights(const msg::Weights& weights) { return weights_.Write(weights); }

bool DdsLearnerLink::TakeEpisodeResult(msg::EpisodeResult* result) { return results_.Take(0ms, result).ok(); }

Status DdsLearnerLink::PublishCurriculum(const msg::Curriculum& curriculum) { return curriculum_.Write(curriculum); }

void DdsLearnerLink::PublishStatus(const msg::ProcessStatus& status) { (void)status_.Write(status, 500ms); }

}  // namespace trackgym::learner
