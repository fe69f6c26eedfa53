#include "trackgym/replay/replay_config.h"

#include <string>

#include "trackgym/common/config_error.h"

namespace trackgym::replay {

void ReplayConfig::Validate() const {
  ValidateSection("table", table);
  ConfigCheck(checkpoint_period_s > 0, "checkpoint_period_s", std::to_string(checkpoint_period_s), "must be > 0");
  ConfigCheck(keep_checkpoints >= 1, "keep_checkpoints", std::to_string(keep_checkpoints), "must be >= 1");
  ConfigCheck(status_period_s > 0, "status_period_s", std::to_string(status_period_s), "must be > 0");
  ConfigCheck(max_credits_per_learner >= 1 && max_credits_per_learner <= 64, "max_credits_per_learner",
              std::to_string(max_credits_per_learner), "must be in [1, 64]");
  ConfigCheck(log_segment_mb >= 1, "log_segment_mb", std::to_string(log_segment_mb), "must be >= 1");
  ConfigCheck(feed_epochs >= 0, "feed_epochs", std::to_string(feed_epochs), "must be >= 0 (0: until the run ends)");
}

}  // namespace trackgym::replay
