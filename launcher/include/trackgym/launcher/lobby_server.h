#pragma once
// LobbyServer: the server side of joining a run (trackgym train --listen).
// Announces the run — its id and config.yaml — on topics::kRunInvitation in
// the default partition, and answers each JoinRequest of the run with a
// JoinGrant of actor ids from ActorSlots (every request renews its lease).
//
// Called from one thread (the launcher's supervision loop): Poll() often
// (it never blocks), End() once when the run is over.

#include <chrono>
#include <map>
#include <memory>
#include <string>

#include "trackgym/common/dds_participant.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"
#include "trackgym/launcher/actor_slots.h"

namespace trackgym::launcher {

class LobbyServer {
 public:
  using Clock = std::chrono::steady_clock;
  // `transport`: the run's (its run id names the run; the lobby itself uses
  // the default partition). Throws std::runtime_error if DDS fails.
  LobbyServer(const TransportConfig& transport, const std::string& config_yaml, int local_actors, int remote_slots);

  // Answers pending requests, expires silent leases, and re-announces the
  // run every kAnnouncePeriod. Logs every host that joins or leaves.
  void Poll(Clock::time_point now);
  // Announces that the run ended (joined actors stop) and waits up to
  // `timeout` for the joined hosts to acknowledge it.
  void End(std::chrono::milliseconds timeout);

  int num_actors() const { return slots_.num_actors(); }
  std::map<std::string, int> RemoteActorsByHost() const { return slots_.RemoteActorsByHost(); }
  // Every host that held actor ids during the run, with the most it held at once.
  const std::map<std::string, int>& JoinedHosts() const { return joined_hosts_; }

  static constexpr std::chrono::seconds kAnnouncePeriod{2};
  static constexpr std::chrono::seconds kLeaseDuration{15};

 private:
  void Announce(bool ended);

  std::string run_id_;
  std::string config_yaml_;
  ActorSlots slots_;
  std::shared_ptr<DdsParticipant> participant_;
  TopicWriter<msg::RunInvitation> invitations_;
  TopicReader<msg::JoinRequest> requests_;
  TopicWriter<msg::JoinGrant> grants_;
  Clock::time_point next_announcement_{};
  std::map<std::string, int> joined_hosts_;
};

}  // namespace trackgym::launcher
