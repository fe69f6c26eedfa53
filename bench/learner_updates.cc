// learner_updates: the learning core's speed on this machine, against the
// machine's own limit.
//  - full R2D2 updates (frame stacking, burn-in, target network, n-step
//    double-Q targets, IS weights, priorities, clipping, Adam) on batch
//    B × sequence length: updates/s, learned steps/s, the FLOPs of one
//    update and the GFLOP/s achieved;
//  - a bare LibTorch forward + backward + Adam of the same network on the
//    same input in the same precision, and the ratio bare / full time, next to the same ratio of
//    their FLOPs (the target network's pass is work a bare pass does not do);
//  - the peak of the same threads: a 2048³ product through LibTorch (matmul
//    or 1×1 convolution, the faster), in float32 and in bfloat16;
//  - acting latency: one observation, batch 1, 1 thread, float32.
// Rows: the basic preset's network (configs/basic.yaml, or --config) and the
// paper's Fig. 5 network (the model defaults) at 45×128 and 90×256.
//
//   learner_updates [--config FILE] [--sequence T] [--burn-in N] [--updates 10] [--batch 32]
//                   [--threads 2] [--precision auto|float32|bfloat16] [--basic-only]

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "trackgym/common/config_loader.h"
#include "trackgym/common/memory_reuse.h"
#include "trackgym/run/run_config.h"
#include "trackgym/policy/acting_policy.h"
#include "trackgym/policy/precision.h"
#include "trackgym/policy/precision_scope.h"
#include "trackgym/learner/r2d2_learner.h"

namespace {

using namespace trackgym::learner;
namespace policy = trackgym::policy;
using Clock = std::chrono::steady_clock;

TrainingBatch MakeBatch(const policy::ModelConfig& m, int64_t b, int64_t t) {
  TrainingBatch batch;
  batch.observations.depth = torch::rand({b, t + m.frame_stack, m.height, m.width});
  if (m.use_rgb) batch.observations.rgb = torch::rand({b, t + m.frame_stack, 3, m.height, m.width});
  if (m.use_vector) batch.observations.vector = torch::randn({b, t + 1, m.vector_dim});
  batch.actions = torch::randint(m.num_actions, {b, t}, torch::kLong);
  batch.rewards = torch::randn({b, t});
  batch.discounts = torch::ones({b, t});
  batch.ends = torch::zeros({b, t});
  batch.mask = torch::ones({b, t});
  if (m.lstm_size > 0) batch.initial_state = {torch::zeros({b, m.lstm_size}), torch::zeros({b, m.lstm_size})};
  batch.is_weights = torch::rand({b});
  // As in replay: about one sequence in twelve starts its episode.
  batch.starts_episode = torch::rand({b}) < 1.0 / 12;
  return batch;
}

template <typename F>
double SecondsPerCall(int calls, F&& f) {
  f();  // warm-up (allocations, oneDNN primitive caches)
  const auto start = Clock::now();
  for (int i = 0; i < calls; ++i) f();
  return std::chrono::duration<double>(Clock::now() - start).count() / calls;
}

// Multiply-accumulates of one observation through the network, split into
// the first conv layer of each branch (whose input needs no gradient) and the rest.
struct ObservationMacs {
  double first_conv = 0;
  double rest = 0;
  double total() const { return first_conv + rest; }
};

ObservationMacs Macs(const policy::ModelConfig& m) {
  ObservationMacs macs;
  for (int channels : {m.frame_stack, m.use_rgb ? 3 * m.frame_stack : 0}) {
    if (channels == 0) continue;
    int h = m.height, w = m.width, in = channels;
    for (size_t i = 0; i < m.conv_channels.size(); ++i) {
      h = (h - m.conv_kernels[i]) / m.conv_strides[i] + 1;
      w = (w - m.conv_kernels[i]) / m.conv_strides[i] + 1;
      const double layer = double{1} * h * w * m.conv_channels[i] * in * m.conv_kernels[i] * m.conv_kernels[i];
      (i == 0 ? macs.first_conv : macs.rest) += layer;
      in = m.conv_channels[i];
    }
  }
  const auto [h, w] = policy::ConvOutputSize(m);
  const double branch = double{1} * m.conv_channels.back() * h * w;
  const double features = branch * (m.use_rgb ? 2 : 1) + (m.use_vector ? m.vector_dim : 0);
  macs.rest += features * m.fc_size;
  const int head_in = m.lstm_size > 0 ? m.lstm_size : m.fc_size;
  if (m.lstm_size > 0) macs.rest += 4.0 * m.lstm_size * (m.fc_size + m.lstm_size);
  macs.rest += double{1} * head_in * (m.num_actions + (m.dueling ? 1 : 0));
  return macs;
}

// FLOPs (2 per MAC) of passes over `forward` observations of which
// `backward` also go backward: weight gradients everywhere, input gradients
// everywhere but the first conv layers.
double PassFlops(const ObservationMacs& macs, double forward, double backward) {
  return 2 * (forward * macs.total() + backward * (2 * macs.total() - macs.first_conv));
}

// The peak of these threads in `dtype`: the faster of a 2048³ matrix product
// (OpenBLAS for float32, oneDNN for bfloat16) and the same product as a 1×1
// convolution (oneDNN, channels-last) — OpenBLAS 0.3.21 runs AVX2 kernels on
// this CPU, oneDNN AVX-512.
double PeakGflops(torch::ScalarType dtype) {
  const int64_t n = 2048;
  const torch::Tensor a = torch::rand({n, n}).to(dtype), b = torch::rand({n, n}).to(dtype);
  const double mm = SecondsPerCall(5, [&] { (void)torch::mm(a, b); });
  const torch::Tensor x = torch::rand({2, n, 32, 32}).to(dtype).contiguous(torch::MemoryFormat::ChannelsLast);
  const torch::Tensor w = torch::rand({n, n, 1, 1}).to(dtype).contiguous(torch::MemoryFormat::ChannelsLast);
  const double conv = SecondsPerCall(5, [&] { (void)torch::conv2d(x, w); });
  return 2.0 * n * n * n / std::min(mm, conv) / 1e9;
}

struct Row {
  std::string name;
  policy::ModelConfig model;
  LearningConfig learning;
};

}  // namespace

