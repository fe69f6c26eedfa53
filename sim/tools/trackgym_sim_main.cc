// trackgym-sim: runs episodes of the environment with a random, a constant-forward or a scripted
// pursuit policy, prints each episode's outcome and the success rate, and can
// write PNG frames and a video (RGB | depth, with distance, reward and action
// overlaid) for a person to look at.
//
//   trackgym-sim --config configs/basic.yaml --policy scripted --episodes 100
//   trackgym-sim --config configs/complex.yaml --episodes 1 --out runs/sim --video --frames

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <optional>

#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/run/preset_path.h"
#include "trackgym/run/run_config.h"
#include "trackgym/sim/baseline_policy.h"
#include "trackgym/sim/drone_env.h"
#include "trackgym/sim/episode_recorder.h"
#include "trackgym/sim/episode_tally.h"

namespace trackgym::sim {
namespace {

struct Options {
  std::string config_path;
  std::vector<std::string> overrides;
  std::string policy = "scripted";
  int episodes = 10;
  uint64_t seed = 0;
  std::string out_dir;
  bool video = false;
  bool frames = false;
  int scale = 4;
};

class SimApp : public Application {
 public:
  SimApp(const run::RunConfig& config, const Options& options, BaselineKind policy)
      : config_(config), options_(options), env_(config.env), policy_(policy, options.seed) {}

  int run() override {
    EpisodeTally tally;
    for (int e = 0; e < options_.episodes && !stop_.stopped(); ++e) {
      const uint64_t seed = options_.seed + static_cast<uint64_t>(e);
      const StepInfo last = RunEpisode(seed, e);
      tally.Add(last);
      std::printf("episode %d seed %llu: %s after %d steps, return %.1f\n", e, static_cast<unsigned long long>(seed),
                  TerminationName(last.termination), last.step, last.episode_return);
    }
    std::printf("%s policy, %s scene: success %.1f%% (%d/%d), mean interception steps %s, mean return %.1f\n",
                options_.policy.c_str(), config_.env.scene.kind.c_str(), 100.0 * tally.success_rate(),
                tally.successes(), tally.episodes,
                tally.successes() ? std::to_string(static_cast<int>(tally.mean_interception_steps())).c_str() : "-",
                tally.mean_return());
    return 0;
  }

  void stop() override { stop_.Stop(); }

 private:
  // The last step's info; an episode cut short by stop() is reported as it stood.
  StepInfo RunEpisode(uint64_t seed, int index) {
    Observation obs = env_.Reset(seed);
    std::optional<EpisodeRecorder> recorder;
    if (!options_.out_dir.empty() && (options_.video || options_.frames)) {
      recorder.emplace(options_.out_dir + "/episode_" + std::to_string(index), config_.env.camera.max_depth,
                       1.0 / config_.env.actions.control_period_s, options_.scale, options_.video, options_.frames);
      recorder->Add(obs, EpisodeRecorder::StartCaption(env_.Measure()), 0);
    }
    StepResult result;
    while (!stop_.stopped()) {
      const int action = policy_.Choose(env_);
      result = env_.Step(action);
      if (recorder) recorder->Add(result.observation, EpisodeRecorder::StepCaption(result, action), result.info.step);
      if (result.terminated || result.truncated) break;
    }
    return result.info;
  }

  run::RunConfig config_;
  Options options_;
  DroneEnv env_;
  BaselinePolicy policy_;
  StopToken stop_;
};

}  // namespace
}  // namespace trackgym::sim

int main(int argc, char** argv) {
  trackgym::BlockShutdownSignals();
  trackgym::sim::Options o;
  int level = -1;
  CLI::App cli("Run TrackGym environment episodes with a random or scripted policy");
  // A later occurrence wins, so wrappers (deploy/run.sh) can set defaults.
  cli.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  cli.add_option("--config", o.config_path, "run config: a preset name (basic, complex, complex_indoor) or a YAML file (default: built-in defaults)");
  cli.add_option("--set", o.overrides, "override a config key: --set env.scene.kind=complex")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cli.add_option("--policy", o.policy, "a baseline: scripted (privileged pursuit), random or forward")
      ->check(CLI::IsMember({"scripted", "random", "forward"}));
  cli.add_option("--episodes", o.episodes)->check(CLI::PositiveNumber);
  cli.add_option("--seed", o.seed, "seed of the first episode (then +1 per episode)");
  cli.add_option("--level", level, "curriculum level");
  cli.add_option("--out", o.out_dir, "directory for PNG frames and videos");
  cli.add_flag("--video", o.video, "write episode_N/episode.avi (MJPG)");
  cli.add_flag("--frames", o.frames, "write episode_N/frame_NNN.png");
  cli.add_option("--scale", o.scale, "image upscaling in outputs")->check(CLI::Range(1, 16));
  CLI11_PARSE(cli, argc, argv);
  return trackgym::RunMain("trackgym-sim", [&] {
    auto config = trackgym::LoadConfigOrDefaults<trackgym::run::RunConfig>(
        o.config_path.empty() ? "" : trackgym::run::ResolvePreset(o.config_path, "--config"), o.overrides);
    if (level >= 0) config.env.curriculum.level = std::min(level, config.env.curriculum.max_level);
    trackgym::InitLogging(config.logging, "trackgym-sim");
    trackgym::sim::SimApp app(config, o, *trackgym::sim::ParseBaselineKind(o.policy));
    return trackgym::RunUntilShutdownSignal(app);
  });
}
