// trackgym-replay: the prioritized replay server process.
//
//   trackgym-replay --config configs/basic.yaml [--set replay.table.max_steps=200000] [--restore]
//
// Serves until SIGINT/SIGTERM, then writes a final checkpoint (when
// replay.checkpoint_dir is set), deletes its DDS entities and exits 0.
// --restore starts from the newest complete checkpoint in checkpoint_dir.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/config/trackgym_config.h"
#include "trackgym/replay/replay_service.h"

namespace trackgym::replay {
namespace {

class ReplayApp : public Application {
 public:
  ReplayApp(const TrackGymConfig& config, bool restore)
      : table_(config.replay.table),
        participant_(std::make_shared<DdsParticipant>(config.transport, "trackgym-replay")) {
    if (restore) {
      const std::string latest = LatestCheckpoint(config.replay.checkpoint_dir);
      if (latest.empty()) {
        spdlog::warn("--restore: no complete checkpoint in '{}', starting empty", config.replay.checkpoint_dir);
      } else if (Status s = table_.Restore(latest); !s.ok()) {
        throw std::runtime_error("--restore " + latest + ": " + s.ToString());
      } else {
        spdlog::info("restored {} items from {}", table_.stats().items, latest);
      }
    }
    service_ = std::make_unique<ReplayService>(participant_, &table_, config.replay);
  }

  int run() override {
    service_->Start();
    spdlog::info("replay server up (table capacity {} steps)", table_.config().max_steps);
    stop_.WaitFor(std::chrono::hours(24 * 365));
    table_.Close();
    service_->Stop();
    if (Status s = service_->CheckpointNow(); !s.ok()) {
      spdlog::error("final checkpoint failed: {}", s.ToString());
      return 1;
    }
    return 0;
  }

  void stop() override { stop_.Stop(); }

 private:
  Table table_;
  std::shared_ptr<DdsParticipant> participant_;
  std::unique_ptr<ReplayService> service_;
  StopToken stop_;
};

}  // namespace
}  // namespace trackgym::replay

int main(int argc, char** argv) {
  trackgym::BlockShutdownSignals();
  std::string config_path;
  std::vector<std::string> overrides;
  bool restore = false;
  CLI::App cli("TrackGym prioritized replay server");
  cli.add_option("--config", config_path, "run config YAML (default: built-in defaults)");
  cli.add_option("--set", overrides, "override a config key, e.g. --set replay.table.max_steps=50000");
  cli.add_flag("--restore", restore, "start from the newest complete checkpoint");
  CLI11_PARSE(cli, argc, argv);
  try {
    const auto config = config_path.empty()
                            ? trackgym::LoadConfigDefaults<trackgym::TrackGymConfig>(overrides)
                            : trackgym::LoadConfig<trackgym::TrackGymConfig>(config_path, overrides);
    trackgym::InitLogging(config.logging, "trackgym-replay");
    trackgym::replay::ReplayApp app(config, restore);
    return trackgym::RunUntilShutdownSignal(app);
  } catch (const trackgym::ConfigError& e) {
    std::fprintf(stderr, "trackgym-replay: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trackgym-replay: %s\n", e.what());
    return 1;
  }
}
