#include "trackgym/learner/training_state.h"

#include <filesystem>
#include <stdexcept>

#include "trackgym/common/config_error.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/durable_file.h"

namespace trackgym::learner {

void TrainingState::Validate() const {
  ConfigCheck(curriculum_level >= 0, "curriculum_level", std::to_string(curriculum_level), "must be >= 0");
  ConfigCheck(episodes >= 0, "episodes", std::to_string(episodes), "must be >= 0");
  ConfigCheck(train_seconds >= 0, "train_seconds", std::to_string(train_seconds), "must be >= 0");
}

std::string TrainingStatePath(const std::string& run_dir) { return run_dir + "/training_state.yaml"; }

Status ReadTrainingState(const std::string& run_dir, TrainingState* state) {
  const std::string path = TrainingStatePath(run_dir);
  if (!std::filesystem::exists(path)) return Status::NotFound(path + ": no training state");
  try {
    *state = LoadConfig<TrainingState>(path);
  } catch (const std::exception& e) {
    return Status::InvalidArgument(e.what());
  }
  return Status::Ok();
}

Status WriteTrainingState(const std::string& run_dir, const TrainingState& state) {
  return ReplaceFileAtomically(TrainingStatePath(run_dir), ConfigToYaml(state));
}

}  // namespace trackgym::learner
