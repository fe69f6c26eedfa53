#pragma once
// EpisodeConfig: the sections of a run's config (run::RunConfig) an actor's
// episodes follow — the environment, the network and the learning settings
// its sequences are cut for (γ, η, burn-in), and the actor's own. Plain data.

#include "trackgym/actor/actor_config.h"
#include "trackgym/learner/learner_config.h"
#include "trackgym/policy/model_config.h"
#include "trackgym/sim/env_config.h"

namespace trackgym::actor {

struct EpisodeConfig {
  sim::EnvConfig env;
  policy::ModelConfig model;        // as configured; the algorithm preset is applied by the actor
  learner::LearningConfig learner;  // the algorithm, γ, η and burn-in
  ActorConfig actor;
};

}  // namespace trackgym::actor
