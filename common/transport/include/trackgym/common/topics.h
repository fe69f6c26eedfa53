#pragma once
// The TrackGym topics: name, message type and the XML QoS profiles of their
// writers and readers (deploy/dds/trackgym_profiles.xml).

#include <trackgym/msg/ExperiencePubSubTypes.h>
#include <trackgym/msg/LobbyPubSubTypes.h>
#include <trackgym/msg/SamplingPubSubTypes.h>
#include <trackgym/msg/TelemetryPubSubTypes.h>
#include <trackgym/msg/WeightsPubSubTypes.h>

#include "trackgym/common/guarded_pub_sub_type.h"

namespace trackgym {

struct TopicSpec {
  const char* name;
  const char* writer_profile;
  const char* reader_profile;
};

// Message type -> its TopicDataType: the generated one with a guarded decoder.
template <typename Message>
struct MessageTraits;
template <>
struct MessageTraits<msg::Sequence> {
  using PubSubType = GuardedPubSubType<msg::Sequence, msg::SequencePubSubType>;
};
template <>
struct MessageTraits<msg::ExperienceAcks> {
  using PubSubType = GuardedPubSubType<msg::ExperienceAcks, msg::ExperienceAcksPubSubType>;
};
template <>
struct MessageTraits<msg::Weights> {
  using PubSubType = GuardedPubSubType<msg::Weights, msg::WeightsPubSubType>;
};
template <>
struct MessageTraits<msg::SampleRequest> {
  using PubSubType = GuardedPubSubType<msg::SampleRequest, msg::SampleRequestPubSubType>;
};
template <>
struct MessageTraits<msg::SampleBatch> {
  using PubSubType = GuardedPubSubType<msg::SampleBatch, msg::SampleBatchPubSubType>;
};
template <>
struct MessageTraits<msg::PriorityUpdate> {
  using PubSubType = GuardedPubSubType<msg::PriorityUpdate, msg::PriorityUpdatePubSubType>;
};
template <>
struct MessageTraits<msg::EpisodeResult> {
  using PubSubType = GuardedPubSubType<msg::EpisodeResult, msg::EpisodeResultPubSubType>;
};
template <>
struct MessageTraits<msg::Curriculum> {
  using PubSubType = GuardedPubSubType<msg::Curriculum, msg::CurriculumPubSubType>;
};
template <>
struct MessageTraits<msg::ProcessStatus> {
  using PubSubType = GuardedPubSubType<msg::ProcessStatus, msg::ProcessStatusPubSubType>;
};
template <>
struct MessageTraits<msg::RunInvitation> {
  using PubSubType = GuardedPubSubType<msg::RunInvitation, msg::RunInvitationPubSubType>;
};
template <>
struct MessageTraits<msg::JoinRequest> {
  using PubSubType = GuardedPubSubType<msg::JoinRequest, msg::JoinRequestPubSubType>;
};
template <>
struct MessageTraits<msg::JoinGrant> {
  using PubSubType = GuardedPubSubType<msg::JoinGrant, msg::JoinGrantPubSubType>;
};

namespace topics {
// Every writer is KEEP_LAST, so that no reader (a foreign one that never
// takes, a stuck process) can block it; what must not be lost is bounded by
// the application to fewer samples in flight than the writer keeps.
//
// Streams: RELIABLE. Experience in flight is bounded by the replay server's
// acknowledgements (ExperiencePublisher), episode results by their rate.
inline constexpr TopicSpec kExperience{"trackgym/experience", "experience_writer", "stream_reader"};
inline constexpr TopicSpec kExperienceAcks{"trackgym/experience_acks", "latest_value_writer",
                                           "latest_value_reader"};
inline constexpr TopicSpec kEpisodeResults{"trackgym/episode_results", "stream_writer",
                                           "stream_reader"};
// Latest value for late joiners: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1.
inline constexpr TopicSpec kWeights{"trackgym/weights", "latest_value_writer",
                                    "latest_value_reader"};
inline constexpr TopicSpec kCurriculum{"trackgym/curriculum", "latest_value_writer",
                                       "latest_value_reader"};
// Request / reply between learner and replay server: RELIABLE, VOLATILE,
// KEEP_LAST 16; batches in flight are bounded by the learner's credits.
inline constexpr TopicSpec kSampleRequests{"trackgym/sample_requests", "request_reply_writer",
                                           "request_reply_reader"};
inline constexpr TopicSpec kSampleBatches{"trackgym/sample_batches", "batch_writer", "request_reply_reader"};
inline constexpr TopicSpec kPriorityUpdates{"trackgym/priority_updates", "request_reply_writer",
                                            "request_reply_reader"};
// Heartbeats: the newest status of each process, late joiners included.
inline constexpr TopicSpec kStatus{"trackgym/status", "latest_value_writer",
                                   "latest_value_reader"};
// Joining a served run (trackgym train --listen), in the default partition.
// Latest values: a lost request or grant is made good by the next renewal,
// and a reader that never takes cannot block the server.
inline constexpr TopicSpec kRunInvitation{"trackgym/lobby/invitation", "latest_value_writer",
                                          "latest_value_reader"};
inline constexpr TopicSpec kJoinRequests{"trackgym/lobby/join_requests", "latest_value_writer",
                                         "latest_value_reader"};
inline constexpr TopicSpec kJoinGrants{"trackgym/lobby/join_grants", "latest_value_writer",
                                       "latest_value_reader"};
}  // namespace topics

}  // namespace trackgym
