#pragma once
// The files of a learner checkpoint directory and their verification, shared
// by the learner (which writes and resumes checkpoints) and LoadPolicy (which
// only reads one). Internal to learner/: not installed.

#include <filesystem>
#include <string>

#include "trackgym/common/status.h"
#include "trackgym/learner/learner_config.h"
#include "trackgym/policy/model_config.h"

namespace trackgym::learner {

inline constexpr const char* kCheckpointManifest = "MANIFEST";
// Every checkpoint has these; one with policy averaging also kAveragedWeights.
inline constexpr const char* kCheckpointFiles[] = {"online.pt", "target.pt", "optimizer.pt", "state.yaml"};
inline constexpr const char* kAveragedWeights = "averaged.pt";

struct CheckpointCounters {
  int64_t updates = 0;
  std::string architecture;
  template <typename A> void Serialize(A* a) {
    a->Visit("updates", &updates);
    a->Visit("architecture", &architecture);
  }
  void Validate() const {}
};

// state.yaml.
struct CheckpointState {
  CheckpointCounters counters;
  policy::ModelConfig model;
  LearningConfig learning;
  template <typename A> void Serialize(A* a) {
    a->Visit("counters", &counters);
    a->Visit("model", &model);
    a->Visit("learning", &learning);
  }
  void Validate() const {
    model.Validate();
    learning.Validate();
  }
};

// The verified state of the checkpoint in `dir`, for a network of shape
// `model` whose policy::ArchitectureSignature is `architecture`: kDataLoss
// when a file the MANIFEST lists is missing, truncated or corrupt, or the
// MANIFEST itself is; kInvalidArgument, naming both shapes, when it holds
// another network. Reads every listed file.
Status ReadCheckpointState(const std::filesystem::path& dir, const std::string& architecture,
                           const policy::ModelConfig& model, CheckpointState* state);

}  // namespace trackgym::learner
