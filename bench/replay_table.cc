// replay_table: the replay table's speed and memory on this machine:
// inserts/s and samples/s (batches of 32 sequences) into a table of
// --steps capacity, and stored bytes per step. Sequences overlap by half
// within an episode, as actors cut them, so frames are shared.
// Then, on the full table, ingest and sampling at once (the replay server's
// two threads) with a table checkpoint written halfway: their rates, and
// the longest an insert or a sample waited — what a checkpoint or a
// concurrent sample holding the table's lock costs the other side.
//
//   replay_table [--steps 100000] [--sequence 16] [--height 45 --width 128] [--raw] [--distinct]
//                [--concurrent-seconds 6]

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include <unistd.h>

#include "sample_messages.h"
#include "trackgym/common/memory_reuse.h"
#include "trackgym/replay/table.h"

int main(int argc, char** argv) {
  // Malloc set up as the replay server sets it: without it, a batch's copies
  // freed at the top of the heap go back to the kernel and every batch pays
  // page faults again (2,500 instead of 10,000 sampled sequences/s here).
  trackgym::BackMallocWithHugePages(argv);
  trackgym::KeepFreedMemoryForReuse();
  int64_t steps = 100000;
  int sequence = 16;
  int height = 45, width = 128;
  bool raw = false, distinct = false;
  double concurrent_seconds = 6;
  CLI::App cli("TrackGym replay table speed and memory");
  cli.add_option("--steps", steps, "table capacity in steps");
  cli.add_option("--sequence", sequence, "steps per sequence");
  cli.add_option("--height", height);
  cli.add_option("--width", width);
  cli.add_flag("--raw", raw, "send raw frames (the table compresses them), as actors may");
  cli.add_flag("--distinct", distinct, "one sequence per episode: no shared frames");
  cli.add_option("--concurrent-seconds", concurrent_seconds, "length of the concurrent insert + sample phase");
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
  const int64_t per_episode = distinct ? 1 : 10;
  auto make_sequence = [&](int64_t i) {
    trackgym::msg::Sequence s = prototype;
    s.episode_id(static_cast<uint64_t>(i / per_episode));
    s.first_step(static_cast<uint32_t>((i % per_episode) * sequence / 2));
    return s;
  };
  const int64_t count = 2 * steps / sequence;  // fills the table twice over: eviction runs
  const auto start = Clock::now();
  for (int64_t i = 0; i < count; ++i) (void)table.Insert(make_sequence(i), 1s);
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

  // Concurrent phase. Sequences are built before they are timed: the
  // insert latency is the table's alone.
  std::atomic<bool> stop{false}, checkpointing{false}, checkpointed{false};
  std::atomic<int64_t> inserted{0};
  double longest_insert = 0, longest_insert_in_checkpoint = 0;
  std::thread ingest([&] {
    for (int64_t i = count; !stop.load(); ++i) {
      trackgym::msg::Sequence s = make_sequence(i);
      const bool during_checkpoint = checkpointing.load();
      const auto t0 = Clock::now();
      (void)table.Insert(std::move(s), 1s);
      const double took = std::chrono::duration<double>(Clock::now() - t0).count();
      longest_insert = std::max(longest_insert, took);
      if (during_checkpoint || checkpointing.load()) {
        longest_insert_in_checkpoint = std::max(longest_insert_in_checkpoint, took);
      }
      inserted.fetch_add(1);
    }
  });
  const std::string checkpoint_dir =
      (std::filesystem::temp_directory_path() / ("replay_table_bench_" + std::to_string(::getpid()))).string();
  double checkpoint_s = 0;
  std::thread checkpointer([&] {
    std::this_thread::sleep_for(std::chrono::duration<double>(concurrent_seconds / 2));
    checkpointing = true;
    const auto t0 = Clock::now();
    if (auto status = table.Checkpoint(checkpoint_dir); !status.ok()) {
      std::fprintf(stderr, "checkpoint failed: %s\n", status.ToString().c_str());
    }
    checkpoint_s = std::chrono::duration<double>(Clock::now() - t0).count();
    checkpointing = false;
    checkpointed = true;
  });
  int64_t sampled_batches = 0;
  double longest_sample = 0;
  const auto concurrent_start = Clock::now();
  // Until the checkpoint has finished, and for at least --concurrent-seconds.
  while (!checkpointed.load() ||
         std::chrono::duration<double>(Clock::now() - concurrent_start).count() < concurrent_seconds) {
    const auto t0 = Clock::now();
    (void)table.Sample(32, 1s, &batch);
    longest_sample = std::max(longest_sample, std::chrono::duration<double>(Clock::now() - t0).count());
    ++sampled_batches;
  }
  const double concurrent_s = std::chrono::duration<double>(Clock::now() - concurrent_start).count();
  stop = true;
  ingest.join();
  checkpointer.join();
  std::filesystem::remove_all(checkpoint_dir);
  std::printf("concurrently for %.1f s (one thread inserting, one sampling, a checkpoint of %.2f s from halfway):\n",
              concurrent_s, checkpoint_s);
  std::printf("  inserts/s             %10.0f  (longest insert %.1f ms; %.1f ms during the checkpoint)\n",
              inserted.load() / concurrent_s, longest_insert * 1e3, longest_insert_in_checkpoint * 1e3);
  std::printf("  sampled sequences/s   %10.0f  (longest batch of 32: %.1f ms)\n",
              sampled_batches * 32 / concurrent_s, longest_sample * 1e3);
  return 0;
}
