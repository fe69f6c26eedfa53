// The replay table: eviction, frame sharing, IS weights, rate limiting,
// priority updates and their bound, and checkpoints.
#include "trackgym/replay/table.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <set>

#include "child_process.h"
#include "small_disk.h"
#include "text_file.h"
#include "trackgym/common/checksum.h"
#include "sample_messages.h"

namespace trackgym::replay {
namespace {

using namespace std::chrono_literals;
using trackgym::testing::MakeSequence;
using trackgym::testing::SerializeToBytes;

TableConfig Loose() {
  TableConfig c;
  c.min_size_to_sample = 1;
  c.samples_per_insert = 1;
  c.error_buffer = 1e9;  // no coupling between inserts and samples
  return c;
}

// Sequence `index` is the first of episode `index` (8 steps): no two share frames.
msg::Sequence Seq(uint64_t index, float priority = 1.0f) {
  msg::Sequence s = MakeSequence(1, index * 10);
  s.initial_priority(priority);
  return s;
}

TEST(ImportanceWeightsTest, EqualTheFormulaNormalisedByTheMax) {
  // N = 10, P = (0.1, 0.05, 0.2), σ = 0.5: w = (1, √2, 1/√2) / √2
  const auto w = ImportanceWeights({0.1, 0.05, 0.2}, 10, 0.5);
  EXPECT_NEAR(w[0], 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(w[1], 1.0, 1e-12);
  EXPECT_NEAR(w[2], 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(AnnealedImportanceExponent(0.4, 0, 100), 0.4);
  EXPECT_DOUBLE_EQ(AnnealedImportanceExponent(0.4, 50, 100), 0.7);
  EXPECT_DOUBLE_EQ(AnnealedImportanceExponent(0.4, 500, 100), 1.0);
}

TEST(TableTest, SampledBatchCarriesProbabilitiesSizeAndWeights) {
  Table table(Loose());
  for (uint64_t i = 0; i < 5; ++i) ASSERT_TRUE(table.Insert(Seq(i, 1.0f + i), 1s).ok());
  SampledBatch batch;
  ASSERT_TRUE(table.Sample(16, 1s, &batch).ok());
  ASSERT_EQ(batch.keys.size(), 16u);
  EXPECT_EQ(batch.table_size, 5u);
  EXPECT_EQ(batch.importance_weights, ImportanceWeights(batch.probabilities, 5, batch.importance_exponent));
  for (size_t i = 0; i < batch.keys.size(); ++i) {
    // Key k holds Seq(k − 1) with priority k: P = k^ξ / Σ j^ξ.
    double total = 0;
    for (int j = 1; j <= 5; ++j) total += std::pow(j, 0.6);
    EXPECT_NEAR(batch.probabilities[i], std::pow(static_cast<double>(batch.keys[i]), 0.6) / total, 1e-12);
    EXPECT_EQ(SerializeToBytes(batch.sequences[i]), SerializeToBytes(Seq(batch.keys[i] - 1, 1.0f * batch.keys[i])));
  }
}

// One huge priority (1e30 here) would otherwise take every sample.
TEST(TableTest, PrioritiesAboveTheMaximumAreStoredAsTheMaximumAndCounted) {
  TableConfig config = Loose();
  config.max_priority = 100;
  Table table(config);
  ASSERT_TRUE(table.Insert(Seq(0, 1e30f), 1s).ok());  // key 1
  ASSERT_TRUE(table.Insert(Seq(1, 1.0f), 1s).ok());   // key 2
  table.UpdatePriorities({2}, {1e300});
  table.UpdatePriorities({2}, {1.0});
  EXPECT_EQ(table.stats().clamped_priorities, 2u);
  SampledBatch batch;
  ASSERT_TRUE(table.Sample(8, 1s, &batch).ok());
  const double total = std::pow(100.0, 0.6) + 1.0;
  for (size_t i = 0; i < batch.keys.size(); ++i) {
    EXPECT_NEAR(batch.probabilities[i], (batch.keys[i] == 1 ? std::pow(100.0, 0.6) : 1.0) / total, 1e-12);
  }
}

TEST(TableTest, EvictsOldestFirstWhenOverCapacity) {
  TableConfig config = Loose();
  config.max_steps = 3 * 8;  // three sequences of 8 steps
  Table table(config);
  std::vector<uint64_t> keys(5);
  for (uint64_t i = 0; i < 5; ++i) ASSERT_TRUE(table.Insert(Seq(i), 1s, &keys[i]).ok());
  const TableStats stats = table.stats();
  EXPECT_EQ(stats.items, 3u);
  EXPECT_EQ(stats.steps, 24u);
  EXPECT_EQ(stats.evicted, 2u);
  SampledBatch batch;
  ASSERT_TRUE(table.Sample(200, 1s, &batch).ok());
  const std::set<uint64_t> seen(batch.keys.begin(), batch.keys.end());
  EXPECT_EQ(seen, (std::set<uint64_t>{keys[2], keys[3], keys[4]}));
  table.UpdatePriorities({keys[0], keys[3]}, {5.0, 5.0});
  EXPECT_EQ(table.stats().unknown_priority_keys, 1u);
  EXPECT_EQ(table.stats().priority_updates, 1u);
}

TEST(TableTest, MemoryBudgetEvictsToo) {
  TableConfig config = Loose();
  config.max_megabytes = 1;
  Table table(config);
  trackgym::testing::SequenceShape big;
  big.height = 45;
  big.width = 128;
  big.zstd = false;  // random pixels stay ~0.28 MB per sequence after compression
  for (uint64_t i = 0; i < 10; ++i) ASSERT_TRUE(table.Insert(MakeSequence(1, i * 10, big), 1s).ok());
  EXPECT_LE(table.stats().bytes, uint64_t{1} << 20);
  EXPECT_GE(table.stats().evicted, 6u);
  EXPECT_GE(table.stats().items, 2u);
}

TEST(TableTest, OverlappingSequencesOfAnEpisodeShareTheirFrames) {
  Table table(Loose());
  msg::Sequence first = MakeSequence(3, 0);  // episode 0, steps 0–7, frames −3..8
  msg::Sequence second = MakeSequence(3, 1);
  second.episode_id(first.episode_id());
  second.first_step(4);  // steps 4–11, frames 1..12: 8 shared with the first
  for (size_t p = 0; p < 8; ++p) {
    second.depth_frames()[p] = first.depth_frames()[p + 4];
    second.rgb_frames()[p] = first.rgb_frames()[p + 4];
  }
  uint64_t k1 = 0, k2 = 0;
  ASSERT_TRUE(table.Insert(first, 1s, &k1).ok());
  ASSERT_TRUE(table.Insert(second, 1s, &k2).ok());
  EXPECT_EQ(table.stats().frames, 2u * (12 + 12 - 8));
  SampledBatch batch;
  ASSERT_TRUE(table.Sample(50, 1s, &batch).ok());
  for (size_t i = 0; i < batch.keys.size(); ++i) {
    EXPECT_EQ(SerializeToBytes(batch.sequences[i]), SerializeToBytes(batch.keys[i] == k1 ? first : second));
  }
}

TEST(RateLimiterTest, SamplingWaitsForMinSizeAndInsertingWaitsForTheLearner) {
  TableConfig config;
  config.min_size_to_sample = 3;
  config.samples_per_insert = 1;
  config.error_buffer = 2;
  Table table(config);
  SampledBatch batch;
  ASSERT_TRUE(table.Insert(Seq(0), 1s).ok());
  EXPECT_EQ(table.Sample(1, 50ms, &batch).code(), StatusCode::kTimeout) << "below min size";
  ASSERT_TRUE(table.Insert(Seq(1), 1s).ok());
  ASSERT_TRUE(table.Insert(Seq(2), 1s).ok());
  // diff = inserts − samples = 3 ∈ [1, 5]: inserts allowed while diff + 1 ≤ 5.
  ASSERT_TRUE(table.Insert(Seq(3), 1s).ok());
  ASSERT_TRUE(table.Insert(Seq(4), 1s).ok());
  EXPECT_EQ(table.Insert(Seq(5), 50ms).code(), StatusCode::kTimeout) << "actors ahead of the learner";

  // A blocked insert proceeds once the learner samples.
  auto insert = std::async(std::launch::async, [&] { return table.Insert(Seq(5), 60s); });
  ASSERT_TRUE(table.Sample(1, 1s, &batch).ok());
  EXPECT_TRUE(insert.get().ok());
  // Sampling stops when the learner is ahead: diff − 1 must stay ≥ 1.
  ASSERT_TRUE(table.Sample(4, 1s, &batch).ok());
  EXPECT_EQ(table.Sample(1, 50ms, &batch).code(), StatusCode::kTimeout) << "learner ahead of actors";
}

TEST(RateLimiterTest, CloseWakesEveryWaiter) {
  TableConfig config;
  config.min_size_to_sample = 10;
  Table table(config);
  auto sampler = std::async(std::launch::async, [&] {
    SampledBatch batch;
    return table.Sample(1, 60s, &batch);
  });
  std::this_thread::sleep_for(20ms);
  table.Close();
  EXPECT_EQ(sampler.get().code(), StatusCode::kUnavailable);
  EXPECT_EQ(table.Insert(Seq(0), 1s).code(), StatusCode::kUnavailable);
}

class TableCheckpointTest : public ::testing::Test {
 protected:
  trackgym::testing::TempDir dir_;
};

TEST_F(TableCheckpointTest, RoundTripKeepsItemsPrioritiesAndCounters) {
  Table table(Loose());
  std::vector<uint64_t> keys(6);
  for (uint64_t i = 0; i < 6; ++i) ASSERT_TRUE(table.Insert(Seq(i, 1.0f + i), 1s, &keys[i]).ok());
  table.UpdatePriorities({keys[1], keys[4]}, {20.0, 0.5});
  SampledBatch before;
  ASSERT_TRUE(table.Sample(3, 1s, &before).ok());
  const std::string path = dir_.path() + "/checkpoint-1";
  ASSERT_TRUE(table.Checkpoint(path).ok());

  Table restored(Loose());
  ASSERT_TRUE(restored.Restore(path).ok());
  const TableStats a = table.stats(), b = restored.stats();
  EXPECT_EQ(a.items, b.items);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.sampled_items, b.sampled_items);
  // Same priorities: every key has the same P(i) in both tables.
  SampledBatch x, y;
  ASSERT_TRUE(table.Sample(300, 1s, &x).ok());
  ASSERT_TRUE(restored.Sample(300, 1s, &y).ok());
  std::map<uint64_t, double> p;
  for (size_t i = 0; i < x.keys.size(); ++i) p[x.keys[i]] = x.probabilities[i];
  for (size_t i = 0; i < y.keys.size(); ++i) {
    if (p.count(y.keys[i])) {
      EXPECT_DOUBLE_EQ(y.probabilities[i], p[y.keys[i]]);
    }
    EXPECT_EQ(SerializeToBytes(y.sequences[i]), SerializeToBytes(Seq(y.keys[i] - 1, 1.0f + (y.keys[i] - 1))));
  }
  uint64_t next = 0;
  ASSERT_TRUE(restored.Insert(Seq(9), 1s, &next).ok());
  EXPECT_EQ(next, keys.back() + 1) << "keys continue";
}

// The checkpoint reads its items after releasing the table's lock: items an
// insert evicts meanwhile must still be written whole, and the file is the
// table as it was at one moment (a contiguous run of keys, FIFO order).
TEST_F(TableCheckpointTest, ACheckpointWrittenWhileInsertsEvictEverythingIsWholeAndConsistent) {
  TableConfig config = Loose();
  config.max_steps = 8 * 200;
  Table table(config);
  uint64_t next = 0;
  for (; next < 200; ++next) ASSERT_TRUE(table.Insert(Seq(next), 1s).ok());
  const std::string path = dir_.path() + "/checkpoint-during-ingest";
  auto ingest = std::async(std::launch::async, [&] {
    for (uint64_t i = next; i < next + 1000; ++i) ASSERT_TRUE(table.Insert(Seq(i), 1s).ok());
  });
  ASSERT_TRUE(table.Checkpoint(path).ok());
  ingest.get();

  Table restored(config);
  ASSERT_TRUE(restored.Restore(path).ok());
  const TableStats stats = restored.stats();
  ASSERT_EQ(stats.items, 200u);
  SampledBatch batch;
  ASSERT_TRUE(restored.Sample(2000, 1s, &batch).ok());
  const auto [lowest, highest] = std::minmax_element(batch.keys.begin(), batch.keys.end());
  EXPECT_EQ(*highest - *lowest, 199u) << "the 200 newest keys at one moment";
  for (size_t i = 0; i < batch.keys.size(); ++i) {
    EXPECT_EQ(SerializeToBytes(batch.sequences[i]), SerializeToBytes(Seq(batch.keys[i] - 1)));
  }
}

// Samples copy their items' frames after releasing the lock: a batch whose
// items are all evicted meanwhile still carries them whole.
TEST(TableTest, SamplesTakenWhileInsertsEvictEverythingCarryWholeSequences) {
  TableConfig config = Loose();
  config.max_steps = 8 * 20;
  Table table(config);
  for (uint64_t i = 0; i < 20; ++i) ASSERT_TRUE(table.Insert(Seq(i), 1s).ok());
  std::atomic<bool> done{false};
  auto ingest = std::async(std::launch::async, [&] {
    for (uint64_t i = 20; i < 3000; ++i) ASSERT_TRUE(table.Insert(Seq(i), 1s).ok());
    done = true;
  });
  int batches = 0;
  while (!done.load() || batches == 0) {
    SampledBatch batch;
    ASSERT_TRUE(table.Sample(32, 1s, &batch).ok());
    for (size_t i = 0; i < batch.keys.size(); ++i) {
      ASSERT_EQ(SerializeToBytes(batch.sequences[i]), SerializeToBytes(Seq(batch.keys[i] - 1)));
    }
    ++batches;
  }
  ingest.get();
}

// Found by fuzz_replay_checkpoint: a length near 2^64 wrapped around the
// bounds check and a 4 GiB payload was allocated. The file passes its CRC
// check (a bug, not damage, wrote it), so only the parser can refuse it.
TEST_F(TableCheckpointTest, AnItemLengthBeyondTheFileIsRefusedEvenWhenItWrapsAround) {
  Table table(Loose());
  ASSERT_TRUE(table.Insert(Seq(0), 1s).ok());
  const std::string path = dir_.path() + "/checkpoint-1";
  ASSERT_TRUE(table.Checkpoint(path).ok());
  std::string data = trackgym::testing::ReadTextFile(path + "/table.bin");
  // "TGREPLAY1\n", six 8-byte header fields, then the first item's key and priority.
  const size_t length_offset = 10 + 6 * 8 + 8 + 8;
  const uint64_t wraps = ~uint64_t{0} - 16;
  std::memcpy(data.data() + length_offset, &wraps, 8);
  std::ofstream(path + "/table.bin", std::ios::binary | std::ios::trunc) << data;
  std::ofstream(path + "/DONE", std::ios::trunc) << data.size() << ' ' << std::hex << Crc32(data.data(), data.size());
  Table other(Loose());
  const Status restored = other.Restore(path);
  EXPECT_EQ(restored.code(), StatusCode::kDataLoss);
  EXPECT_NE(restored.message().find("item truncated"), std::string::npos) << restored.ToString();
}

// Raw 45×128 frames: ~0.28 MB per sequence, so 40 of them span several of
// the checkpoint writer's buffers.
msg::Sequence LargeSeq(uint64_t index) {
  trackgym::testing::SequenceShape shape;
  shape.height = 45;
  shape.width = 128;
  shape.zstd = false;
  return MakeSequence(1, index * 10, shape);
}

TEST_F(TableCheckpointTest, ACheckpointLargerThanItsWriteBufferRestoresEveryItemExactly) {
  Table table(Loose());
  constexpr uint64_t kItems = 40;
  for (uint64_t i = 0; i < kItems; ++i) ASSERT_TRUE(table.Insert(LargeSeq(i), 1s).ok());
  const std::string path = dir_.path() + "/checkpoint-1";
  ASSERT_TRUE(table.Checkpoint(path).ok());
  EXPECT_GT(std::filesystem::file_size(path + "/table.bin"), 8u << 20);

  Table restored(Loose());
  ASSERT_TRUE(restored.Restore(path).ok());
  EXPECT_EQ(restored.stats().items, kItems);
  SampledBatch batch;
  ASSERT_TRUE(restored.Sample(100, 1s, &batch).ok());
  std::set<uint64_t> seen;
  for (size_t i = 0; i < batch.keys.size(); ++i) {
    seen.insert(batch.keys[i]);
    ASSERT_EQ(SerializeToBytes(batch.sequences[i]), SerializeToBytes(LargeSeq(batch.keys[i] - 1)))
        << "item " << batch.keys[i];
  }
  EXPECT_GT(seen.size(), kItems / 2);
}

TEST_F(TableCheckpointTest, ACheckpointOnAFullDiskFailsWithTheReasonAndLeavesNothingBehind) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to mount a small tmpfs";
  const std::string disk = dir_.path() + "/disk";
  const trackgym::testing::SmallDisk small(disk, "2m");
  ASSERT_TRUE(small.mounted());
  Table table(Loose());
  for (uint64_t i = 0; i < 30; ++i) ASSERT_TRUE(table.Insert(LargeSeq(i), 1s).ok());
  const Status s = table.Checkpoint(disk + "/checkpoint-1");
  EXPECT_NE(s.message().find("No space left on device"), std::string::npos) << s.ToString();
  EXPECT_TRUE(std::filesystem::is_empty(disk)) << "no checkpoint and no temporary directory";
  EXPECT_EQ(table.stats().items, 30u) << "the table itself is untouched";
}

TEST_F(TableCheckpointTest, IncompleteOrCorruptCheckpointIsNeverLoaded) {
  Table table(Loose());
  ASSERT_TRUE(table.Insert(Seq(0), 1s).ok());
  const std::string path = dir_.path() + "/checkpoint-1";
  ASSERT_TRUE(table.Checkpoint(path).ok());
  std::filesystem::copy(path, path + "-corrupt");
  {
    std::fstream f(path + "-corrupt/table.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(40);
    f.put('\x55');
  }
  std::filesystem::remove(path + "/DONE");  // the writer died before finishing
  Table other(Loose());
  ASSERT_TRUE(other.Insert(Seq(5), 1s).ok());
  EXPECT_EQ(other.Restore(path).code(), StatusCode::kDataLoss);
  EXPECT_EQ(other.Restore(path + "-corrupt").code(), StatusCode::kDataLoss);
  EXPECT_EQ(other.stats().items, 1u) << "unchanged";
}

}  // namespace
}  // namespace trackgym::replay
