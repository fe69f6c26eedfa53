// trackgym-replay: the prioritized replay server process.
//
//   trackgym-replay --config configs/basic.yaml [--set replay.table.max_steps=200000]
//                   [--restore] [--preload LOG_DIR]
//
// Serves until SIGINT/SIGTERM, then writes a final checkpoint (when
// replay.checkpoint_dir is set), deletes its DDS entities and exits 0.
// --restore starts from the newest complete checkpoint in checkpoint_dir;
// --preload inserts every good record of an experience log first; records
// made for another model are refused and counted, as live experience is.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/memory_reuse.h"
#include "trackgym/run/run_config.h"
#include "trackgym/replay/replay_service.h"
#include "trackgym/replay/table_restore.h"

namespace trackgym::replay {
namespace {

class ReplayApp : public Application {
 public:
  ReplayApp(const run::RunConfig& config, const StartupFill& fill)
      : model_(run::ModelContractOf(config)),
        table_(config.replay.table),
        participant_(std::make_shared<DdsParticipant>(config.transport, "trackgym-replay", SecurityRole::kReplay)) {
    if (Status s = FillTableAtStartup(fill, config.replay, model_, &table_); !s.ok()) {
      throw std::runtime_error(s.ToString());
    }
    service_ = std::make_unique<ReplayService>(participant_, &table_, config.replay, model_);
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
  const ModelContract model_;  // what the run's learner takes
  Table table_;
  std::shared_ptr<DdsParticipant> participant_;
  std::unique_ptr<ReplayService> service_;
  StopToken stop_;
};

}  // namespace
}  // namespace trackgym::replay

int main(int argc, char** argv) {
  trackgym::BackMallocWithHugePages(argv);
  trackgym::BlockShutdownSignals();
  trackgym::KeepFreedMemoryForReuse();
  std::string config_path;
  std::vector<std::string> overrides;
  trackgym::replay::StartupFill fill;
  CLI::App cli("TrackGym prioritized replay server");
  cli.add_option("--config", config_path, "run config YAML (default: built-in defaults)");
  cli.add_option("--set", overrides, "override a config key, e.g. --set replay.table.max_steps=50000");
  cli.add_flag("--restore", fill.restore, "start from the newest complete checkpoint");
  cli.add_option("--preload", fill.preload_log, "warm start: insert every sequence of this experience log");
  CLI11_PARSE(cli, argc, argv);
  return trackgym::RunMain("trackgym-replay", [&] {
    const auto config = trackgym::LoadConfigOrDefaults<trackgym::run::RunConfig>(config_path, overrides);
    trackgym::InitLogging(config.logging, "trackgym-replay");
    trackgym::replay::ReplayApp app(config, fill);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
