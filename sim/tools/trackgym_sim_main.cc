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
#include <random>

#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/run/preset_path.h"
#include "trackgym/run/run_config.h"
#include "trackgym/sim/drone_env.h"
#include "trackgym/sim/episode_recorder.h"
#include "trackgym/sim/scripted_pursuit.h"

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
  SimApp(const run::RunConfig& config, const Options& options)
      : config_(config), options_(options), env_(config.env), rng_(options.seed) {}

  int run() override {
    int successes = 0, steps_in_successes = 0, done = 0;
    double total_return = 0;
    for (int e = 0; e < options_.episodes && !stop_.stopped(); ++e) {
      const uint64_t seed = options_.seed + static_cast<uint64_t>(e);
      const EpisodeSummary summary = RunEpisode(seed, e);
      ++done;
      total_return += summary.result.info.episode_return;
      if (summary.result.info.termination == Termination::kIntercepted) {
        ++successes;
        steps_in_successes += summary.result.info.step;
      }
      std::printf("episode %d seed %llu: %s after %d steps, return %.1f\n", e,
                  static_cast<unsigned long long>(seed), TerminationName(summary.result.info.termination),
                  summary.result.info.step, summary.result.info.episode_return);
    }
    std::printf("%s policy, %s scene: success %.1f%% (%d/%d), mean interception steps %s, mean return %.1f\n",
                options_.policy.c_str(), config_.env.scene.kind.c_str(),
                done ? 100.0 * successes / done : 0.0, successes, done,
                successes ? std::to_string(steps_in_successes / successes).c_str() : "-",
                done ? total_return / done : 0.0);
    return 0;
  }

  void stop() override { stop_.Stop(); }

 private:
  struct EpisodeSummary {
    StepResult result;
  };

  int ChooseAction() {
    if (options_.policy == "random") return static_cast<int>(rng_() % kNumActions);
    if (options_.policy == "forward") return static_cast<int>(Action::kForward);
    return ScriptedPursuitAction(env_);
  }

  EpisodeSummary RunEpisode(uint64_t seed, int index) {
    EpisodeSummary summary;
    Observation obs = env_.Reset(seed);
    std::optional<EpisodeRecorder> recorder;
    if (!options_.out_dir.empty() && (options_.video || options_.frames)) {
      recorder.emplace(options_.out_dir + "/episode_" + std::to_string(index), config_.env.camera.max_depth,
                       1.0 / config_.env.actions.control_period_s, options_.scale, options_.video, options_.frames);
      recorder->Add(obs, EpisodeRecorder::StartCaption(env_.Measure()), 0);
    }
    while (!stop_.stopped()) {
      const int action = ChooseAction();
      summary.result = env_.Step(action);
      if (recorder) {
        recorder->Add(summary.result.observation, EpisodeRecorder::StepCaption(summary.result, action),
                      summary.result.info.step);
      }
      if (summary.result.terminated || summary.result.truncated) break;
    }
    return summary;
  }

  run::RunConfig config_;
  Options options_;
  DroneEnv env_;
  std::mt19937_64 rng_;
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
  cli.add_option("--policy", o.policy)->check(CLI::IsMember({"scripted", "random", "forward"}));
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
    trackgym::sim::SimApp app(config, o);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
