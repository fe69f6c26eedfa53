#include "trackgym/run/run_config.h"

#include "trackgym/common/config_error.h"
#include "trackgym/sim/drone_env.h"

namespace trackgym::run {

void RunConfig::DeriveDefaults() {
  const policy::ModelConfig defaults;
  if (model.width == defaults.width && model.height == defaults.height) {
    model.width = env.camera.width;
    model.height = env.camera.height;
  }
  if (env.observation.range_rate && model.vector_dim == defaults.vector_dim &&
      model.vector_scale == defaults.vector_scale) {
    model.vector_dim = sim::VectorObservationSize(env);
    // m per step: a step forward toward the target (1 m) reads −2.
    model.vector_scale.push_back(0.5);
  }
}

void RunConfig::Validate() const {
  ValidateSection("transport", transport);
  ValidateSection("logging", logging);
  ValidateSection("env", env);
  ValidateSection("model", model);
  ValidateSection("learner", learner);
  ValidateSection("replay", replay);
  ValidateSection("actor", actor);
  ValidateSection("training", training);
  ConfigCheck(learner.burn_in < actor.sequence_length, "learner.burn_in", std::to_string(learner.burn_in),
              "must be below actor.sequence_length (" + std::to_string(actor.sequence_length) +
                  "), or no step is learned");
  ConfigCheck(model.height == env.camera.height, "model.height", std::to_string(model.height),
              "must equal env.camera.height (" + std::to_string(env.camera.height) + ")");
  ConfigCheck(model.width == env.camera.width, "model.width", std::to_string(model.width),
              "must equal env.camera.width (" + std::to_string(env.camera.width) + ")");
  ConfigCheck(model.vector_dim == sim::VectorObservationSize(env), "model.vector_dim",
              std::to_string(model.vector_dim),
              "must equal the environment's vector observation size (" +
                  std::to_string(sim::VectorObservationSize(env)) +
                  (env.observation.range_rate ? ", with" : ", without") + " env.observation.range_rate)");
  ConfigCheck(training.evaluation.level <= env.curriculum.max_level, "training.evaluation.level",
              std::to_string(training.evaluation.level),
              "must not exceed env.curriculum.max_level (" + std::to_string(env.curriculum.max_level) + ")");
  ConfigCheck(model.num_actions == sim::kNumActions, "model.num_actions", std::to_string(model.num_actions),
              "must equal the environment's " + std::to_string(sim::kNumActions) + " actions");
}

ModelContract ModelContractOf(const RunConfig& config) {
  // The network the actors and the learner build: the algorithm decides
  // inputs and LSTM (dqn_cnn: depth frames only, no LSTM).
  const policy::ModelConfig m = ActingModel(config);
  ModelContract c;
  c.height = static_cast<uint32_t>(m.height);
  c.width = static_cast<uint32_t>(m.width);
  c.history_frames = static_cast<uint32_t>(m.frame_stack - 1);
  c.rgb = m.use_rgb;
  c.vector_dim = static_cast<uint32_t>(m.vector_dim);
  c.lstm_size = static_cast<uint32_t>(m.lstm_size);
  c.max_steps = static_cast<uint32_t>(config.actor.sequence_length);
  c.num_actions = static_cast<uint32_t>(m.num_actions);
  return c;
}

policy::ModelConfig ActingModel(const RunConfig& config) {
  return learner::AlgorithmModel(config.model, config.learner);
}

actor::EpisodeConfig EpisodeSections(const RunConfig& config) {
  return {config.env, config.model, config.learner, config.actor};
}

learner::LearnerServiceConfig LearnerSections(const RunConfig& config) {
  learner::LearnerServiceConfig c;
  c.model = config.model;
  c.learner = config.learner;
  c.training = config.training;
  c.curriculum_level = config.env.curriculum.level;
  c.curriculum_max_level = config.env.curriculum.max_level;
  c.sequence_length = config.actor.sequence_length;
  return c;
}

sim::EnvConfig EvaluationEnv(const RunConfig& config) {
  sim::EnvConfig env = config.env;
  if (config.training.evaluation.level >= 0) env.curriculum.level = config.training.evaluation.level;
  return env;
}

}  // namespace trackgym::run
