// sim_steps: environment steps per second on one core — physics (ODE at
// 500 Hz, 250 substeps per 0.5 s action), controller and OSMesa rendering, no
// network — for the basic and complex scenes at 45×128 and 90×256, and at
// 45×128 with 4×4 and 6×6 samples per pixel (camera.supersampling).
//
//   LP_NUM_THREADS=0 sim_steps [--steps 2000]

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <random>

#include "trackgym/sim/drone_env.h"

int main(int argc, char** argv) {
  int steps = 2000;
  CLI::App cli("TrackGym environment steps per second");
  cli.add_option("--steps", steps, "steps per configuration")->check(CLI::PositiveNumber);
  CLI11_PARSE(cli, argc, argv);

  std::printf("%-8s %-9s %6s %10s %12s\n", "scene", "camera", "ss", "steps/s", "ms/step");
  struct Camera {
    int width, height, supersampling;
  };
  for (const char* scene : {"basic", "complex"}) {
    for (auto [w, h, ss] : {Camera{128, 45, 1}, Camera{256, 90, 1}, Camera{128, 45, 4}, Camera{128, 45, 6}}) {
      trackgym::sim::EnvConfig config;
      config.scene.kind = scene;
      config.camera.width = w;
      config.camera.height = h;
      config.camera.supersampling = ss;
      trackgym::sim::DroneEnv env(config);
      std::mt19937_64 rng(1);
      uint64_t seed = 0;
      env.Reset(seed++);
      const auto start = std::chrono::steady_clock::now();
      for (int i = 0; i < steps; ++i) {
        const auto r = env.Step(static_cast<int>(rng() % trackgym::sim::kNumActions));
        if (r.terminated || r.truncated) env.Reset(seed++);
      }
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::printf("%-8s %4dx%-4d %6d %10.0f %12.3f\n", scene, h, w, ss, steps / s, 1000 * s / steps);
    }
  }
  return 0;
}
