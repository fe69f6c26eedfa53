#pragma once
// ActorSlots: the actor ids of a served run (trackgym train --listen) and who
// holds them. Ids 0..local-1 belong to the launcher's own actors; the next
// `remote` ids are leased to joining hosts, lowest free first. A lease lasts
// while its host renews it (every join request renews); one not renewed
// within `lease_duration` is freed, so a host that died gives its ids back.
// All ids share one Ape-X ladder of num_actors() rungs.
//
// Called from one thread (the launcher's supervision loop). O(slots) per call.

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace trackgym::launcher {

class ActorSlots {
 public:
  using Clock = std::chrono::steady_clock;
  ActorSlots(int local_actors, int remote_slots, std::chrono::seconds lease_duration);

  struct Lease {
    std::vector<uint32_t> actor_ids;  // empty when refused
    std::string refusal;
  };

  // The ids of request `request_id`: on its first request up to `count` free
  // ids (fewer if fewer are free; refused when none is); on later ones the
  // same ids, renewed. `count` 0 releases them.
  Lease Request(uint64_t request_id, const std::string& host, uint32_t count, Clock::time_point now);
  // Frees the ids of leases last renewed more than lease_duration before `now`;
  // returns the hosts whose leases ended.
  std::vector<std::string> Expire(Clock::time_point now);

  int num_actors() const { return local_actors_ + remote_slots_; }
  int free_slots() const;
  // Actor ids leased per joined host.
  std::map<std::string, int> RemoteActorsByHost() const;

 private:
  struct Holder {
    std::string host;
    std::vector<uint32_t> actor_ids;
    Clock::time_point renewed;
  };
  int local_actors_;
  int remote_slots_;
  std::chrono::seconds lease_duration_;
  std::map<uint64_t, Holder> holders_;  // by request id
};

// "2, 3, 5": actor ids as logs show them.
std::string ActorIdsText(const std::vector<uint32_t>& ids);

}  // namespace trackgym::launcher
