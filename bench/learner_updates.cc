// learner_updates: the learning core's speed on this machine.
//  - full R2D2 updates (burn-in, target net, n-step double-Q targets, IS
//    weights, priorities, clipping, Adam) on batch 32 × sequence length,
//    2 intra-op threads: updates/s and trained steps/s;
//  - a bare LibTorch forward + backward + Adam of the same network on the
//    same input, and the ratio full / bare;
//  - acting latency: one observation, batch 1, 1 thread.
//
//   learner_updates [--sequence 8] [--burn-in 2] [--updates 3] [--batch 32] [--config configs/basic.yaml]

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <optional>

#include "trackgym/config/trackgym_config.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/learner/acting_policy.h"
#include "trackgym/learner/r2d2_learner.h"

namespace {

using namespace trackgym::learner;
using Clock = std::chrono::steady_clock;

TrainingBatch MakeBatch(const ModelConfig& m, int64_t b, int64_t t) {
  TrainingBatch batch;
  batch.observations.depth = torch::rand({b, t + m.frame_stack, m.height, m.width});
  batch.observations.rgb = torch::rand({b, t + m.frame_stack, 3, m.height, m.width});
  batch.observations.vector = torch::randn({b, t + 1, m.vector_dim});
  batch.actions = torch::randint(m.num_actions, {b, t}, torch::kLong);
  batch.rewards = torch::randn({b, t});
  batch.discounts = torch::ones({b, t});
  batch.ends = torch::zeros({b, t});
  batch.mask = torch::ones({b, t});
  batch.initial_state = {torch::zeros({b, m.lstm_size}), torch::zeros({b, m.lstm_size})};
  batch.is_weights = torch::rand({b});
  return batch;
}

template <typename F>
double SecondsPerCall(int calls, F&& f) {
  f();  // warm-up (allocations, oneDNN primitive caches)
  const auto start = Clock::now();
  for (int i = 0; i < calls; ++i) f();
  return std::chrono::duration<double>(Clock::now() - start).count() / calls;
}

}  // namespace

int main(int argc, char** argv) {
  int sequence = 8, burn_in = 2, updates = 3, batch_size = 32, threads = 2;
  std::string config_path;
  CLI::App cli("TrackGym learner speed");
  cli.add_option("--config", config_path, "measure this run config's model and learner (its own resolution only)");
  cli.add_option("--sequence", sequence, "steps per sequence, burn-in included");
  cli.add_option("--burn-in", burn_in);
  cli.add_option("--updates", updates, "timed updates per row")->check(CLI::PositiveNumber);
  cli.add_option("--batch", batch_size)->check(CLI::PositiveNumber);
  cli.add_option("--threads", threads, "intra-op threads for learning")->check(CLI::PositiveNumber);
  CLI11_PARSE(cli, argc, argv);

  std::printf("batch %d x %d steps (burn-in %d), %d threads for learning, 1 for acting\n", batch_size,
              sequence, burn_in, threads);
  std::printf("%-8s %9s %10s %12s %12s %8s %11s\n", "input", "params", "update s", "updates/s", "steps/s",
              "bare s", "full/bare");
  std::optional<trackgym::TrackGymConfig> run;
  if (!config_path.empty()) run = trackgym::LoadConfig<trackgym::TrackGymConfig>(config_path, {});
  std::vector<std::pair<int, int>> sizes{{45, 128}, {90, 256}};
  if (run) sizes = {{run->model.height, run->model.width}};
  for (auto [h, w] : sizes) {
    ModelConfig model = run ? run->model : ModelConfig{};
    model.height = h;
    model.width = w;
    LearningConfig learning = run ? run->learner : LearningConfig{};
    learning.burn_in = burn_in;
    learning.threads = threads;
    ApplyAlgorithmPreset(&learning, &model);
    R2d2Learner learner(model, learning);
    const TrainingBatch batch = MakeBatch(model, batch_size, sequence);
    const double full = SecondsPerCall(updates, [&] { learner.Update(batch); });

    // Bare: forward over all observations, a scalar loss, backward, Adam.
    QNetwork net(model);
    torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
    torch::set_num_threads(threads);
    const double bare = SecondsPerCall(updates, [&] {
      adam.zero_grad();
      const auto q = net->forward(batch.observations, batch.initial_state).first;
      q.square().mean().backward();
      adam.step();
    });
    int64_t params = 0;
    for (const auto& p : net->parameters()) params += p.numel();
    std::printf("%3dx%-4d %8.2fM %10.3f %12.2f %12.0f %8.3f %11.2f\n", h, w, params / 1e6, full, 1 / full,
                batch_size * (sequence - burn_in) / full, bare, bare / full);

    torch::set_num_threads(1);
    ActingPolicy actor(model, 1);
    NetworkInput one;
    one.depth = torch::rand({1, model.frame_stack, h, w});
    if (model.use_rgb) one.rgb = torch::rand({1, model.frame_stack, 3, h, w});
    one.vector = torch::randn({1, 1, model.vector_dim});
    RecurrentState state = actor.InitialState();
    const double act = SecondsPerCall(200, [&] { state = actor.Act(one, state, 0.0).state; });
    std::printf("         acting latency %dx%d, batch 1, 1 thread: %.2f ms\n", h, w, act * 1000);
  }
  return 0;
}
