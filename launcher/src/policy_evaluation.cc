#include "trackgym/launcher/policy_evaluation.h"

#include <optional>

#include "trackgym/actor/frame_history.h"
#include "trackgym/actor/observation_encoder.h"
#include "trackgym/policy/acting_policy.h"
#include "trackgym/sim/drone_env.h"
#include "trackgym/sim/episode_recorder.h"

namespace trackgym::launcher {

sim::EpisodeTally EvaluatePolicy(const sim::EnvConfig& env_config, const policy::ModelConfig& model,
                                policy::ActingPolicy* policy, const EvaluationOptions& options,
                                const std::function<bool()>& keep_going) {
  sim::DroneEnv env(env_config);
  actor::ObservationEncoder encoder(env_config.camera.max_depth, model.use_rgb, 1);
  actor::FrameHistory history(model);
  sim::EpisodeTally result;
  for (int e = 0; e < options.episodes; ++e) {
    sim::Observation obs = env.Reset(options.seed + static_cast<uint64_t>(e));
    std::optional<sim::EpisodeRecorder> recorder;
    if (!options.record_dir.empty()) {
      recorder.emplace(options.record_dir + "/episode_" + std::to_string(e), env_config.camera.max_depth,
                       1.0 / env_config.actions.control_period_s, 4, true, options.record_frames);
      recorder->Add(obs, sim::EpisodeRecorder::StartCaption(env.Measure()), 0);
    }
    history.Reset(encoder.Quantize(obs));
    policy::RecurrentState state = policy->InitialState();
    sim::StepResult step;
    do {
      if (!keep_going()) return result;
      policy::ActResult act = policy->Act(history.Input(), state, options.epsilon);
      step = env.Step(act.action);
      if (recorder) recorder->Add(step.observation, sim::EpisodeRecorder::StepCaption(step, act.action), step.info.step);
      history.Push(encoder.Quantize(step.observation));
      state = act.state;
    } while (!step.terminated && !step.truncated);
    result.Add(step.info);
  }
  return result;
}

}  // namespace trackgym::launcher
