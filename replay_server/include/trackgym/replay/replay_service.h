#pragma once
// ReplayService: the replay table served over DDS.
//  - experience sequences from any number of actors are validated (bad ones
//    counted by reason and dropped) and inserted; each insert is
//    acknowledged to its actor (ExperienceAcknowledger), and while the rate
//    limiter holds inserts back, acknowledgements pause and hold actors back;
//  - sample requests give a learner credits; batches are sampled and sent
//    ahead while credits last (prefetch);
//  - priority updates are applied (keys evicted meanwhile are counted);
//  - a status heartbeat (size, inserts/s, samples/s, rejections) is
//    published every status period; checkpoints are written periodically,
//    by a thread of their own, kCheckpointNiceIncrement nicer, so that neither the
//    heartbeat nor other processes wait for one;
//  - with log_dir set, every inserted sequence is appended to the experience
//    log, after its insertion; each checkpoint starts a new log segment and
//    records its number in the checkpoint (kLogFromFile, table_restore.h), so that a restore
//    can replay what arrived after it (RestoreNewestCheckpoint); with
//    log_prune, segments every kept checkpoint holds are deleted;
//  - with feed_log_dir set, a LogFeeder inserts that log's records as if
//    they came from actors (its position is in the status heartbeat).
// Start() spawns its threads; Stop() wakes and joins them (thread-safe,
// idempotent). Construction throws std::runtime_error when DDS refuses.

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "trackgym/common/application.h"
#include "trackgym/common/dds_participant.h"
#include "trackgym/common/experience_acknowledger.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"
#include "trackgym/replay/experience_log.h"
#include "trackgym/replay/log_feeder.h"
#include "trackgym/replay/replay_config.h"
#include "trackgym/replay/table.h"

namespace trackgym::replay {

class ReplayService {
 public:
  // How much nicer than the server the periodic checkpoints' thread runs
  // (the final checkpoint, on shutdown, is written at the caller's).
  static constexpr int kCheckpointNiceIncrement = 10;

  // Sequences that do not fit `model` (the run's; default: any) are counted and dropped.
  ReplayService(std::shared_ptr<DdsParticipant> participant, Table* table, const ReplayConfig& config,
                const ModelContract& model = {});
  ~ReplayService();

  void Start();
  void Stop();
  // Writes a checkpoint now (if checkpoint_dir is set) and prunes old ones
  // (and, with log_prune, the log segments they all hold). Any thread.
  Status CheckpointNow();

 private:
  void IngestLoop();
  void ServeLoop();
  void PriorityLoop();
  void StatusLoop();
  void CheckpointLoop();
  void FeedLoop();
  void PublishStatus(double uptime_s);

  std::shared_ptr<DdsParticipant> participant_;
  Table* table_;
  ReplayConfig config_;
  TopicReader<msg::Sequence> experience_;
  TopicReader<msg::SampleRequest> requests_;
  TopicReader<msg::PriorityUpdate> priorities_;
  TopicWriter<msg::SampleBatch> batches_;
  TopicWriter<msg::ProcessStatus> status_;
  ExperienceAcknowledger acknowledger_;  // used by the ingest thread only
  std::mutex log_mu_;  // guards log_: appended by the ingest thread, a new segment at every checkpoint
  std::unique_ptr<ExperienceLogWriter> log_;
  std::unique_ptr<LogFeeder> feeder_;
  uint64_t log_failures_ = 0;     // guarded by log_mu_: appends that failed
  uint64_t failing_appends_ = 0;  // guarded by log_mu_: failed appends since the last good one
  StopToken stop_;
  std::vector<std::thread> threads_;
  std::mutex checkpoint_mu_;
  std::atomic<uint64_t> checkpoints_written_{0};  // written under checkpoint_mu_, read by the heartbeat
  std::atomic<uint64_t> failed_checkpoints_{0};  // periodic ones that could not be written
  std::atomic<bool> checkpoint_failing_{false};  // the newest periodic one failed
  std::atomic<uint64_t> batches_sent_{0};
  std::atomic<uint64_t> rejected_updates_{0};
};

}  // namespace trackgym::replay
