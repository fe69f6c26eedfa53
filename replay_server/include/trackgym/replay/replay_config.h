#pragma once
// ReplayConfig: the `replay` section of a run's YAML file.

#include <string>

#include "trackgym/common/status.h"
#include "trackgym/replay/table_config.h"

namespace trackgym::replay {

class Table;

struct ReplayConfig {
  TableConfig table;
  std::string checkpoint_dir;       // empty: no checkpoints
  double checkpoint_period_s = 600; // and one on SIGINT/SIGTERM
  int keep_checkpoints = 2;
  double status_period_s = 1.0;
  int max_credits_per_learner = 8;  // batches prepared ahead per learner
  std::string log_dir;              // experience log of every inserted sequence; empty: off
  int log_segment_mb = 256;

  template <typename A> void Serialize(A* a) {
    a->Visit("table", &table);
    a->Visit("checkpoint_dir", &checkpoint_dir);
    a->Visit("checkpoint_period_s", &checkpoint_period_s);
    a->Visit("keep_checkpoints", &keep_checkpoints);
    a->Visit("status_period_s", &status_period_s);
    a->Visit("max_credits_per_learner", &max_credits_per_learner);
    a->Visit("log_dir", &log_dir);
    a->Visit("log_segment_mb", &log_segment_mb);
  }
  void Validate() const;
};

// The newest checkpoint-N directory in `dir` with a DONE marker; "" if none.
std::string LatestCheckpoint(const std::string& dir);

// Restores `table` from the newest checkpoint of `dir` that restores, skipping
// (with a warning naming it) any that does not; returns its path, or "" when
// there is none (`*refused` ok) or none restores (`*refused` the last error).
std::string RestoreNewestCheckpoint(const std::string& dir, Table* table, Status* refused);

}  // namespace trackgym::replay
