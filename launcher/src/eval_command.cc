#include "trackgym/launcher/eval_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/run/preset_path.h"
#include "trackgym/launcher/checkpoint_paths.h"
#include "trackgym/launcher/policy_evaluation.h"
#include "trackgym/learner/load_policy.h"

namespace trackgym::launcher {

namespace {

// The preset's task — scene, target, curriculum, time limit, geofence, start
// and the level its checkpoints are judged on — flown by the run's agent:
// its drone, controller, actions, camera (the network's input) and reward
// (so that returns compare with the run's own).
void UseTaskOf(const run::RunConfig& preset, run::RunConfig* evaluated) {
  evaluated->env.scene = preset.env.scene;
  evaluated->env.target = preset.env.target;
  evaluated->env.curriculum = preset.env.curriculum;
  evaluated->env.max_steps = preset.env.max_steps;
  evaluated->env.geofence = preset.env.geofence;
  evaluated->env.start_altitude = preset.env.start_altitude;
  evaluated->training.evaluation.level = preset.training.evaluation.level;
}

}  // namespace

EvalCommand::EvalCommand(const EvalOptions& options)
    : options_(options), checkpoint_(ResolveCheckpoint(options.checkpoint)) {
  config_ = LoadConfig<run::RunConfig>(
      options.config_path.empty() ? FindRunConfig(checkpoint_) : options.config_path, options.overrides);
  if (!options.env.empty()) {
    UseTaskOf(LoadConfig<run::RunConfig>(run::ResolvePreset(options.env, "--env"), options.overrides), &config_);
  }
  config_.env = EvaluationEnv(config_);
  if (options.level >= 0) config_.env.curriculum.level = std::min(options.level, config_.env.curriculum.max_level);
}

int EvalCommand::run() {
  learner::LoadedPolicy policy;
  const auto load = [&](const std::string& path) {
    return learner::LoadPolicy(path, run::ActingModel(config_), options_.seed, &policy);
  };
  const std::string dir = CheckpointDirOf(options_.checkpoint);
  Status loaded;
  if (dir.empty()) {
    loaded = load(checkpoint_);
  } else {
    const std::string path = LoadNewestCheckpoint(dir, "MANIFEST", load, &loaded);
    if (!path.empty()) {
      checkpoint_ = path;
      loaded = Status::Ok();
    }
  }
  if (!loaded.ok()) {
    std::fprintf(stderr, "trackgym eval: %s: %s\n", checkpoint_.c_str(), loaded.ToString().c_str());
    return 1;
  }
  EvaluationOptions evaluation;
  evaluation.episodes = options_.episodes;
  evaluation.seed = options_.seed;
  evaluation.epsilon = options_.epsilon;
  evaluation.record_dir = options_.record;
  evaluation.record_frames = options_.frames;
  const sim::EpisodeTally r = EvaluatePolicy(config_.env, run::ActingModel(config_), policy.policy.get(), evaluation,
                                            [this] { return !stop_.stopped(); });
  if (r.episodes == 0) return 1;
  std::printf("checkpoint %s (update %lld), %s scene, curriculum level %d, %d episodes, epsilon %.2f\n",
              checkpoint_.c_str(), static_cast<long long>(policy.updates), config_.env.scene.kind.c_str(),
              config_.env.curriculum.level, r.episodes, options_.epsilon);
  std::printf("| algorithm | success %% | mean interception steps | mean reward |\n");
  std::printf("|---|---|---|---|\n");
  std::printf("| %s | %.1f | %s | %.1f |\n", config_.learner.algorithm.c_str(), 100.0 * r.success_rate(),
              r.successes() ? std::to_string(std::lround(r.mean_interception_steps())).c_str() : "-",
              r.mean_return());
  std::string endings;
  for (uint8_t t = 1; t <= kMaxTermination; ++t) {
    const auto how = static_cast<Termination>(t);
    endings += std::string(endings.empty() ? "" : ", ") + TerminationName(how) + " " + std::to_string(r.ended(how));
  }
  std::printf("episodes ended by: %s\n", endings.c_str());
  return 0;
}

}  // namespace trackgym::launcher
