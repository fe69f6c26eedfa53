#include "trackgym/launcher/lobby_client.h"

#include <spdlog/spdlog.h>

#include <random>

#include "trackgym/common/message_validation.h"
#include "trackgym/common/poll_until.h"

namespace trackgym::launcher {
namespace {

using namespace std::chrono_literals;

uint64_t RandomRequestId() {
  std::random_device device;
  return (static_cast<uint64_t>(device()) << 32) ^ device();
}

}  // namespace

LobbyClient::LobbyClient(const TransportConfig& transport, std::string host)
    : host_(std::move(host)),
      request_id_(RandomRequestId()),
      participant_(std::make_shared<DdsParticipant>(LobbyTransport(transport), "trackgym-join", SecurityRole::kLauncher)),
      invitations_(participant_, topics::kRunInvitation,
                   [](const msg::RunInvitation& i) { return ValidateRunInvitation(i); }, 4),
      requests_(participant_, topics::kJoinRequests),
      grants_(participant_, topics::kJoinGrants, [](const msg::JoinGrant& g) { return ValidateJoinGrant(g); }, 16) {}

Status LobbyClient::FindRun(const std::string& run_id, std::chrono::milliseconds timeout,
                            msg::RunInvitation* invitation) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    msg::RunInvitation i;
    if (!invitations_.Take(std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - Clock::now()), &i).ok()) {
      continue;
    }
    if (!run_id.empty() && i.run_id() != run_id) continue;
    if (i.ended()) return Status::Unavailable("run " + i.run_id() + " has ended");
    run_id_ = i.run_id();
    last_heard_ = Clock::now();
    *invitation = std::move(i);
    return Status::Ok();
  }
  return Status::Timeout("no run announced itself");
}

Status LobbyClient::Join(uint32_t count, std::chrono::milliseconds timeout, msg::JoinGrant* grant) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    SendRequest(count);
    const auto retry = std::min(deadline, Clock::now() + kRenewalPeriod);
    msg::JoinGrant g;
    while (Clock::now() < retry) {
      if (!grants_.Take(std::chrono::duration_cast<std::chrono::nanoseconds>(retry - Clock::now()), &g).ok()) continue;
      if (g.request_id() != request_id_ || g.run_id() != run_id_) continue;  // another host's answer
      if (g.actor_ids().empty()) return Status::Unavailable(g.refusal());
      count_ = count;
      next_renewal_ = Clock::now() + kRenewalPeriod;
      *grant = std::move(g);
      return Status::Ok();
    }
  }
  return Status::Timeout("the server did not answer the join request");
}

void LobbyClient::Poll(Clock::time_point now) {
  TakeInvitations(now);
  msg::JoinGrant g;
  while (grants_.Take(0ms, &g).ok()) {
  }
  if (count_ > 0 && now >= next_renewal_) {
    SendRequest(count_);
    next_renewal_ = now + kRenewalPeriod;
  }
}

void LobbyClient::Leave() {
  if (count_ == 0) return;
  SendRequest(0);
  count_ = 0;
  if (Status s = requests_.WaitForAcknowledgments(2s); !s.ok()) spdlog::debug("leave: {}", s.message());
}

void LobbyClient::TakeInvitations(Clock::time_point now) {
  msg::RunInvitation i;
  while (invitations_.Take(0ms, &i).ok()) {
    if (i.run_id() != run_id_) continue;
    last_heard_ = now;
    if (i.ended()) run_ended_ = true;
  }
}

void LobbyClient::SendRequest(uint32_t count) {
  msg::JoinRequest r;
  r.schema_version(msg::WIRE_SCHEMA_VERSION);
  r.run_id(run_id_);
  r.request_id(request_id_);
  r.host(host_);
  r.count(count);
  if (Status s = requests_.Write(r, 100ms); !s.ok()) spdlog::warn("join request: {}", s.ToString());
}

}  // namespace trackgym::launcher
