#include "trackgym/launcher/actor_slots.h"

#include <algorithm>
#include <set>

namespace trackgym::launcher {

ActorSlots::ActorSlots(int local_actors, int remote_slots, std::chrono::seconds lease_duration)
    : local_actors_(local_actors), remote_slots_(remote_slots), lease_duration_(lease_duration) {}

ActorSlots::Lease ActorSlots::Request(uint64_t request_id, const std::string& host, uint32_t count,
                                      Clock::time_point now) {
  if (count == 0) {
    holders_.erase(request_id);
    return {{}, "released"};
  }
  if (auto it = holders_.find(request_id); it != holders_.end()) {
    it->second.renewed = now;
    return {it->second.actor_ids, ""};
  }
  std::set<uint32_t> held;
  for (const auto& [id, holder] : holders_) held.insert(holder.actor_ids.begin(), holder.actor_ids.end());
  Holder holder{host, {}, now};
  for (int id = local_actors_; id < num_actors() && holder.actor_ids.size() < count; ++id) {
    if (!held.count(static_cast<uint32_t>(id))) holder.actor_ids.push_back(static_cast<uint32_t>(id));
  }
  if (holder.actor_ids.empty()) {
    return {{}, "all " + std::to_string(remote_slots_) +
                    " remote actor slots are taken (the server's trackgym train --remote-actors sets how many)"};
  }
  Lease lease{holder.actor_ids, ""};
  holders_.emplace(request_id, std::move(holder));
  return lease;
}

std::vector<std::string> ActorSlots::Expire(Clock::time_point now) {
  std::vector<std::string> ended;
  for (auto it = holders_.begin(); it != holders_.end();) {
    if (now - it->second.renewed > lease_duration_) {
      ended.push_back(it->second.host);
      it = holders_.erase(it);
    } else {
      ++it;
    }
  }
  return ended;
}

int ActorSlots::free_slots() const {
  int held = 0;
  for (const auto& [id, holder] : holders_) held += static_cast<int>(holder.actor_ids.size());
  return remote_slots_ - held;
}

std::map<std::string, int> ActorSlots::RemoteActorsByHost() const {
  std::map<std::string, int> by_host;
  for (const auto& [id, holder] : holders_) by_host[holder.host] += static_cast<int>(holder.actor_ids.size());
  return by_host;
}

std::string ActorIdsText(const std::vector<uint32_t>& ids) {
  std::string text;
  for (uint32_t id : ids) text += (text.empty() ? "" : ", ") + std::to_string(id);
  return text;
}

}  // namespace trackgym::launcher
