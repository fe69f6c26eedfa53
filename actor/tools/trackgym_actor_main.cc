// trackgym-actor: one simulator process of a training cluster — ActorService
// (actor_service.h: episodes with its own copy of the Q-network on one
// LibTorch thread, ε-greedy; experience sequences and episode results out;
// the newest weights and the curriculum level in) over Fast DDS.
//
//   trackgym-actor --config run/config.yaml --actor-id 0 --num-actors 2
//                  [--discovery HOST:PORT] [--max-episodes N] [--set key=value]
//
// Stops on SIGINT/SIGTERM (after the current step) or after --max-episodes.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "trackgym/actor/actor_service.h"
#include "trackgym/actor/dds_actor_link.h"
#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/dds_participant.h"
#include "trackgym/common/memory_reuse.h"
#include "trackgym/policy/libtorch_settings.h"
#include "trackgym/run/run_config.h"

namespace trackgym::actor {
namespace {

class ActorApp : public Application {
 public:
  ActorApp(const run::RunConfig& config, ActorServiceOptions options)
      : participant_(std::make_shared<DdsParticipant>(config.transport,
                                                      "trackgym-actor-" + std::to_string(options.actor_id),
                                                      SecurityRole::kActor)),
        link_(participant_),
        service_(run::EpisodeSections(config), options, &link_) {}

  int run() override { return service_.Run(stop_); }
  void stop() override { stop_.Stop(); }

 private:
  std::shared_ptr<DdsParticipant> participant_;
  DdsActorLink link_;
  ActorService service_;
  StopToken stop_;
};

}  // namespace
}  // namespace trackgym::actor

int main(int argc, char** argv) {
  trackgym::BlockShutdownSignals();
  trackgym::KeepFreedMemoryForReuse();
  std::string config_path, discovery;
  std::vector<std::string> overrides;
  trackgym::actor::ActorServiceOptions options;
  CLI::App cli("TrackGym actor: simulator + local Q-network, publishing experience over DDS");
  cli.add_option("--config", config_path, "run config YAML (default: built-in defaults)");
  cli.add_option("--set", overrides, "override a config key, e.g. --set env.scene.kind=complex");
  cli.add_option("--actor-id", options.actor_id, "this actor's index in [0, num-actors)")->check(CLI::NonNegativeNumber);
  cli.add_option("--num-actors", options.num_actors, "actors in the cluster (Ape-X epsilons)")->check(CLI::PositiveNumber);
  cli.add_option("--discovery", discovery, "HOST:PORT of a Fast DDS discovery server (transport.discovery_server)");
  cli.add_option("--max-episodes", options.max_episodes, "stop after this many episodes (0: until stopped)");
  CLI11_PARSE(cli, argc, argv);
  if (options.actor_id >= options.num_actors) {
    std::fprintf(stderr, "trackgym-actor: --actor-id %d must be below --num-actors %d\n", options.actor_id,
                 options.num_actors);
    return 2;
  }
  return trackgym::RunMain("trackgym-actor", [&] {
    if (!discovery.empty()) overrides.push_back("transport.discovery_server=" + discovery);
    const auto config = trackgym::LoadConfigOrDefaults<trackgym::run::RunConfig>(config_path, overrides);
    trackgym::InitLogging(config.logging, "trackgym-actor-" + std::to_string(options.actor_id));
    trackgym::policy::SetComputeThreads(1);
    trackgym::actor::ActorApp app(config, options);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
