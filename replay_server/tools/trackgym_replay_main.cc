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
#include "trackgym/common/message_validation.h"
#include "trackgym/run/run_config.h"
#include "trackgym/replay/replay_service.h"
#include "trackgym/replay/table_restore.h"

namespace trackgym::replay {
namespace {

class ReplayApp : public Application {
 public:
  ReplayApp(const run::RunConfig& config, bool restore, const std::string& preload)
      : model_(run::ModelContractOf(config)),
        table_(config.replay.table),
        participant_(std::make_shared<DdsParticipant>(config.transport, "trackgym-replay", SecurityRole::kReplay)) {
    if (restore) {
      const std::string& dir = config.replay.checkpoint_dir;
      Status refused;
      const std::string latest = RestoreNewestCheckpoint(dir, &table_, &refused);
      if (!latest.empty()) {
        spdlog::info("restored {} items from {}", table_.stats().items, latest);
        if (!config.replay.log_dir.empty()) ReplayLog(latest, config.replay.log_dir);
      } else if (refused.ok()) {
        spdlog::warn("--restore: no complete checkpoint in '{}', starting empty", dir);
      } else {
        throw std::runtime_error("--restore: no checkpoint in " + dir + " loads: " + refused.ToString());
      }
    }
    if (!preload.empty()) {
      PreloadReport report;
      if (Status s = PreloadLog(preload, model_, &table_, &report); !s.ok()) {
        throw std::runtime_error("--preload: " + s.ToString());
      }
      Report("--preload", report);
      spdlog::info("preloaded {} sequences from {}", report.inserted, preload);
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
  // What arrived after the checkpoint, from the experience log.
  void ReplayLog(const std::string& checkpoint, const std::string& log_dir) {
    PreloadReport report;
    if (Status s = ReplayLogAfter(checkpoint, log_dir, model_, &table_, &report); !s.ok()) {
      spdlog::warn("--restore: the experience after the checkpoint is not replayed: {}", s.ToString());
      return;
    }
    Report("--restore: experience log", report);
    spdlog::info("replayed {} sequences logged after {}; {} items", report.inserted, checkpoint,
                 table_.stats().items);
  }

  // What a preload skipped; balances the rate limiter for what it inserted.
  void Report(const char* what, const PreloadReport& report) {
    for (const auto& p : report.log.problems) spdlog::warn("{}: {}", what, p);
    if (report.log.corrupt > 0 || report.log.torn > 0) {
      spdlog::warn("{}: {} corrupt stretches and {} torn segments skipped", what, report.log.corrupt, report.log.torn);
    }
    if (report.refused > 0) {
      spdlog::warn("{}: {} logged sequences refused, not made for this run's model (first: {})", what,
                   report.refused, report.first_refusal);
    }
    table_.BalanceRateLimiter();
  }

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
  bool restore = false;
  std::string preload;
  CLI::App cli("TrackGym prioritized replay server");
  cli.add_option("--config", config_path, "run config YAML (default: built-in defaults)");
  cli.add_option("--set", overrides, "override a config key, e.g. --set replay.table.max_steps=50000");
  cli.add_flag("--restore", restore, "start from the newest complete checkpoint");
  cli.add_option("--preload", preload, "warm start: insert every sequence of this experience log");
  CLI11_PARSE(cli, argc, argv);
  return trackgym::RunMain("trackgym-replay", [&] {
    const auto config = trackgym::LoadConfigOrDefaults<trackgym::run::RunConfig>(config_path, overrides);
    trackgym::InitLogging(config.logging, "trackgym-replay");
    trackgym::replay::ReplayApp app(config, restore, preload);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
