// Two of the cluster's services composed in a process of a user's own, from
// the installed package (find_package(TrackGym COMPONENTS services)): a
// replay server (replay::ReplayService over its Table) and an actor
// (actor::ActorService over DdsActorLink) on one DDS domain, with the
// installed preset and DDS profiles. No learner: the actor waits
// actor.wait_for_weights_s for weights, then plays `episodes` episodes with
// its initial network, and its sequences reach the table over Fast DDS.
// Prints what the table holds; exits 1 when it holds nothing.
//   serve_and_act PRESET DOMAIN_ID EPISODES
#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "trackgym/actor/actor_service.h"
#include "trackgym/actor/dds_actor_link.h"
#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/dds_participant.h"
#include "trackgym/replay/replay_service.h"
#include "trackgym/replay/table.h"
#include "trackgym/run/preset_path.h"
#include "trackgym/run/run_config.h"

int main(int argc, char** argv) {
  using namespace trackgym;
  if (argc != 4) {
    std::fprintf(stderr, "usage: serve_and_act PRESET DOMAIN_ID EPISODES\n");
    return 2;
  }
  return RunMain("serve_and_act", [&] {
    const auto config = LoadConfig<run::RunConfig>(
        run::ResolvePreset(argv[1], "PRESET"),
        {std::string("transport.domain_id=") + argv[2], "transport.profiles_file=" TRACKGYM_DATA_DIR "/trackgym_profiles.xml",
         "actor.wait_for_weights_s=1"});
    torch::set_num_threads(1);

    replay::Table table(config.replay.table);
    replay::ReplayService replay(
        std::make_shared<DdsParticipant>(config.transport, "consumer-replay", SecurityRole::kReplay), &table,
        config.replay, run::ModelContractOf(config));
    replay.Start();

    actor::DdsActorLink link(std::make_shared<DdsParticipant>(config.transport, "consumer-actor", SecurityRole::kActor));
    actor::ActorServiceOptions options;
    options.max_episodes = std::stoll(argv[3]);
    actor::ActorService actor(run::EpisodeSections(config), options, &link);
    StopToken never;
    actor.Run(never);

    // The last sequences are still on the wire when the actor returns: wait
    // until the table has taken none for a second (at most ten).
    uint64_t inserts = 0;
    for (int quiet = 0, i = 0; quiet < 10 && i < 100; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const uint64_t now = table.stats().inserts;
      quiet = now > 0 && now == inserts ? quiet + 1 : 0;
      inserts = now;
    }
    table.Close();
    replay.Stop();
    const replay::TableStats stats = table.stats();
    std::printf("replay holds %llu sequences (%llu steps) from %lld episodes\n",
                static_cast<unsigned long long>(stats.items), static_cast<unsigned long long>(stats.steps),
                static_cast<long long>(actor.episodes()));
    return stats.items > 0 ? 0 : 1;
  });
}
