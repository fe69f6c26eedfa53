#include "trackgym/replay/table.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "trackgym/common/cdr_codec.h"
#include "trackgym/common/checksum.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/common/durable_file_writer.h"
#include "trackgym/common/frame_codec.h"

namespace trackgym::replay {

namespace fs = std::filesystem;

namespace {

constexpr double kMinPriority = 1e-6;  // keeps every item samplable
constexpr char kMagic[] = "TGREPLAY1\n";

template <typename T>
void Put(std::string* out, const T& v) {
  out->append(reinterpret_cast<const char*>(&v), sizeof(v));
}

template <typename T>
bool Get(const std::string& in, size_t* pos, T* v) {
  if (*pos + sizeof(T) > in.size()) return false;
  std::memcpy(v, in.data() + *pos, sizeof(T));
  *pos += sizeof(T);
  return true;
}

uint64_t MetaBytes(const msg::Sequence& s) {
  return 4 * (s.lstm_h().size() + s.lstm_c().size() + s.vector_obs().size() + s.rewards().size() +
              s.discounts().size()) +
         s.actions().size() + s.step_end().size() + 128;
}

}  // namespace

std::vector<double> ImportanceWeights(const std::vector<double>& probabilities, uint64_t table_size,
                                      double exponent) {
  std::vector<double> w(probabilities.size());
  double largest = 0;
  for (size_t i = 0; i < w.size(); ++i) {
    w[i] = std::pow(static_cast<double>(table_size) * probabilities[i], -exponent);
    largest = std::max(largest, w[i]);
  }
  for (double& v : w) v /= largest;
  return w;
}

double AnnealedImportanceExponent(double start, int64_t sampled, int64_t anneal_samples) {
  const double progress = std::min(1.0, static_cast<double>(sampled) / static_cast<double>(anneal_samples));
  return start + (1.0 - start) * progress;
}

Table::Table(const TableConfig& config)
    : config_(config),
      sampler_(config.sampler == "uniform" ? MakeUniformSampler() : MakePrioritizedSampler(config.priority_exponent)),
      limiter_(config.rate_limiter()),
      rng_(config.seed) {
  config_.Validate();
}

Table::FrameKey Table::KeyOf(const msg::Sequence& meta, uint8_t stream, size_t position) {
  const int64_t first = static_cast<int64_t>(meta.first_step()) - static_cast<int64_t>(meta.history_frames());
  return FrameKey{meta.actor_id(), meta.episode_id(), first + static_cast<int64_t>(position), stream};
}

std::vector<Table::SharedFrame> Table::StoreFramesLocked(const msg::Sequence& meta, std::vector<msg::Frame>&& frames,
                                                         uint8_t stream, uint64_t* new_bytes) {
  std::vector<SharedFrame> stored;
  stored.reserve(frames.size());
  for (size_t p = 0; p < frames.size(); ++p) {
    auto [it, fresh] = frames_.try_emplace(KeyOf(meta, stream, p));
    if (fresh) {
      it->second.frame = std::make_shared<const msg::Frame>(CompressForStorage(std::move(frames[p])));
      *new_bytes += it->second.frame->data().size() + 32;
    }
    ++it->second.refs;
    stored.push_back(it->second.frame);
  }
  return stored;
}

void Table::ReleaseFramesLocked(const msg::Sequence& meta, size_t count, uint8_t stream) {
  for (size_t p = 0; p < count; ++p) {
    auto frame = frames_.find(KeyOf(meta, stream, p));
    if (--frame->second.refs == 0) {
      stats_.bytes -= frame->second.frame->data().size() + 32;
      frames_.erase(frame);
    }
  }
}

msg::Sequence Table::SharedSequence::Copy() const {
  msg::Sequence s = *meta;
  s.depth_frames().reserve(depth.size());
  for (const SharedFrame& f : depth) s.depth_frames().push_back(*f);
  s.rgb_frames().reserve(rgb.size());
  for (const SharedFrame& f : rgb) s.rgb_frames().push_back(*f);
  return s;
}

double Table::ClampPriorityLocked(double priority) {
  if (priority > config_.max_priority) {
    ++stats_.clamped_priorities;
    return config_.max_priority;
  }
  return std::max(priority, kMinPriority);
}

uint64_t Table::InsertLocked(msg::Sequence&& sequence, double priority, uint64_t key) {
  Item item;
  uint64_t frame_bytes = 0;
  item.contents.depth = StoreFramesLocked(sequence, std::move(sequence.depth_frames()), 0, &frame_bytes);
  item.contents.rgb = StoreFramesLocked(sequence, std::move(sequence.rgb_frames()), 1, &frame_bytes);
  sequence.depth_frames().clear();
  sequence.rgb_frames().clear();
  auto meta = std::make_shared<const msg::Sequence>(std::move(sequence));
  item.priority = ClampPriorityLocked(priority);
  item.bytes = MetaBytes(*meta);
  stats_.bytes += item.bytes + frame_bytes;
  stats_.steps += meta->num_steps();
  item.contents.meta = std::move(meta);
  sampler_->Insert(key, item.priority);
  remover_.Insert(key);
  max_priority_ = std::max(max_priority_, item.priority);
  items_.emplace(key, std::move(item));
  next_key_ = std::max(next_key_, key + 1);
  return key;
}

void Table::DeleteLocked(uint64_t key) {
  auto it = items_.find(key);
  if (it == items_.end()) return;
  const SharedSequence& contents = it->second.contents;
  ReleaseFramesLocked(*contents.meta, contents.depth.size(), 0);
  ReleaseFramesLocked(*contents.meta, contents.rgb.size(), 1);
  stats_.bytes -= it->second.bytes;
  stats_.steps -= contents.meta->num_steps();
  sampler_->Delete(key);
  remover_.Delete(key);
  items_.erase(it);
}

void Table::EvictLocked() {
  const uint64_t max_bytes = static_cast<uint64_t>(config_.max_megabytes) << 20;
  while (items_.size() > 1 &&
         (stats_.steps > static_cast<uint64_t>(config_.max_steps) || stats_.bytes > max_bytes)) {
    const auto oldest = remover_.PopOldest();
    if (!oldest) break;
    DeleteLocked(*oldest);
    ++stats_.evicted;
  }
}

Status Table::Insert(msg::Sequence&& sequence, std::chrono::nanoseconds timeout, uint64_t* key) {
  std::unique_lock<std::mutex> lock(mu_);
  if (closed_) return Status::Unavailable("replay table closed");
  if (Status s = limiter_.AwaitCanInsert(lock, timeout); !s.ok()) return s;
  const double priority = sequence.initial_priority() > 0 ? sequence.initial_priority() : max_priority_;
  const uint64_t k = InsertLocked(std::move(sequence), priority, next_key_);
  if (key) *key = k;
  ++stats_.inserts;
  limiter_.Inserted();
  EvictLocked();
  return Status::Ok();
}

Status Table::Sample(size_t batch_size, std::chrono::nanoseconds timeout, SampledBatch* out) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  SampledBatch batch;
  std::vector<SharedSequence> picked_items;
  picked_items.reserve(batch_size);
  {
    std::unique_lock<std::mutex> lock(mu_);
    for (size_t i = 0; i < batch_size; ++i) {
      if (closed_) return Status::Unavailable("replay table closed");
      const auto left =
          std::max(deadline - std::chrono::steady_clock::now(), std::chrono::steady_clock::duration::zero());
      if (Status s = limiter_.AwaitCanSample(lock, left); !s.ok()) return s;
      const SampledKey picked = sampler_->Sample(rng_);
      batch.keys.push_back(picked.key);
      batch.probabilities.push_back(picked.probability);
      picked_items.push_back(items_.at(picked.key).contents);
      limiter_.Sampled();
    }
    batch.table_size = items_.size();
    batch.importance_exponent = AnnealedImportanceExponent(
        config_.importance_exponent, static_cast<int64_t>(stats_.sampled_items), config_.importance_anneal_samples);
    stats_.sampled_items += batch_size;
  }
  batch.importance_weights = ImportanceWeights(batch.probabilities, batch.table_size, batch.importance_exponent);
  batch.sequences.reserve(picked_items.size());
  for (const SharedSequence& item : picked_items) batch.sequences.push_back(item.Copy());
  *out = std::move(batch);
  return Status::Ok();
}

