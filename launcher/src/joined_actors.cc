#include "trackgym/launcher/joined_actors.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include "trackgym/common/config_error.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/common/host_port.h"
#include "trackgym/common/process_status.h"
#include "trackgym/common/run_directory_lock.h"
#include "trackgym/run/run_config.h"
#include "trackgym/launcher/actor_slots.h"
#include "trackgym/launcher/cluster_progress.h"
#include "trackgym/launcher/duration.h"
#include "trackgym/launcher/socket_buffer_check.h"

namespace trackgym::launcher {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

namespace {

void WriteFileAtomically(const std::string& path, const std::string& text) {
  if (Status s = ReplaceFileAtomically(path, text); !s.ok()) throw std::runtime_error(s.message());
}

}  // namespace

JoinedActors::JoinedActors(const JoinOptions& options, std::string actor_tool)
    : options_(options), actor_tool_(std::move(actor_tool)) {
  const auto server = ParseHostPort(options.join);
  if (!server) throw ConfigError("--join", options.join, "must be HOST:PORT");
  const auto ip = ResolveIpv4(server->host);
  if (!ip) throw ConfigError("--join", options.join, "cannot resolve host '" + server->host + "'");
  discovery_server_ = *ip + ":" + std::to_string(server->port);
  timeout_s_ = ParseDuration(options.timeout, "--timeout");
}

int JoinedActors::run() {
  TransportConfig transport;
  transport.domain_id = options_.domain_id;
  transport.discovery_server = discovery_server_;
  transport.Validate();
  if (const std::string w = SocketBufferWarning(transport.udp_buffer_kb); !w.empty()) spdlog::warn("{}", w);
  LobbyClient lobby(transport, HostName());
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(1000 * timeout_s_));
  msg::RunInvitation invitation;
  if (Status s = lobby.FindRun(options_.run_id, timeout, &invitation); !s.ok()) {
    std::fprintf(stderr,
                 "trackgym actors: no TrackGym run answered at %s (domain %d) within %s: %s. Is `trackgym train "
                 "--listen PORT` running there, and are UDP port PORT and the DDS ports (7400 + 250 * domain "
                 "and up) open between the hosts?\n",
                 options_.join.c_str(), options_.domain_id, FormatClock(timeout_s_).c_str(), s.message().c_str());
    return 1;
  }
  const std::string dir = options_.dir.empty() ? "runs/join-" + invitation.run_id() : options_.dir;
  fs::create_directories(dir + "/logs");
  std::unique_ptr<RunDirectoryLock> lock;
  if (Status s = RunDirectoryLock::Acquire(dir, &lock); !s.ok()) throw std::runtime_error(s.message());
  const std::string config_path = WriteRunConfig(invitation, dir);
  msg::JoinGrant grant;
  if (Status s = lobby.Join(static_cast<uint32_t>(options_.count), timeout, &grant); !s.ok()) {
    std::fprintf(stderr, "trackgym actors: run %s on %s did not give actor ids: %s\n", invitation.run_id().c_str(),
                 options_.join.c_str(), s.message().c_str());
    return 1;
  }
  std::vector<std::string> names;
  ProcessSupervisor supervisor;
  for (uint32_t id : grant.actor_ids()) {
    names.push_back("actor-" + std::to_string(id));
    supervisor.Start({names.back(),
                      {actor_tool_, "--config", config_path, "--actor-id", std::to_string(id), "--num-actors",
                       std::to_string(grant.num_actors())},
                      dir + "/logs/" + names.back() + ".log", RestartPolicy::kAlways, {}});
  }
  std::printf("trackgym actors: %zu actors (ids %s of %u) for run %s served by %s (%s); logs in %s/logs\n",
              names.size(), ActorIdsText(grant.actor_ids()).c_str(), grant.num_actors(), invitation.run_id().c_str(),
              invitation.server_host().c_str(), options_.join.c_str(), dir.c_str());
  std::fflush(stdout);
  const int code = Supervise(&lobby, &supervisor, dir);
  lobby.Leave();
  supervisor.Stop(names, 15s);
  fs::remove(dir + "/processes");
  return code;
}

std::string JoinedActors::WriteRunConfig(const msg::RunInvitation& invitation, const std::string& dir) const {
  const std::string received = dir + "/config.received.yaml";
  WriteFileAtomically(received, invitation.config_yaml());
  const auto config = LoadConfig<run::RunConfig>(received, {"transport.discovery_server=" + discovery_server_});
  if (config.transport.run_id != invitation.run_id()) {
    throw std::runtime_error("run " + invitation.run_id() + " sent a config of run '" + config.transport.run_id + "'");
  }
  const std::string path = dir + "/config.yaml";
  WriteFileAtomically(path, ConfigToYaml(config));
  fs::remove(received);
  return path;
}

int JoinedActors::Supervise(LobbyClient* lobby, ProcessSupervisor* supervisor, const std::string& dir) {
  constexpr auto kServerSilence = 30s;
  int restarts_written = -1;
  auto last_line = Clock::now();
  const auto start = Clock::now();
  while (!stop_.WaitFor(200ms)) {
    const auto now = Clock::now();
    lobby->Poll(now);
    if (lobby->run_ended()) {
      std::printf("trackgym actors: the run ended; stopping the actors\n");
      return 0;
    }
    if (lobby->SinceHeard(now) > kServerSilence) {
      std::fprintf(stderr, "trackgym actors: the server at %s has not been heard for %lld s; stopping\n",
                   options_.join.c_str(), static_cast<long long>(kServerSilence.count()));
      return 1;
    }
    for (const ChildExit& e : supervisor->Poll()) {
      spdlog::warn("{} exited with code {}; restarting it", e.name, e.code);
    }
    if (supervisor->restarts() != restarts_written) {
      restarts_written = supervisor->restarts();
      if (Status s = ReplaceFileAtomically(dir + "/processes", supervisor->Table()); !s.ok()) {
        spdlog::error("{}", s.ToString());
      }
    }
    if (now - last_line >= 30s) {
      std::printf("%s  actors running, %d restarts\n",
                  FormatClock(std::chrono::duration<double>(now - start).count()).c_str(), supervisor->restarts());
      std::fflush(stdout);
      last_line = now;
    }
  }
  return 0;
}

}  // namespace trackgym::launcher
