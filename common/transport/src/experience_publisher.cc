#include "trackgym/common/experience_publisher.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "trackgym/common/message_validation.h"

namespace trackgym {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

ExperiencePublisher::ExperiencePublisher(std::shared_ptr<DdsParticipant> participant, size_t max_in_flight)
    : writer_(participant, topics::kExperience),
      acks_(participant, topics::kExperienceAcks, [](const msg::ExperienceAcks& a) { return ValidateExperienceAcks(a); },
            4),
      max_in_flight_(max_in_flight) {
  const int depth = writer_.keep_last_depth();
  if (max_in_flight_ == 0 || (depth > 0 && static_cast<size_t>(depth) <= max_in_flight_)) {
    throw std::runtime_error("experience: " + std::to_string(max_in_flight_) +
                             " sequences in flight need a writer history deeper than that (experience_writer keeps " +
                             std::to_string(depth) + ")");
  }
}

Status ExperiencePublisher::Publish(const msg::Sequence& sequence, std::chrono::milliseconds timeout) {
  if (!WaitUntil(Clock::now() + timeout, max_in_flight_ - 1)) {
    return Status::Timeout("experience: " + std::to_string(in_flight_.size()) +
                           " sequences not yet acknowledged by the replay server");
  }
  if (Status s = writer_.Write(sequence, timeout); !s.ok()) return s;
  if (acks_.matched_writers() > 0) {
    in_flight_.push_back({sequence.actor_id(), sequence.episode_id(), sequence.sequence_index(), server_incarnation_});
  }
  return Status::Ok();
}

Status ExperiencePublisher::WaitForAcknowledgingReader(std::chrono::milliseconds timeout) const {
  if (PollUntil([&] { return writer_.matched_readers() > 0 && acks_.matched_writers() > 0; }, timeout)) {
    return Status::Ok();
  }
  return Status::Timeout("experience: no acknowledging replay server matched in time");
}

Status ExperiencePublisher::WaitForAcknowledgments(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  if (!WaitUntil(deadline, 0)) {
    return Status::Timeout("experience: " + std::to_string(in_flight_.size()) +
                           " sequences not acknowledged by the replay server in time");
  }
  return writer_.WaitForAcknowledgments(
      std::max(0ms, std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now())));
}

bool ExperiencePublisher::WaitUntil(Clock::time_point deadline, size_t most_in_flight) {
  while (true) {
    TakeAcknowledgments(0ms);
    if (in_flight_.size() <= most_in_flight) return true;
    if (acks_.matched_writers() == 0) {  // no replay server (any more): nothing will come
      in_flight_.clear();
      return true;
    }
    const auto now = Clock::now();
    if (now >= deadline) return false;
    TakeAcknowledgments(std::min<std::chrono::milliseconds>(
        50ms, std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now) + 1ms));
  }
}

void ExperiencePublisher::TakeAcknowledgments(std::chrono::milliseconds wait) {
  msg::ExperienceAcks acks;
  if (!acks_.Take(wait, &acks).ok()) return;
  do {
    Apply(acks);
  } while (acks_.Take(0ms, &acks).ok());
}

void ExperiencePublisher::Apply(const msg::ExperienceAcks& acks) {
  const uint64_t incarnation = acks.server_incarnation();
  if (incarnation != server_incarnation_) {
    // A new server has none of what went to a previous one and will never
    // acknowledge it; what was written before any server was heard of went
    // to this one.
    server_incarnation_ = incarnation;
    in_flight_.erase(std::remove_if(in_flight_.begin(), in_flight_.end(),
                                    [&](const InFlight& f) {
                                      return f.server_incarnation != 0 && f.server_incarnation != incarnation;
                                    }),
                     in_flight_.end());
    for (InFlight& f : in_flight_) f.server_incarnation = incarnation;
  }
  for (const msg::ActorAck& ack : acks.acks()) {
    const auto it = std::find_if(in_flight_.begin(), in_flight_.end(), [&](const InFlight& f) {
      return f.actor_id == ack.actor_id() && f.episode_id == ack.episode_id() &&
             f.sequence_index == ack.sequence_index();
    });
    // One writer's samples arrive in order: what precedes it was taken in too.
    if (it != in_flight_.end()) in_flight_.erase(in_flight_.begin(), it + 1);
  }
}

}  // namespace trackgym