void Table::UpdatePriorities(const std::vector<uint64_t>& keys, const std::vector<double>& priorities) {
  std::lock_guard<std::mutex> lock(mu_);
  for (size_t i = 0; i < keys.size() && i < priorities.size(); ++i) {
    auto it = items_.find(keys[i]);
    if (it == items_.end()) {
      ++stats_.unknown_priority_keys;
      continue;
    }
    it->second.priority = ClampPriorityLocked(priorities[i]);
    max_priority_ = std::max(max_priority_, it->second.priority);
    sampler_->Update(keys[i], it->second.priority);
    ++stats_.priority_updates;
  }
}

void Table::Preload(msg::Sequence&& sequence) {
  std::lock_guard<std::mutex> lock(mu_);
  const double priority = sequence.initial_priority() > 0 ? sequence.initial_priority() : max_priority_;
  InsertLocked(std::move(sequence), priority, next_key_);
  ++stats_.inserts;
  EvictLocked();
}

void Table::BalanceRateLimiter() {
  std::lock_guard<std::mutex> lock(mu_);
  const auto inserts = static_cast<int64_t>(stats_.inserts);
  const double centre = config_.samples_per_insert * static_cast<double>(config_.min_size_to_sample);
  const double samples = std::max(0.0, static_cast<double>(inserts) * config_.samples_per_insert - centre);
  limiter_.Reset(inserts, static_cast<int64_t>(samples));
}

void Table::Close() {
  std::lock_guard<std::mutex> lock(mu_);
  closed_ = true;
  limiter_.Cancel();
}

TableStats Table::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  TableStats s = stats_;
  s.items = items_.size();
  s.frames = frames_.size();
  return s;
}