int main(int argc, char** argv) {
  trackgym::KeepFreedMemoryForReuse();  // as the learner process does
  int sequence = 0, burn_in = -1, updates = 10, batch_size = 32, threads = 2;
  std::string config_path = std::string(TRACKGYM_SOURCE_DIR) + "/configs/basic.yaml", precision;
  bool basic_only = false;
  CLI::App cli("TrackGym learner speed");
  cli.add_option("--config", config_path, "the first row's run config (its model, learner and sequences)")
      ->capture_default_str();
  cli.add_option("--sequence", sequence, "steps per sequence, burn-in included (default: the config's)");
  cli.add_option("--burn-in", burn_in, "(default: the config's)");
  cli.add_option("--updates", updates, "timed updates per row")->check(CLI::PositiveNumber)->capture_default_str();
  cli.add_option("--batch", batch_size)->check(CLI::PositiveNumber)->capture_default_str();
  cli.add_option("--threads", threads, "intra-op threads for learning")->check(CLI::PositiveNumber)->capture_default_str();
  cli.add_option("--precision", precision, "auto, float32 or bfloat16 (default: the config's)");
  cli.add_flag("--basic-only", basic_only, "only the config's row");
  CLI11_PARSE(cli, argc, argv);

  const auto run = trackgym::LoadConfig<trackgym::run::RunConfig>(config_path, {});
  if (sequence == 0) sequence = run.actor.sequence_length;
  if (burn_in < 0) burn_in = run.learner.burn_in;
  std::vector<Row> rows{{"basic", run.model, run.learner}};
  if (!basic_only) {
    for (auto [h, w] : {std::pair{45, 128}, std::pair{90, 256}}) {
      Row fig5{"fig5", policy::ModelConfig{}, run.learner};
      fig5.model.height = h;
      fig5.model.width = w;
      rows.push_back(fig5);
    }
  }

  torch::set_num_threads(threads);
  const double peak32 = PeakGflops(torch::kFloat), peak16 = PeakGflops(torch::kBFloat16);
  std::printf("batch %d x %d steps (burn-in %d), %d threads for learning, 1 for acting\n", batch_size, sequence,
              burn_in, threads);
  std::printf("peak of these threads (2048^3 product, as a matmul or a 1x1 conv): float32 %.0f GFLOP/s, "
              "bfloat16 %.0f GFLOP/s (%s)\n",
              peak32, peak16, policy::CpuHasNativeBfloat16() ? "native bfloat16" : "no native bfloat16");
  std::printf("%-6s %-8s %-9s %8s %9s %9s %9s %10s %7s %8s %7s %9s %9s %8s\n", "net", "input", "precision", "params",
              "update s", "updates/s", "learned/s", "GFLOP/upd", "GFLOP/s", "of peak", "bare s", "bare/full",
              "FLOP b/f", "act ms");
  for (Row& row : rows) {
    LearningConfig learning = row.learning;
    learning.burn_in = burn_in;
    learning.threads = threads;
    if (!precision.empty()) learning.precision = precision;
    learning.precision = policy::ResolvePrecision(learning.precision, policy::CpuHasNativeBfloat16());
    policy::ModelConfig model = row.model;
    ApplyAlgorithmPreset(&learning, &model);
    R2d2Learner learner(model, learning);
    const TrainingBatch batch = MakeBatch(model, batch_size, sequence);
    int64_t learned = 0;
    const double full = SecondsPerCall(updates, [&] { learned = learner.Update(batch).learned_steps; });

    // Bare: forward over all observations, a scalar loss, backward, Adam.
    policy::QNetwork net(model);
    torch::optim::Adam adam(net->parameters(), torch::optim::AdamOptions(1e-4));
    torch::set_num_threads(threads);
    const double bare = SecondsPerCall(updates, [&] {
      const policy::PrecisionScope scope(learning.precision);
      adam.zero_grad();
      const auto q = net->forward(batch.observations, batch.initial_state).first;
      q.square().mean().backward();
      adam.step();
    });
    int64_t params = 0;
    for (const auto& p : net->parameters()) params += p.numel();

    const ObservationMacs macs = Macs(model);
    const double b = batch_size, obs = sequence + 1.0;
    const double starts = batch.starts_episode.sum().item<double>();
    // Online and target over every observation; backward over the learned
    // ones, and the burn-in of the sequences that start an episode.
    const double full_flops = PassFlops(macs, 2 * b * obs, b * (obs - burn_in) + starts * burn_in);
    const double bare_flops = PassFlops(macs, b * obs, b * obs);
    const double peak = learning.precision == "bfloat16" ? peak16 : peak32;

    torch::set_num_threads(1);
    policy::ActingPolicy actor(model, 1);
    policy::NetworkInput one;
    one.depth = torch::rand({1, model.frame_stack, model.height, model.width});
    if (model.use_rgb) one.rgb = torch::rand({1, model.frame_stack, 3, model.height, model.width});
    one.vector = torch::randn({1, 1, model.vector_dim});
    policy::RecurrentState state = actor.InitialState();
    const double act = SecondsPerCall(200, [&] { state = actor.Act(one, state, 0.0).state; });
    torch::set_num_threads(threads);

    std::printf("%-6s %3dx%-4d %-9s %7.2fM %9.3f %9.2f %9.0f %10.1f %7.0f %7.0f%% %7.3f %9.2f %9.2f %8.2f\n",
                row.name.c_str(), model.height, model.width, learning.precision.c_str(), params / 1e6, full,
                1 / full, static_cast<double>(learned) / full, full_flops / 1e9, full_flops / full / 1e9,
                100 * full_flops / full / 1e9 / peak, bare, bare / full, bare_flops / full_flops, act * 1000);
  }
  return 0;
}
