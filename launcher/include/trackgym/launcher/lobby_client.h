#pragma once
// LobbyClient: the joining side of a served run (trackgym actors --join).
// Finds the run's invitation through the server's discovery server, asks for
// actor ids, renews the lease while the host runs, hears when the run ends,
// and gives the ids back on leaving.
//
// Called from one thread. FindRun() and Join() block up to their timeout;
// Poll() never blocks.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "trackgym/common/dds_participant.h"
#include "trackgym/common/status.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"

namespace trackgym::launcher {

class LobbyClient {
 public:
  using Clock = std::chrono::steady_clock;
  // `transport`: the domain and the server's discovery server. Throws
  // std::runtime_error if DDS fails.
  LobbyClient(const TransportConfig& transport, std::string host);

  // The invitation of run `run_id` (empty: the first run heard); kTimeout
  // if none came within `timeout`.
  Status FindRun(const std::string& run_id, std::chrono::milliseconds timeout, msg::RunInvitation* invitation);
  // Asks the found run for `count` actor ids. kTimeout without an answer,
  // kUnavailable (with the server's reason) when it refused.
  Status Join(uint32_t count, std::chrono::milliseconds timeout, msg::JoinGrant* grant);
  // Renews the lease every renewal period and reads the run's invitations.
  void Poll(Clock::time_point now);
  // Gives the actor ids back (best effort: an unheard release expires anyway).
  void Leave();

  bool run_ended() const { return run_ended_; }
  // Since the run's last invitation (the server re-announces every 2 s).
  Clock::duration SinceHeard(Clock::time_point now) const { return now - last_heard_; }

  static constexpr std::chrono::seconds kRenewalPeriod{2};

 private:
  void TakeInvitations(Clock::time_point now);
  void SendRequest(uint32_t count);

  std::string host_;
  std::string run_id_;
  uint64_t request_id_;
  uint32_t count_ = 0;
  bool run_ended_ = false;
  Clock::time_point last_heard_{};
  Clock::time_point next_renewal_{};
  std::shared_ptr<DdsParticipant> participant_;
  TopicReader<msg::RunInvitation> invitations_;
  TopicWriter<msg::JoinRequest> requests_;
  TopicReader<msg::JoinGrant> grants_;
};

}  // namespace trackgym::launcher
