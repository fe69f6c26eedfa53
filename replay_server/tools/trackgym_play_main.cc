// trackgym-play: re-publishes a logged experience stream over DDS, as actors
// would, at a chosen rate — to feed a replay server from recorded data,
// reproduce a run's input, or load-test.
//
//   trackgym-play --log runs/x/experience [--rate 200] [--readers 1] [--config RUN.yaml] [--set transport.domain_id=3]
//
// Exits 0 when everything was sent, 2 when no reader appeared, 1 on another error.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/replay/experience_log_player.h"

namespace trackgym::replay {
namespace {

class PlayApp : public Application {
 public:
  PlayApp(const PlayConfig& config, const PlayOptions& options)
      : player_(std::make_shared<DdsParticipant>(config.transport, "trackgym-play", SecurityRole::kActor), options) {}

  int run() override {
    PlayReport report;
    const Status s = player_.Play(&report);
    for (const auto& p : report.log.problems) spdlog::warn("{}", p);
    if (!s.ok()) {
      spdlog::error("{}", s.ToString());
      return s.code() == StatusCode::kTimeout ? 2 : 1;
    }
    std::printf("trackgym-play: sent %llu sequences in %.2f s (%llu corrupt and %llu torn records skipped)\n",
                static_cast<unsigned long long>(report.sent), report.seconds,
                static_cast<unsigned long long>(report.log.corrupt), static_cast<unsigned long long>(report.log.torn));
    return 0;
  }

  void stop() override { player_.Stop(); }

 private:
  ExperienceLogPlayer player_;
};

}  // namespace
}  // namespace trackgym::replay

int main(int argc, char** argv) {
  trackgym::BlockShutdownSignals();
  std::string config_path;
  std::vector<std::string> overrides;
  trackgym::replay::PlayOptions options;
  CLI::App cli("Re-publish a logged TrackGym experience stream over DDS");
  cli.add_option("--log", options.log_dir, "experience log directory")->required();
  cli.add_option("--rate", options.rate, "sequences per second (0: as fast as readers take them)");
  cli.add_option("--readers", options.readers, "wait for this many readers before sending");
  cli.add_option("--config", config_path, "a run config: its transport and logging sections are read");
  cli.add_option("--set", overrides, "override a config key, e.g. --set transport.domain_id=3");
  CLI11_PARSE(cli, argc, argv);
  return trackgym::RunMain("trackgym-play", [&] {
    const auto config =
        trackgym::LoadConfigSections<trackgym::replay::PlayConfig>(config_path, {"transport", "logging"}, overrides);
    trackgym::InitLogging(config.logging, "trackgym-play");
    trackgym::replay::PlayApp app(config, options);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
