#pragma once
// TrainingState: what a resumed run needs besides the learner checkpoint,
// and what it cost so far. The learner writes it (training_state.yaml in the
// run directory) beside every checkpoint; a resumed learner reads it, and
// the experiment runner reads a finished run's training time from it.

#include <cstdint>
#include <string>

#include "trackgym/common/status.h"

namespace trackgym::learner {

struct TrainingState {
  int curriculum_level = 0;
  int64_t episodes = 0;  // ended episodes of all actors, the count episode marks follow
  // Wall-clock seconds of training up to the newest checkpoint, summed over
  // every learner process of the run: a resumed run adds its own to the
  // time its checkpoint was written at, so the work lost with a killed
  // process after its last checkpoint is not counted.
  double train_seconds = 0;
  template <typename A> void Serialize(A* a) {
    a->Visit("curriculum_level", &curriculum_level);
    a->Visit("episodes", &episodes);
    a->Visit("train_seconds", &train_seconds);
  }
  void Validate() const;
};

// RUN_DIR/training_state.yaml.
std::string TrainingStatePath(const std::string& run_dir);
// kNotFound without the file; kInvalidArgument when it does not parse.
Status ReadTrainingState(const std::string& run_dir, TrainingState* state);
// Atomically (never half-written).
Status WriteTrainingState(const std::string& run_dir, const TrainingState& state);

}  // namespace trackgym::learner
