#include "trackgym/learner/training_config.h"

#include "trackgym/common/config_error.h"

namespace trackgym::learner {

void CurriculumSchedule::Validate() const {
  ConfigCheck(success_threshold > 0 && success_threshold <= 1, "success_threshold",
              std::to_string(success_threshold), "must be in (0, 1]");
  ConfigCheck(window >= 1, "window", std::to_string(window), "must be >= 1");
  for (size_t i = 0; i < raise_by_episodes.size(); ++i) {
    ConfigCheck(raise_by_episodes[i] >= 1 && (i == 0 || raise_by_episodes[i] > raise_by_episodes[i - 1]),
                "raise_by_episodes", std::to_string(raise_by_episodes[i]), "must be ascending episode counts >= 1");
  }
}

void EvaluationSchedule::Validate() const {
  ConfigCheck(episodes >= 0 && episodes <= 100000, "episodes", std::to_string(episodes), "must be in [0, 100000]");
  ConfigCheck(level >= -1, "level", std::to_string(level), "must be >= 0, or -1 for env.curriculum.level");
}

void TrainingConfig::Validate() const {
  ConfigCheck(batch_size >= 1 && batch_size <= 4096, "batch_size", std::to_string(batch_size),
              "must be in [1, 4096]");
  ConfigCheck(prefetch_batches >= 1 && prefetch_batches <= 64, "prefetch_batches",
              std::to_string(prefetch_batches), "must be in [1, 64]");
  ConfigCheck(weights_period >= 1, "weights_period", std::to_string(weights_period), "must be >= 1");
  ConfigCheck(weights_dtype == "float32" || weights_dtype == "float16", "weights_dtype", weights_dtype,
              "must be float32 or float16");
  ConfigCheck(checkpoint_period_s > 0, "checkpoint_period_s", std::to_string(checkpoint_period_s), "must be > 0");
  ConfigCheck(keep_checkpoints >= 1, "keep_checkpoints", std::to_string(keep_checkpoints), "must be >= 1");
  ConfigCheck(max_updates >= 0, "max_updates", std::to_string(max_updates), "must be >= 0");
  ConfigCheck(max_episodes >= 0, "max_episodes", std::to_string(max_episodes), "must be >= 0 (0: no limit)");
  for (size_t i = 0; i < checkpoint_at_episodes.size(); ++i) {
    const int64_t mark = checkpoint_at_episodes[i];
    const std::string key = "checkpoint_at_episodes";
    ConfigCheck(mark >= 1, key, std::to_string(mark), "episode counts must be >= 1");
    ConfigCheck(i == 0 || mark > checkpoint_at_episodes[i - 1], key, std::to_string(mark),
                "episode counts must be ascending");
    ConfigCheck(max_episodes == 0 || mark <= max_episodes, key, std::to_string(mark),
                "is above max_episodes (" + std::to_string(max_episodes) + "): the run ends before it");
  }
  ConfigCheck(status_period_s > 0, "status_period_s", std::to_string(status_period_s), "must be > 0");
  ValidateSection("curriculum", curriculum);
  ValidateSection("evaluation", evaluation);
}

}  // namespace trackgym::learner
