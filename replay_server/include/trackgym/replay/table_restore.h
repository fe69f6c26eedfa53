#pragma once
// Filling a replay table at start-up: from its newest checkpoint, then from
// the experience log written after it, or from any log (--preload). Every
// logged sequence passes the same admission as live experience
// (ValidateSequenceForModel): a log of another model's run is refused record
// by record, never inserted. Call before the table is served; blocking file I/O.

#include <cstdint>
#include <optional>
#include <string>

#include "trackgym/common/message_validation.h"
#include "trackgym/common/status.h"
#include "trackgym/replay/experience_log.h"
#include "trackgym/replay/replay_config.h"
#include "trackgym/replay/table.h"

namespace trackgym::replay {

// Table::Checkpoint() writes this file last: a checkpoint without it is incomplete.
inline constexpr char kTableCheckpointMarker[] = "DONE";
// In a replay checkpoint: the number of the first experience-log segment
// written after it.
inline constexpr char kLogFromFile[] = "LOG_FROM";

// The newest complete checkpoint-N directory in `dir`; "" if none.
std::string LatestCheckpoint(const std::string& dir);

// Restores `table` from the newest checkpoint of `dir` that restores, skipping
// (with a warning naming it) any that does not; returns its path, or "" when
// there is none (`*refused` ok) or none restores (`*refused` the last error).
std::string RestoreNewestCheckpoint(const std::string& dir, Table* table, Status* refused);

// The checkpoint's LOG_FROM, or nullopt when it has none.
std::optional<uint64_t> LogFrom(const std::string& checkpoint);

struct PreloadReport {
  LogReadReport log;         // what the log held
  uint64_t inserted = 0;     // sequences preloaded
  uint64_t refused = 0;      // good records the table does not admit
  std::string first_refusal; // why the first of them was refused
};

// Preloads into `table` every sequence of `log_dir` (segments numbered
// `first_segment` or later) that ValidateSequenceForModel(`model`) admits.
// Missing log: kNotFound.
Status PreloadLog(const std::string& log_dir, const ModelContract& model, Table* table, PreloadReport* report,
                  uint64_t first_segment = 0);

// PreloadLog of what `log_dir` holds from `checkpoint`'s LOG_FROM on. kNotFound
// when the checkpoint has no LOG_FROM or there is no log.
Status ReplayLogAfter(const std::string& checkpoint, const std::string& log_dir, const ModelContract& model,
                      Table* table, PreloadReport* report);

// What a replay server's table starts from (trackgym-replay --restore, --preload).
struct StartupFill {
  bool restore = false;     // the newest complete checkpoint of checkpoint_dir, then the log written after it
  std::string preload_log;  // then every sequence of this experience log; "": none
};

// Fills `table` as `fill` says, logging what it restored, replayed, skipped
// and refused, and balances the rate limiter for what it inserted. No
// complete checkpoint: a warning and an empty start; a log after the
// checkpoint that cannot be read: a warning, the checkpoint alone.
// Errors: kDataLoss when checkpoints exist but none restores; the preload's
// error when its log cannot be read (kNotFound when missing).
Status FillTableAtStartup(const StartupFill& fill, const ReplayConfig& config, const ModelContract& model,
                          Table* table);

}  // namespace trackgym::replay
