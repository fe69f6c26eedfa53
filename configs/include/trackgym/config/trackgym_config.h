#pragma once
// TrackGymConfig: the whole configuration of a TrackGym run, one YAML file
// (configs/*.yaml). Each process reads the sections it needs.

#include "trackgym/actor/actor_config.h"
#include "trackgym/common/logging_config.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/transport_config.h"
#include "trackgym/learner/learner_config.h"
#include "trackgym/learner/training_config.h"
#include "trackgym/policy/model_config.h"
#include "trackgym/replay/replay_config.h"
#include "trackgym/sim/env_config.h"

namespace trackgym {

struct TrackGymConfig {
  TransportConfig transport;
  LoggingConfig logging;
  sim::EnvConfig env;
  policy::ModelConfig model;
  learner::LearningConfig learner;
  replay::ReplayConfig replay;
  actor::ActorConfig actor;
  learner::TrainingConfig training;

  template <typename Archive>
  void Serialize(Archive* a) {
    a->Visit("transport", &transport);
    a->Visit("logging", &logging);
    a->Visit("env", &env);
    a->Visit("model", &model);
    a->Visit("learner", &learner);
    a->Visit("replay", &replay);
    a->Visit("actor", &actor);
    a->Visit("training", &training);
  }
  // The network's input size follows env.camera while model.width and
  // model.height are at their defaults (set them only to state the same size).
  void DeriveDefaults();
  // Each section's Validate(), then that the network fits the environment.
  void Validate() const;
};

// The environment a policy trained with `config` is evaluated in: env at
// training.evaluation.level (when set).
sim::EnvConfig EvaluationEnv(const TrackGymConfig& config);

// What the run's learner takes from the replay table: the replay server
// refuses sequences made for another model.
ModelContract ModelContractOf(const TrackGymConfig& config);

}  // namespace trackgym
