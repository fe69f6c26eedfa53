#pragma once
// Learner checkpoints for the tests of what reads them (train --init-from,
// eval, the experiment runner), made and read by a real R2d2Learner in
// learner_checkpoints.cc, so that those tests' own translation units do not
// compile LibTorch. Call from one thread.

#include <cstdint>
#include <string>
#include <vector>

#include "trackgym/common/status.h"
#include "trackgym/learner/learner_config.h"
#include "trackgym/policy/model_config.h"

namespace trackgym::testing {

// A new learner's checkpoint (its initial network of `model`) at `path`,
// written as a learner writes them.
Status SaveFreshCheckpoint(const policy::ModelConfig& model, const learner::LearningConfig& learning,
                           const std::string& path);

// The online network's weights (policy::ExportWeights bytes) of the
// checkpoint at `path`, loaded by a learner of `model`.
Status CheckpointOnlineWeights(const policy::ModelConfig& model, const learner::LearningConfig& learning,
                               const std::string& path, std::vector<uint8_t>* bytes);

}  // namespace trackgym::testing
