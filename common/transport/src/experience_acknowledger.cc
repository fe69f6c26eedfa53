#include "trackgym/common/experience_acknowledger.h"

#include <algorithm>
#include <chrono>
#include <random>

#include "trackgym/common/message_validation.h"

namespace trackgym {

namespace {
uint64_t RandomIncarnation() {
  std::random_device random;
  uint64_t value = 0;
  while (value == 0) value = (uint64_t{random()} << 32) | random();  // 0: "none seen yet" to an actor
  return value;
}
}  // namespace

ExperienceAcknowledger::ExperienceAcknowledger(std::shared_ptr<DdsParticipant> participant)
    : writer_(std::move(participant), topics::kExperienceAcks), incarnation_(RandomIncarnation()) {
  (void)Publish();
}

Status ExperienceAcknowledger::Acknowledge(uint32_t actor_id, uint64_t episode_id, uint32_t sequence_index) {
  newest_[actor_id] = {episode_id, sequence_index, ++acknowledged_};
  if (newest_.size() > kMaxAcknowledgedActors) {
    newest_.erase(std::min_element(newest_.begin(), newest_.end(), [](const auto& a, const auto& b) {
      return a.second.heard < b.second.heard;
    }));
  }
  return Publish();
}

Status ExperienceAcknowledger::Publish() {
  msg::ExperienceAcks acks;
  acks.schema_version(msg::WIRE_SCHEMA_VERSION);
  acks.server_incarnation(incarnation_);
  acks.acks().reserve(newest_.size());
  for (const auto& [actor_id, newest] : newest_) {
    msg::ActorAck ack;
    ack.actor_id(actor_id);
    ack.episode_id(newest.episode_id);
    ack.sequence_index(newest.sequence_index);
    acks.acks().push_back(ack);
  }
  return writer_.Write(acks, std::chrono::milliseconds(100));
}

}  // namespace trackgym
