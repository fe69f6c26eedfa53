#pragma once
// RunConfig: the whole configuration of a TrackGym run, one YAML file
// (configs/*.yaml): the composition of every component's own section. Each
// process reads the sections it needs; the components' libraries take their
// sections, not this.

#include "trackgym/actor/actor_config.h"
#include "trackgym/actor/episode_config.h"
#include "trackgym/common/logging_config.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/transport_config.h"
#include "trackgym/learner/learner_config.h"
#include "trackgym/learner/learner_service_config.h"
#include "trackgym/learner/training_config.h"
#include "trackgym/policy/model_config.h"
#include "trackgym/replay/replay_config.h"
#include "trackgym/sim/env_config.h"

namespace trackgym::run {

struct RunConfig {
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
  // model.height are at their defaults (set them only to state the same size),
  // and env.observation.range_rate while model.vector_dim and vector_scale are.
  void DeriveDefaults();
  // Each section's Validate(), then that the network fits the environment.
  void Validate() const;
};

// The network the run's actors act with and its learner trains:
// config.model after the algorithm preset (learner::AlgorithmModel).
policy::ModelConfig ActingModel(const RunConfig& config);

// The sections an actor (EpisodeRunner, ActorService) takes.
actor::EpisodeConfig EpisodeSections(const RunConfig& config);

// The sections the learner process (LearnerService) takes.
learner::LearnerServiceConfig LearnerSections(const RunConfig& config);

// The environment a policy trained with `config` is evaluated in: env at
// training.evaluation.level (when set).
sim::EnvConfig EvaluationEnv(const RunConfig& config);

// What the run's learner takes from the replay table: the replay server
// refuses sequences made for another model.
ModelContract ModelContractOf(const RunConfig& config);

}  // namespace trackgym::run
