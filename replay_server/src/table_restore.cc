#include "trackgym/replay/table_restore.h"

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

}  // namespace trackgym::replay
