// actor_steps: what one actor does per env step without DDS — environment
// step, observation encoding (uint16 depth, zstd), frame stack, Q-network
// act (1 thread), sequence building — in env steps/s. The yardstick for the
// actor process (the same EpisodeRunner loop)'s own env_steps_per_s (goal: the process reaches ≥ 80% of
// this when the learner does not hold it back; docs/training.md).
//
//   actor_steps --config configs/basic.yaml [--steps 3000] [--epsilon 0.4]

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>

#include "trackgym/actor/episode_runner.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/policy/libtorch_settings.h"
#include "trackgym/run/run_config.h"

int main(int argc, char** argv) {
  std::string config_path = "configs/basic.yaml";
  int steps = 3000;
  double epsilon = 0.4;
  CLI::App cli("TrackGym actor loop without DDS, env steps per second");
  cli.add_option("--config", config_path, "run config YAML")->capture_default_str();
  cli.add_option("--steps", steps)->check(CLI::PositiveNumber);
  cli.add_option("--epsilon", epsilon)->check(CLI::Range(0.0, 1.0));
  CLI11_PARSE(cli, argc, argv);
  using namespace trackgym;
  const auto config = LoadConfig<run::RunConfig>(config_path, {});
  trackgym::policy::SetComputeThreads(1);
  actor::EpisodeRunner runner(run::EpisodeSections(config), 0, 1);
  size_t sequences = 0;
  actor::EpisodeHooks hooks;
  hooks.publish = [&](std::vector<msg::Sequence>&& completed) {
    sequences += completed.size();
    return true;
  };
  hooks.keep_going = [&] { return runner.env_steps() < steps; };
  int episodes = 0;
  const auto start = std::chrono::steady_clock::now();
  while (runner.env_steps() < steps) {
    (void)runner.Run(static_cast<uint64_t>(episodes), static_cast<uint64_t>(episodes), epsilon, hooks);
    ++episodes;
  }
  const int64_t done = runner.env_steps();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%s, %dx%d, epsilon %.2f: %lld env steps in %.2f s = %.0f steps/s (%.2f ms/step), %d episodes, %zu sequences\n",
              config_path.c_str(), config.env.camera.width, config.env.camera.height, epsilon, static_cast<long long>(done), s,
              static_cast<double>(done) / s, 1000 * s / static_cast<double>(done), episodes, sequences);
  return 0;
}
