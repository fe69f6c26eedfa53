#include "learner_checkpoints.h"

#include "trackgym/learner/r2d2_learner.h"
#include "trackgym/policy/network_weights.h"

namespace trackgym::testing {

Status SaveFreshCheckpoint(const policy::ModelConfig& model, const learner::LearningConfig& learning,
                           const std::string& path) {
  learner::R2d2Learner learner(model, learning);
  return learner.SaveCheckpoint(path);
}

Status CheckpointOnlineWeights(const policy::ModelConfig& model, const learner::LearningConfig& learning,
                               const std::string& path, std::vector<uint8_t>* bytes) {
  learner::R2d2Learner learner(model, learning);
  if (Status s = learner.LoadCheckpoint(path); !s.ok()) return s;
  *bytes = policy::ExportWeights(learner.online()).bytes;
  return Status::Ok();
}

}  // namespace trackgym::testing
