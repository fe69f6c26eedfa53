#pragma once
// LearnerServiceConfig: the sections of a run's config (run::RunConfig) the
// learner process follows. Plain data; no LibTorch.

#include "trackgym/learner/learner_config.h"
#include "trackgym/learner/training_config.h"
#include "trackgym/policy/model_config.h"

namespace trackgym::learner {

// The sections of a run's config (run::RunConfig) the learner process follows.
struct LearnerServiceConfig {
  policy::ModelConfig model;
  LearningConfig learner;
  TrainingConfig training;
  int curriculum_level = 0;      // env.curriculum.level: where the curriculum starts
  int curriculum_max_level = 0;  // env.curriculum.max_level
  int sequence_length = 12;      // actor.sequence_length: the steps of a sampled sequence
};

}  // namespace trackgym::learner