Status Table::Checkpoint(const std::string& dir) const {
  struct Entry {
    uint64_t key;
    double priority;
    SharedSequence contents;
  };
  std::string header(kMagic);
  std::vector<Entry> entries;
  {
    std::lock_guard<std::mutex> lock(mu_);
    Put(&header, next_key_);
    Put(&header, max_priority_);
    Put(&header, limiter_.inserts());
    Put(&header, limiter_.samples());
    Put(&header, stats_.sampled_items);
    Put(&header, static_cast<uint64_t>(items_.size()));
    entries.reserve(items_.size());
    for (const auto& [key, item] : items_) entries.push_back(Entry{key, item.priority, item.contents});
  }
  // Insertion order (keys increase), so that a restored table evicts as this one would.
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
  const std::string tmp = dir + ".tmp-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) return Status::Internal("cannot create " + tmp + ": " + ec.message());
  auto fail = [&](Status s) {
    fs::remove_all(tmp, ec);
    return s;
  };
  // Streamed item by item: the table is gigabytes, and building the file
  // in memory first held twice that at once.
  DurableFileWriter table_file(tmp + "/table.bin");
  Status written = table_file.Append(header);
  std::string item;
  for (size_t i = 0; i < entries.size() && written.ok(); ++i) {
    const std::vector<uint8_t> bytes = SerializeMessage(entries[i].contents.Copy());
    // Frames the table evicted meanwhile are freed as we go, not at the end.
    entries[i].contents = SharedSequence{};
    item.clear();
    Put(&item, entries[i].key);
    Put(&item, entries[i].priority);
    Put(&item, static_cast<uint64_t>(bytes.size()));
    item.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    written = table_file.Append(item);
  }
  if (written.ok()) written = table_file.Finish();
  if (!written.ok()) return fail(written);
  char done[64];
  std::snprintf(done, sizeof(done), "%llu %x\n", static_cast<unsigned long long>(table_file.size()),
                table_file.crc32());
  // The DONE marker last: a checkpoint without it is never restored. A
  // failed write (a full disk) leaves nothing behind.
  if (Status s = WriteFileDurably(tmp + "/DONE", done); !s.ok()) return fail(s);
  return PublishDirectory(tmp, dir);
}

Status Table::Restore(const std::string& dir) {
  const fs::path root(dir);
  std::ifstream done(root / "DONE");
  uint64_t size = 0;
  uint32_t crc = 0;
  if (!(done >> size >> std::hex >> crc)) {
    return Status::DataLoss("replay checkpoint " + dir + " is incomplete (no DONE marker)");
  }
  std::error_code ec;
  const uint64_t on_disk = fs::file_size(root / "table.bin", ec);
  std::string data;
  if (!ec && on_disk == size) {
    // Read in place, not through a stream buffer: one copy of gigabytes, not two.
    data.resize(size);
    std::ifstream in(root / "table.bin", std::ios::binary);
    if (!in.read(data.data(), static_cast<std::streamsize>(size))) data.clear();
  }
  if (data.size() != size || Crc32(data.data(), data.size()) != crc) {
    return Status::DataLoss("replay checkpoint " + dir + ": table.bin does not match its DONE marker");
  }
  if (data.compare(0, std::strlen(kMagic), kMagic) != 0) return Status::DataLoss("not a replay checkpoint");
  size_t pos = std::strlen(kMagic);
  uint64_t next_key = 0, sampled = 0, count = 0;
  double max_priority = 0;
  int64_t inserts = 0, samples = 0;
  if (!Get(data, &pos, &next_key) || !Get(data, &pos, &max_priority) || !Get(data, &pos, &inserts) ||
      !Get(data, &pos, &samples) || !Get(data, &pos, &sampled) || !Get(data, &pos, &count)) {
    return Status::DataLoss("replay checkpoint header truncated");
  }
  std::vector<std::tuple<uint64_t, double, msg::Sequence>> entries;
  for (uint64_t i = 0; i < count; ++i) {
    uint64_t key = 0, length = 0;
    double priority = 0;
    // Compared without adding: a length near 2^64 must not wrap around.
    if (!Get(data, &pos, &key) || !Get(data, &pos, &priority) || !Get(data, &pos, &length) ||
        length > data.size() - pos) {
      return Status::DataLoss("replay checkpoint item truncated");
    }
    msg::Sequence s;
    if (!DeserializeMessage(reinterpret_cast<const uint8_t*>(data.data() + pos), length, &s)) {
      return Status::DataLoss("replay checkpoint item does not decode");
    }
    pos += length;
    entries.emplace_back(key, priority, std::move(s));
  }
  std::lock_guard<std::mutex> lock(mu_);
  for (auto it = items_.begin(); it != items_.end(); it = items_.begin()) DeleteLocked(it->first);
  while (remover_.PopOldest()) {
  }
  for (auto& [key, priority, s] : entries) InsertLocked(std::move(s), priority, key);
  next_key_ = next_key;
  max_priority_ = max_priority;
  stats_.sampled_items = sampled;
  stats_.inserts = static_cast<uint64_t>(inserts);
  limiter_.Reset(inserts, samples);
  return Status::Ok();
}

}  // namespace trackgym::replay
