#pragma once
// ReplayConfig: the `replay` section of a run's YAML file.

#include <cstdint>
#include <string>

#include "trackgym/replay/table_config.h"

namespace trackgym::replay {

struct ReplayConfig {
  TableConfig table;
  std::string checkpoint_dir;       // empty: no checkpoints
  double checkpoint_period_s = 600; // and one on SIGINT/SIGTERM
  int keep_checkpoints = 2;
  double status_period_s = 1.0;
  int max_credits_per_learner = 8;  // batches prepared ahead per learner
  std::string log_dir;              // experience log of every inserted sequence; empty: off
  int log_segment_mb = 256;
  // Delete the log segments that every kept checkpoint already holds: the log
  // then only bridges the newest checkpoints to now (trackgym train's default).
  bool log_prune = false;
  // An experience log fed into the table as if it were actors (LogFeeder):
  // at the rate limiter's pace, `feed_epochs` times over (0: until the run
  // ends); beside live actors or instead of them. Empty: none.
  std::string feed_log_dir;
  int feed_epochs = 0;

  template <typename A> void Serialize(A* a) {
    a->Visit("table", &table);
    a->Visit("checkpoint_dir", &checkpoint_dir);
    a->Visit("checkpoint_period_s", &checkpoint_period_s);
    a->Visit("keep_checkpoints", &keep_checkpoints);
    a->Visit("status_period_s", &status_period_s);
    a->Visit("max_credits_per_learner", &max_credits_per_learner);
    a->Visit("log_dir", &log_dir);
    a->Visit("log_segment_mb", &log_segment_mb);
    a->Visit("log_prune", &log_prune);
    a->Visit("feed_log_dir", &feed_log_dir);
    a->Visit("feed_epochs", &feed_epochs);
  }
  void Validate() const;
};

}  // namespace trackgym::replay
