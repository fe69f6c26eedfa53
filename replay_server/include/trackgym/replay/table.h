#pragma once
// Table: the replay server's store of experience sequences (Reverb's table):
// a sampler (prioritized sum tree or uniform), a FIFO remover bounded by
// steps and bytes, and a samples-per-insert rate limiter.
//
// Frames are stored zstd-compressed and once: overlapping sequences of one
// episode share their frames (reference counted by actor, episode, stream
// and frame index). Stored frames and sequences are immutable and held by
// shared pointers, Reverb-style: Sample and Checkpoint take references under
// the table's lock and copy or serialise the data after releasing it, so
// neither stalls ingest for longer than its bookkeeping; an item evicted
// meanwhile stays readable by whoever holds its references.
//
// Insert and Sample block per the rate limiter up to their timeout; Close()
// wakes every waiter (they return kUnavailable). Every method is
// thread-safe. Under the lock, Insert, Sample (per item) and
// UpdatePriorities (per key) are O(log n) (Insert also compresses raw
// frames); Sample copies its items' data outside it.

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include <trackgym/msg/Experience.h>

#include "trackgym/common/status.h"
#include "trackgym/replay/fifo_remover.h"
#include "trackgym/replay/rate_limiter.h"
#include "trackgym/replay/sampler.h"
#include "trackgym/replay/table_config.h"

namespace trackgym::replay {

struct SampledBatch {
  std::vector<uint64_t> keys;
  std::vector<double> probabilities;
  std::vector<double> importance_weights;  // (N·P(i))^−σ normalised by the batch max
  uint64_t table_size = 0;                 // N
  double importance_exponent = 0;          // σ used
  std::vector<msg::Sequence> sequences;  // copies, owned by the batch
};

struct TableStats {
  uint64_t items = 0;
  uint64_t steps = 0;
  uint64_t bytes = 0;
  uint64_t frames = 0;               // distinct stored frames
  uint64_t inserts = 0;
  uint64_t sampled_items = 0;
  uint64_t evicted = 0;
  uint64_t priority_updates = 0;
  uint64_t unknown_priority_keys = 0;  // updates for keys evicted meanwhile
  uint64_t clamped_priorities = 0;     // priorities above max_priority, stored as max_priority
};

// w_i = (N·P(i))^−σ / max_j w_j.
std::vector<double> ImportanceWeights(const std::vector<double>& probabilities, uint64_t table_size,
                                      double exponent);
// σ annealed linearly from `start` to 1 over `anneal_samples` sampled items.
double AnnealedImportanceExponent(double start, int64_t sampled, int64_t anneal_samples);

class Table {
 public:
  explicit Table(const TableConfig& config);  // throws ConfigError for a bad config

  // Stores `sequence` (validated by the caller) with priority
  // initial_priority (or the largest priority seen when it is 0).
  // Frames are moved out of `sequence` once the insert proceeds; when it
  // fails (timeout, closed) `sequence` is left untouched. Raw frames are
  // zstd-compressed when that makes them smaller.
  Status Insert(msg::Sequence&& sequence, std::chrono::nanoseconds timeout, uint64_t* key = nullptr);
  Status Insert(const msg::Sequence& sequence, std::chrono::nanoseconds timeout, uint64_t* key = nullptr) {
    return Insert(msg::Sequence(sequence), timeout, key);
  }
  Status Sample(size_t batch_size, std::chrono::nanoseconds timeout, SampledBatch* out);
  // Keys no longer in the table are skipped and counted.
  void UpdatePriorities(const std::vector<uint64_t>& keys, const std::vector<double>& priorities);
  // Offline warm start (from an experience log): inserts without waiting on
  // the rate limiter; BalanceRateLimiter() afterwards centres it so that
  // both actors and learner may proceed.
  void Preload(msg::Sequence&& sequence);
  void BalanceRateLimiter();
  void Close();

  TableStats stats() const;
  const TableConfig& config() const { return config_; }

  // Atomic: `dir/table.bin` then `dir/DONE` (size and CRC), written into a
  // temporary directory renamed into place. The table's lock is held only
  // to take a reference to every item (O(items) pointer copies); items are
  // serialised and written after it is released, so inserts and samples
  // proceed meanwhile. The checkpoint is the table as it was at that moment.
  Status Checkpoint(const std::string& dir) const;
  // Replaces the contents with a checkpoint's; kDataLoss unless DONE matches.
  Status Restore(const std::string& dir);

 private:
  struct FrameKey {
    uint32_t actor;
    uint64_t episode;
    int64_t index;  // episode frame index (history frames before step 0 are negative)
    uint8_t stream; // 0 depth, 1 rgb
    bool operator<(const FrameKey& o) const {
      return std::tie(actor, episode, stream, index) < std::tie(o.actor, o.episode, o.stream, o.index);
    }
  };
  using SharedFrame = std::shared_ptr<const msg::Frame>;
  struct StoredFrame {
    SharedFrame frame;  // zstd
    int refs = 0;       // items that hold it
  };
  // An item's contents as stored: immutable, shared with samples and
  // checkpoints in progress.
  struct SharedSequence {
    std::shared_ptr<const msg::Sequence> meta;  // frames removed
    std::vector<SharedFrame> depth, rgb;
    msg::Sequence Copy() const;
  };
  struct Item {
    SharedSequence contents;
    double priority = 1;
    uint64_t bytes = 0;
  };

  uint64_t InsertLocked(msg::Sequence&& sequence, double priority, uint64_t key);
  // Into [kMinPriority, config.max_priority], counting what was clamped.
  double ClampPriorityLocked(double priority);
  void EvictLocked();
  void DeleteLocked(uint64_t key);
  // The key of frame `position` of `stream` in a sequence (stream 0 depth, 1 rgb).
  static FrameKey KeyOf(const msg::Sequence& meta, uint8_t stream, size_t position);
  std::vector<SharedFrame> StoreFramesLocked(const msg::Sequence& meta, std::vector<msg::Frame>&& frames,
                                             uint8_t stream, uint64_t* new_bytes);
  void ReleaseFramesLocked(const msg::Sequence& meta, size_t count, uint8_t stream);

  TableConfig config_;
  mutable std::mutex mu_;
  std::unique_ptr<Sampler> sampler_;
  FifoRemover remover_;
  RateLimiter limiter_;
  std::mt19937_64 rng_;
  std::unordered_map<uint64_t, Item> items_;
  std::map<FrameKey, StoredFrame> frames_;
  uint64_t next_key_ = 1;
  double max_priority_ = 1.0;
  bool closed_ = false;
  TableStats stats_;
};

}  // namespace trackgym::replay
