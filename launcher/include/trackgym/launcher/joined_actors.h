#pragma once
// JoinedActors: `trackgym actors --join HOST:PORT` — the actor side of a
// multi-machine run. Finds the run through the server's discovery server
// (LobbyClient), takes its config and actor ids from it, writes the config
// into the join directory (validated like any config file, with this host's
// way to the discovery server) and runs that many actors as child processes,
// restarting those that die, until the run ends (code 0), the server is
// silent for 30 s (code 1), or Stop() (code 0). The join directory stays
// locked while it runs.
// Run() blocks; Stop() may be called from any thread (the signal handler's).
// Construction throws ConfigError for a bad --join or --timeout.

#include <string>

#include "trackgym/common/application.h"
#include "trackgym/launcher/lobby_client.h"
#include "trackgym/launcher/process_supervisor.h"

namespace trackgym::launcher {

struct JoinOptions {
  std::string join;  // HOST:PORT of a `trackgym train --listen PORT`
  int count = 1;
  std::string dir;     // default: runs/join-<run id>
  int domain_id = 0;   // the server's transport.domain_id
  std::string run_id;  // which run, when several are served there
  std::string timeout = "10s";
};

class JoinedActors : public Application {
 public:
  JoinedActors(const JoinOptions& options, std::string actor_tool);

  int run() override;
  void stop() override { stop_.Stop(); }

 private:
  std::string WriteRunConfig(const msg::RunInvitation& invitation, const std::string& dir) const;
  int Supervise(LobbyClient* lobby, ProcessSupervisor* supervisor, const std::string& dir);

  JoinOptions options_;
  std::string actor_tool_;
  std::string discovery_server_;  // resolved IPv4:port
  double timeout_s_ = 10;
  StopToken stop_;
};

}  // namespace trackgym::launcher
