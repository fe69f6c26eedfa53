// replay_table: the replay table's speed and memory on this machine:
// inserts/s and samples/s (batches of 32 sequences) into a table of
// --steps capacity, and stored bytes per step. Sequences overlap by half
// within an episode, as actors cut them, so frames are shared.
//
//   replay_table [--steps 100000] [--sequence 16] [--height 45 --width 128] [--raw] [--distinct]

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <vector>

#include "sample_messages.h"
#include "trackgym/replay/table.h"

int main(int argc, char** argv) {
  int64_t steps = 100000;
  int sequence = 16;
  int height = 45, width = 128;
  bool raw = false, distinct = false;
  CLI::App cli("TrackGym replay table speed and memory");
  cli.add_option("--steps", steps, "table capacity in steps");
  cli.add_option("--sequence", sequence, "steps per sequence");
  cli.add_option("--height", height);
  cli.add_option("--width", width);
  cli.add_flag("--raw", raw, "send raw frames (the table compresses them), as actors may");
  cli.add_flag("--distinct", distinct, "one sequence per episode: no shared frames");
  CLI11_PARSE(cli, argc, argv);

  using namespace std::chrono_literals;
  using Clock = std::chrono::steady_clock;
  trackgym::replay::TableConfig config;
  config.max_steps = steps;
  config.min_size_to_sample = 1;
  config.error_buffer = 1e12;  // measure the table, not the rate limiter
  trackgym::replay::Table table(config);

  // One episode of frames; each sequence reuses them by its first step, so
  // consecutive sequences overlap by half like an actor's.
  trackgym::testing::SequenceShape shape;
  shape.num_steps = static_cast<uint32_t>(sequence);
  shape.height = static_cast<uint16_t>(height);
  shape.width = static_cast<uint16_t>(width);
  shape.zstd = !raw;
  const trackgym::msg::Sequence prototype = trackgym::testing::MakeSequence(1, 0, shape);
  const int64_t count = 2 * steps / sequence;  // fills the table twice over: eviction runs
  const auto start = Clock::now();
  for (int64_t i = 0; i < count; ++i) {
    trackgym::msg::Sequence s = prototype;
    const int64_t per_episode = distinct ? 1 : 10;
    s.episode_id(static_cast<uint64_t>(i / per_episode));
    s.first_step(static_cast<uint32_t>((i % per_episode) * sequence / 2));
    (void)table.Insert(std::move(s), 1s);
  }
  const double insert_s = std::chrono::duration<double>(Clock::now() - start).count();
  const auto stats = table.stats();

  const int batches = 200;
  trackgym::replay::SampledBatch batch;
  const auto sample_start = Clock::now();
  for (int i = 0; i < batches; ++i) (void)table.Sample(32, 1s, &batch);
  const double sample_s = std::chrono::duration<double>(Clock::now() - sample_start).count();

  std::printf("table of %lld steps, sequences of %d steps, frames %dx%d depth + RGB (random pixels, %s), %s\n",
              static_cast<long long>(steps), sequence, height, width, raw ? "sent raw" : "sent zstd",
              distinct ? "no shared frames" : "half-overlapping sequences");
  std::printf("  inserts/s             %10.0f  (%lld sequences, %llu evicted)\n", count / insert_s,
              static_cast<long long>(count), static_cast<unsigned long long>(stats.evicted));
  std::printf("  sampled sequences/s   %10.0f  (%.1f batches of 32 per s)\n", batches * 32 / sample_s,
              batches / sample_s);
  std::printf("  stored                %10.1f MB for %llu steps: %.0f bytes per step\n", stats.bytes / 1e6,
              static_cast<unsigned long long>(stats.steps), static_cast<double>(stats.bytes) / stats.steps);
  return 0;
}
