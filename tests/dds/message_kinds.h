#pragma once
// Maps a message-kind name used on test command lines to its type, topic,
// deterministic generator and validator.

#include <string>

#include "sample_messages.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/topics.h"

namespace trackgym::testing {

struct PeerOptions {
  std::string kind = "sequence";
  uint64_t seed = 1;
  uint64_t count = 10;
  SequenceShape shape;
  size_t weights_floats = 1000;
};

template <typename Message>
struct Kind;

template <>
struct Kind<msg::Sequence> {
  static constexpr TopicSpec topic = topics::kExperience;
  static msg::Sequence Make(const PeerOptions& o, uint64_t i) { return MakeSequence(o.seed, i, o.shape); }
  static Status Validate(const msg::Sequence& m) { return ValidateSequence(m); }
};
template <>
struct Kind<msg::Weights> {
  static constexpr TopicSpec topic = topics::kWeights;
  static msg::Weights Make(const PeerOptions& o, uint64_t i) {
    return MakeWeights(o.seed, i, o.weights_floats);
  }
  static Status Validate(const msg::Weights& m) { return ValidateWeights(m); }
};
template <>
struct Kind<msg::SampleRequest> {
  static constexpr TopicSpec topic = topics::kSampleRequests;
  static msg::SampleRequest Make(const PeerOptions& o, uint64_t i) { return MakeSampleRequest(o.seed, i); }
  static Status Validate(const msg::SampleRequest& m) { return ValidateSampleRequest(m); }
};
template <>
struct Kind<msg::SampleBatch> {
  static constexpr TopicSpec topic = topics::kSampleBatches;
  static msg::SampleBatch Make(const PeerOptions& o, uint64_t i) { return MakeSampleBatch(o.seed, i); }
  static Status Validate(const msg::SampleBatch& m) { return ValidateSampleBatch(m); }
};
template <>
struct Kind<msg::PriorityUpdate> {
  static constexpr TopicSpec topic = topics::kPriorityUpdates;
  static msg::PriorityUpdate Make(const PeerOptions& o, uint64_t i) { return MakePriorityUpdate(o.seed, i); }
  static Status Validate(const msg::PriorityUpdate& m) { return ValidatePriorityUpdate(m); }
};
template <>
struct Kind<msg::EpisodeResult> {
  static constexpr TopicSpec topic = topics::kEpisodeResults;
  static msg::EpisodeResult Make(const PeerOptions& o, uint64_t i) { return MakeEpisodeResult(o.seed, i); }
  static Status Validate(const msg::EpisodeResult& m) { return ValidateEpisodeResult(m); }
};
template <>
struct Kind<msg::ProcessStatus> {
  static constexpr TopicSpec topic = topics::kStatus;
  static msg::ProcessStatus Make(const PeerOptions& o, uint64_t i) { return MakeProcessStatus(o.seed, i); }
  static Status Validate(const msg::ProcessStatus& m) { return ValidateProcessStatus(m); }
};

template <>
struct Kind<msg::Curriculum> {
  static constexpr TopicSpec topic = topics::kCurriculum;
  static msg::Curriculum Make(const PeerOptions& o, uint64_t i) { return MakeCurriculum(o.seed, i); }
  static Status Validate(const msg::Curriculum& m) { return ValidateCurriculum(m); }
};

// Calls f(Message{}) for the type named `kind`; false if unknown.
template <typename F>
bool DispatchKind(const std::string& kind, F&& f) {
  if (kind == "sequence") return f(msg::Sequence{}), true;
  if (kind == "weights") return f(msg::Weights{}), true;
  if (kind == "sample_request") return f(msg::SampleRequest{}), true;
  if (kind == "sample_batch") return f(msg::SampleBatch{}), true;
  if (kind == "priority_update") return f(msg::PriorityUpdate{}), true;
  if (kind == "episode_result") return f(msg::EpisodeResult{}), true;
  if (kind == "status") return f(msg::ProcessStatus{}), true;
  if (kind == "curriculum") return f(msg::Curriculum{}), true;
  return false;
}

}  // namespace trackgym::testing
