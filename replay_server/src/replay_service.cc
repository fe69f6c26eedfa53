#include "trackgym/replay/replay_service.h"

#include <trackgym/msg/Common.h>
#include <spdlog/spdlog.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>

#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/deadline.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/process_status.h"
#include "trackgym/replay/table_restore.h"

namespace trackgym::replay {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

ReplayService::ReplayService(std::shared_ptr<DdsParticipant> participant, Table* table,
                             const ReplayConfig& config, const ModelContract& model)
    : participant_(participant),
      table_(table),
      config_(config),
      experience_(participant, topics::kExperience,
                  [model](const msg::Sequence& s) { return ValidateSequenceForModel(s, model); }),
      requests_(participant, topics::kSampleRequests,
                [](const msg::SampleRequest& r) { return ValidateSampleRequest(r); }),
      priorities_(participant, topics::kPriorityUpdates,
                  [](const msg::PriorityUpdate& u) { return ValidatePriorityUpdate(u); }),
      batches_(participant, topics::kSampleBatches),
      status_(participant, topics::kStatus),
      acknowledger_(participant) {
  if (!config_.log_dir.empty()) {
    log_ = std::make_unique<ExperienceLogWriter>(config_.log_dir, uint64_t(config_.log_segment_mb) << 20);
  }
  if (!config_.feed_log_dir.empty()) {
    feeder_ = std::make_unique<LogFeeder>(config_.feed_log_dir, config_.feed_epochs, table_, model);
  }
  if (!config_.checkpoint_dir.empty()) {
    const auto found = CompleteCheckpoints(config_.checkpoint_dir, kTableCheckpointMarker);
    if (!found.empty()) checkpoints_written_ = found.back().first;
  }
}

ReplayService::~ReplayService() { Stop(); }

void ReplayService::Start() {
  threads_.emplace_back([this] { IngestLoop(); });
  threads_.emplace_back([this] { ServeLoop(); });
  threads_.emplace_back([this] { PriorityLoop(); });
  threads_.emplace_back([this] { StatusLoop(); });
  if (!config_.checkpoint_dir.empty()) threads_.emplace_back([this] { CheckpointLoop(); });
  if (feeder_) threads_.emplace_back([this] { FeedLoop(); });
}

void ReplayService::FeedLoop() {
  spdlog::info("feeding the experience log {} ({})", config_.feed_log_dir,
               config_.feed_epochs == 0 ? std::string("until the run ends")
                                        : std::to_string(config_.feed_epochs) + " rounds");
  const Status s = feeder_->Run();
  const LogFeeder::Position p = feeder_->position();
  if (!s.ok()) {
    spdlog::error("experience log feed: {}", s.ToString());
  } else {
    spdlog::info("experience log feed ended in round {}: {} sequences fed, {} skipped", p.epoch, p.fed, p.skipped);
  }
}

void ReplayService::Stop() {
  stop_.Stop();
  if (feeder_) feeder_->Stop();
  experience_.Close();
  requests_.Close();
  priorities_.Close();
  for (auto& t : threads_) t.join();
  threads_.clear();
}

void ReplayService::IngestLoop() {
  msg::Sequence sequence;
  while (!stop_.stopped()) {
    if (!experience_.Take(100ms, &sequence).ok()) continue;
    // Logged after its insertion: a record in a segment before a
    // checkpoint's LOG_FROM is in that checkpoint.
    std::optional<msg::Sequence> logged;
    if (log_) logged = sequence;
    const uint32_t actor_id = sequence.actor_id();
    const uint64_t episode_id = sequence.episode_id();
    const uint32_t sequence_index = sequence.sequence_index();
    // Waits here while the rate limiter holds inserts back (back-pressure).
    bool inserted = false;
    while (!stop_.stopped()) {
      // An insert that times out leaves `sequence` untouched for the retry.
      const Status s = table_->Insert(std::move(sequence), 100ms);
      if (s.ok()) {
        inserted = true;
        (void)acknowledger_.Acknowledge(actor_id, episode_id, sequence_index);  // a failure: the next one says it
        break;
      }
      if (s.code() != StatusCode::kTimeout) return;  // closed
    }
    if (inserted && logged) {
      std::lock_guard<std::mutex> lock(log_mu_);
      const Status s = log_->Append(*logged);
      // A full disk fails every append: said at the start, every 1000th and at the end.
      if (!s.ok()) {
        ++log_failures_;
        if (++failing_appends_ == 1 || failing_appends_ % 1000 == 0) {
          spdlog::error("{} ({} sequences not logged so far; they are in the table)", s.ToString(),
                        failing_appends_);
        }
      } else if (failing_appends_ > 0) {
        spdlog::info("experience log written again after {} sequences it could not log", failing_appends_);
        failing_appends_ = 0;
      }
    }
  }
}

void ReplayService::ServeLoop() {
  std::map<std::string, std::pair<msg::SampleRequest, uint32_t>> credits;  // learner → (request, credits)
  while (!stop_.stopped()) {
    msg::SampleRequest request;
    const bool waiting = std::any_of(credits.begin(), credits.end(), [](const auto& c) { return c.second.second > 0; });
    while (requests_.Take(waiting ? 0ms : 100ms, &request).ok()) {
      auto& entry = credits[request.learner_id()];
      entry.first = request;
      entry.second = std::min<uint32_t>(entry.second + request.credits(),
                                        static_cast<uint32_t>(config_.max_credits_per_learner));
      if (stop_.stopped()) return;
    }
    for (auto& [learner, entry] : credits) {
      if (entry.second == 0 || stop_.stopped()) continue;
      SampledBatch sampled;
      const Status s = table_->Sample(entry.first.batch_size(), 100ms, &sampled);
      if (s.code() == StatusCode::kUnavailable) return;
      if (!s.ok()) continue;
      msg::SampleBatch batch;
      batch.schema_version(msg::WIRE_SCHEMA_VERSION);
      batch.learner_id(learner);
      batch.request_id(entry.first.request_id());
      batch.table_size(sampled.table_size);
      batch.keys(sampled.keys);
      batch.probabilities(sampled.probabilities);
      batch.importance_weights(sampled.importance_weights);
      batch.sequences(std::move(sampled.sequences));
      if (batches_.Write(batch).ok()) {
        --entry.second;
        ++batches_sent_;
      }
    }
  }
}

void ReplayService::PriorityLoop() {
  msg::PriorityUpdate update;
  while (!stop_.stopped()) {
    if (!priorities_.Take(100ms, &update).ok()) continue;
    table_->UpdatePriorities(std::vector<uint64_t>(update.keys().begin(), update.keys().end()),
                             update.priorities());
  }
}

void ReplayService::StatusLoop() {
  const auto start = std::chrono::steady_clock::now();
  while (!stop_.WaitFor(std::chrono::duration<double>(config_.status_period_s))) {
    PublishStatus(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
}

void ReplayService::CheckpointLoop() {
  // A checkpoint of a full table is seconds of copying, checksumming and
  // writing gigabytes. On a machine whose cores the actors and the learner
  // keep busy, it takes what they leave rather than their share: the
  // learner slowed to 1-5 updates/s for ~15 s at every checkpoint at nice 0.
  // Linux keeps a nice value per thread; raising it needs no privilege.
  const auto self = static_cast<id_t>(::gettid());
  errno = 0;
  const int nice = ::getpriority(PRIO_PROCESS, self);  // -1 is a valid value: errno tells
  if (errno != 0 || ::setpriority(PRIO_PROCESS, self, std::min(nice + kCheckpointNiceIncrement, 19)) != 0) {
    spdlog::warn("replay checkpoints run at the server's priority: {}", std::strerror(errno));
  }
  auto next_checkpoint = FirstCheckpointAfter(std::chrono::steady_clock::now(), config_.checkpoint_period_s);
  while (!stop_.WaitFor(next_checkpoint - std::chrono::steady_clock::now())) {
    const auto started = std::chrono::steady_clock::now();
    if (Status s = CheckpointNow(); !s.ok()) {
      ++failed_checkpoints_;
      checkpoint_failing_ = true;
      spdlog::error("replay checkpoint failed: {}", s.ToString());
    } else {
      checkpoint_failing_ = false;
    }
    next_checkpoint = After(started, config_.checkpoint_period_s);
  }
}

void ReplayService::PublishStatus(double uptime_s) {
  const TableStats t = table_->stats();
  Counters counters;
  auto add = [&](const std::string& name, double value) { counters.emplace_back(name, value); };
  add("items", static_cast<double>(t.items));
  add("steps", static_cast<double>(t.steps));
  add("bytes", static_cast<double>(t.bytes));
  add("frames", static_cast<double>(t.frames));
  add("inserts", static_cast<double>(t.inserts));
  add("sampled_items", static_cast<double>(t.sampled_items));
  add("evicted", static_cast<double>(t.evicted));
  add("priority_updates", static_cast<double>(t.priority_updates));
  add("unknown_priority_keys", static_cast<double>(t.unknown_priority_keys));
  add("clamped_priorities", static_cast<double>(t.clamped_priorities));
  add("batches_sent", static_cast<double>(batches_sent_.load()));
  add("checkpoints", static_cast<double>(checkpoints_written_.load()));
  bool writes_failing = false;
  if (log_) {
    std::lock_guard<std::mutex> lock(log_mu_);
    add("logged", static_cast<double>(log_->records()));
    add("log_failures", static_cast<double>(log_failures_));
    writes_failing = failing_appends_ > 0;
  }
  add("failed_checkpoints", static_cast<double>(failed_checkpoints_.load()));
  if (feeder_) {
    const LogFeeder::Position p = feeder_->position();
    add("log_fed", static_cast<double>(p.fed));
    add("log_epoch", static_cast<double>(p.epoch));
    add("log_records_per_epoch", static_cast<double>(p.records_per_epoch));
    add("log_skipped", static_cast<double>(p.skipped));
  }
  add("writes_failing", writes_failing || checkpoint_failing_.load() ? 1.0 : 0.0);
  const ReaderCounters rejected = experience_.counters();
  add("rejected_sequences", static_cast<double>(rejected.rejected));
  for (const auto& [reason, count] : rejected.rejected_by_reason) add("rejected: " + reason, static_cast<double>(count));
  add("rejected_requests", static_cast<double>(requests_.counters().rejected));
  add("rejected_priority_updates", static_cast<double>(priorities_.counters().rejected));
  add("dropped_samples", static_cast<double>(rejected.rejected + requests_.counters().rejected +
                                             priorities_.counters().rejected));
  (void)status_.Write(MakeProcessStatus("replay", "replay-" + std::to_string(::getpid()), uptime_s, counters),
                      1000ms);
}

Status ReplayService::CheckpointNow() {
  if (config_.checkpoint_dir.empty()) return Status::Ok();
  std::lock_guard<std::mutex> lock(checkpoint_mu_);
  const auto started = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(config_.checkpoint_dir, ec);
  const std::string path = config_.checkpoint_dir + "/checkpoint-" + std::to_string(checkpoints_written_.load() + 1);
  // Every record in a segment before `log_from` was inserted before the
  // snapshot below; a record after it may have been too (it then comes
  // back twice on a restore: at most the few inserted in between).
  uint64_t log_from = 0;
  if (log_) {
    std::lock_guard<std::mutex> lock(log_mu_);
    if (Status s = log_->StartNewSegment(&log_from); !s.ok()) return s;
  }
  if (Status s = table_->Checkpoint(path); !s.ok()) return s;
  if (log_) {
    // Not part of the checkpoint's own atomic write: a checkpoint without
    // it restores without the log (and says so).
    if (Status s = WriteFileDurably(path + "/" + kLogFromFile, std::to_string(log_from) + "\n"); !s.ok()) return s;
  }
  ++checkpoints_written_;
  PruneCheckpoints(config_.checkpoint_dir, kTableCheckpointMarker, static_cast<size_t>(config_.keep_checkpoints));
  if (log_ && config_.log_prune) {
    const auto kept = CompleteCheckpoints(config_.checkpoint_dir, kTableCheckpointMarker);
    if (const auto oldest = LogFrom(kept.front().second)) RemoveSegmentsBefore(config_.log_dir, *oldest);
  }
  spdlog::info("replay checkpoint {} ({} items, {:.1f} s)", path, table_->stats().items,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  return Status::Ok();
}

}  // namespace trackgym::replay
