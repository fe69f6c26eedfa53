#include "trackgym/launcher/lobby_server.h"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "trackgym/common/message_validation.h"
#include "trackgym/common/process_status.h"

namespace trackgym::launcher {
namespace {

using namespace std::chrono_literals;

}  // namespace

LobbyServer::LobbyServer(const TransportConfig& transport, const std::string& config_yaml, int local_actors,
                         int remote_slots)
    : run_id_(transport.run_id),
      config_yaml_(config_yaml),
      slots_(local_actors, remote_slots, kLeaseDuration),
      participant_(std::make_shared<DdsParticipant>(LobbyTransport(transport), "trackgym-lobby", SecurityRole::kLauncher)),
      invitations_(participant_, topics::kRunInvitation),
      requests_(participant_, topics::kJoinRequests, [](const msg::JoinRequest& r) { return ValidateJoinRequest(r); },
                64),
      grants_(participant_, topics::kJoinGrants) {}

void LobbyServer::Poll(Clock::time_point now) {
  msg::JoinRequest request;
  while (requests_.Take(0ms, &request).ok()) {
    if (request.run_id() != run_id_) continue;  // another run's host, on a shared discovery server
    const auto before = slots_.RemoteActorsByHost();
    const ActorSlots::Lease lease = slots_.Request(request.request_id(), request.host(), request.count(), now);
    if (request.count() == 0) {
      spdlog::info("host {} left the run", request.host());
      continue;
    }
    if (lease.actor_ids.empty()) {
      spdlog::warn("host {} asked for {} actors: {}", request.host(), request.count(), lease.refusal);
    } else if (const auto after = slots_.RemoteActorsByHost(); after != before) {
      joined_hosts_[request.host()] = std::max(joined_hosts_[request.host()], after.at(request.host()));
      spdlog::info("host {} joined with {} actors (ids {})", request.host(), lease.actor_ids.size(),
                   ActorIdsText(lease.actor_ids));
    }
    msg::JoinGrant grant;
    grant.schema_version(msg::WIRE_SCHEMA_VERSION);
    grant.run_id(run_id_);
    grant.request_id(request.request_id());
    grant.actor_ids(lease.actor_ids);
    grant.num_actors(static_cast<uint32_t>(slots_.num_actors()));
    grant.refusal(lease.refusal);
    if (Status s = grants_.Write(grant, 100ms); !s.ok()) spdlog::warn("join grant: {}", s.ToString());
  }
  for (const std::string& host : slots_.Expire(now)) {
    spdlog::warn("host {} has not renewed its actor ids for {} s; they are free again", host,
                 kLeaseDuration.count());
  }
  if (now >= next_announcement_) {
    Announce(false);
    next_announcement_ = now + kAnnouncePeriod;
  }
}

void LobbyServer::End(std::chrono::milliseconds timeout) {
  Announce(true);
  if (Status s = invitations_.WaitForAcknowledgments(timeout); !s.ok()) {
    spdlog::warn("run end: not every joined host acknowledged it ({})", s.message());
  }
}

void LobbyServer::Announce(bool ended) {
  msg::RunInvitation invitation;
  invitation.schema_version(msg::WIRE_SCHEMA_VERSION);
  invitation.run_id(run_id_);
  invitation.server_host(HostName());
  invitation.config_yaml(config_yaml_);
  invitation.ended(ended);
  invitation.actor_slots(static_cast<uint32_t>(slots_.num_actors()));
  invitation.free_slots(static_cast<uint32_t>(slots_.free_slots()));
  if (Status s = invitations_.Write(invitation, 100ms); !s.ok()) spdlog::warn("run invitation: {}", s.ToString());
}

}  // namespace trackgym::launcher
