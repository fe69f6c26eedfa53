#include "trackgym/replay/table_restore.h"

#include <spdlog/spdlog.h>

#include <fstream>
#include <utility>

#include "trackgym/common/checkpoint_directory.h"

namespace trackgym::replay {

std::string LatestCheckpoint(const std::string& dir) { return NewestCheckpoint(dir, kTableCheckpointMarker); }

std::string RestoreNewestCheckpoint(const std::string& dir, Table* table, Status* refused) {
  return LoadNewestCheckpoint(
      dir, kTableCheckpointMarker, [&](const std::string& path) { return table->Restore(path); }, refused);
}

std::optional<uint64_t> LogFrom(const std::string& checkpoint) {
  std::ifstream in(checkpoint + "/" + kLogFromFile);
  uint64_t segment = 0;
  if (!(in >> segment)) return std::nullopt;
  return segment;
}

Status PreloadLog(const std::string& log_dir, const ModelContract& model, Table* table, PreloadReport* report,
                  uint64_t first_segment) {
  return ReadExperienceLog(
      log_dir,
      [&](msg::Sequence&& sequence) {
        if (Status admitted = ValidateSequenceForModel(sequence, model); !admitted.ok()) {
          if (report->refused++ == 0) report->first_refusal = admitted.message();
          return true;
        }
        table->Preload(std::move(sequence));
        ++report->inserted;
        return true;
      },
      &report->log, first_segment);
}

Status ReplayLogAfter(const std::string& checkpoint, const std::string& log_dir, const ModelContract& model,
                      Table* table, PreloadReport* report) {
  const auto from = LogFrom(checkpoint);
  if (!from) return Status::NotFound(checkpoint + " does not say where the experience log was (" + kLogFromFile + ")");
  return PreloadLog(log_dir, model, table, report, *from);
}

namespace {

// What a start-up fill skipped; balances the rate limiter for what it inserted.
void ReportFill(const char* what, const PreloadReport& report, Table* table) {
  for (const auto& p : report.log.problems) spdlog::warn("{}: {}", what, p);
  if (report.log.corrupt > 0 || report.log.torn > 0) {
    spdlog::warn("{}: {} corrupt stretches and {} torn segments skipped", what, report.log.corrupt, report.log.torn);
  }
  if (report.refused > 0) {
    spdlog::warn("{}: {} logged sequences refused, not made for this run's model (first: {})", what, report.refused,
                 report.first_refusal);
  }
  table->BalanceRateLimiter();
}

Status Restore(const ReplayConfig& config, const ModelContract& model, Table* table) {
  Status refused;
  const std::string latest = RestoreNewestCheckpoint(config.checkpoint_dir, table, &refused);
  if (latest.empty()) {
    if (!refused.ok()) {
      return Status::DataLoss("--restore: no checkpoint in " + config.checkpoint_dir + " loads: " + refused.ToString());
    }
    spdlog::warn("--restore: no complete checkpoint in '{}', starting empty", config.checkpoint_dir);
    return Status::Ok();
  }
  spdlog::info("restored {} items from {}", table->stats().items, latest);
  if (config.log_dir.empty()) return Status::Ok();
  PreloadReport report;
  if (Status s = ReplayLogAfter(latest, config.log_dir, model, table, &report); !s.ok()) {
    spdlog::warn("--restore: the experience after the checkpoint is not replayed: {}", s.ToString());
    return Status::Ok();
  }
  ReportFill("--restore: experience log", report, table);
  spdlog::info("replayed {} sequences logged after {}; {} items", report.inserted, latest, table->stats().items);
  return Status::Ok();
}

}  // namespace

Status FillTableAtStartup(const StartupFill& fill, const ReplayConfig& config, const ModelContract& model,
                          Table* table) {
  if (fill.restore) {
    if (Status s = Restore(config, model, table); !s.ok()) return s;
  }
  if (fill.preload_log.empty()) return Status::Ok();
  PreloadReport report;
  if (Status s = PreloadLog(fill.preload_log, model, table, &report); !s.ok()) {
    return Status(s.code(), "--preload: " + s.message());
  }
  ReportFill("--preload", report, table);
  spdlog::info("preloaded {} sequences from {}", report.inserted, fill.preload_log);
  return Status::Ok();
}

}  // namespace trackgym::replay
