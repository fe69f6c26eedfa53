#pragma once
// LearnerService: the training loop of a cluster's learner, over a
// LearnerLink.
//  - credits: `prefetch_batches` sample requests' worth at start, one more
//    per batch received; when no batch came for `re_request_after` (a
//    restarted replay server forgets credits, requests are volatile), the
//    full prefetch is asked for again;
//  - each batch (for this learner's id; others are ignored) is trained on
//    (R2d2Learner) and its new priorities sent back under the batch's keys;
//    a batch that does not fit the model is counted and dropped;
//  - weights are broadcast at start, every training.weights_period updates
//    and at the end, versioned updates + 1 within this incarnation;
//  - episode results are appended to episodes.csv, feed the curriculum
//    (published when its level changes) and the episode count that
//    training.max_episodes and checkpoint_at_episodes (marks/episodes-<N>)
//    follow;
//  - every training.status_period_s a status heartbeat and a metrics.jsonl
//    line; checkpoints (checkpoints/checkpoint-<updates>, the newest
//    keep_checkpoints kept) every checkpoint_period_s and at the end, with
//    training_state.yaml (TrainingState: curriculum level, episodes,
//    training time summed over resumes) beside them; a full disk holds
//    records back in memory and counts failed checkpoints.
// Construction resumes from the newest checkpoint that loads (with
// `resume`), else starts from training.init_from's weights (checkpoint-0);
// it throws std::runtime_error when neither is possible. Run() blocks until
// `stop` or a training limit; call it once, from one thread.

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "trackgym/common/application.h"
#include "trackgym/common/record_file.h"
#include "trackgym/common/wire_enums.h"
#include "trackgym/learner/curriculum_tracker.h"
#include "trackgym/learner/learner_link.h"
#include "trackgym/learner/learner_service_config.h"

namespace trackgym::learner {

class R2d2Learner;  // by pointer, so that this header needs no LibTorch

struct LearnerServiceTiming {
  std::chrono::milliseconds batch_wait{100};        // between checks for results, reports, stop
  std::chrono::milliseconds re_request_after{5000};  // without a batch
};

class LearnerService {
 public:
  static constexpr const char* kLearnerId = "learner";  // the id its requests and batches carry

  LearnerService(const LearnerServiceConfig& config, std::string run_dir, bool resume, LearnerLink* link,
                 LearnerServiceTiming timing = {});
  ~LearnerService();

  // Returns the process exit code (0).
  int Run(const StopToken& stop);

  const R2d2Learner& learner() const { return *learner_; }  // include trackgym/learner/r2d2_learner.h
  int64_t episodes() const { return episodes_; }
  uint64_t bad_batches() const { return bad_batches_; }

 private:
  using Clock = std::chrono::steady_clock;

  // Sums over one status period.
  struct PeriodStats {
    int updates = 0;
    double loss = 0, mean_q = 0, grad_norm = 0, policy_lag = 0;
    double learned_steps = 0;
    double wait_s = 0;
    Clock::time_point start = Clock::now();
  };

  bool Finished() const;
  void InitialWeights();
  bool Resume();
  // A resumed run counts on from the episodes of its training state (0 when
  // there was no checkpoint to resume): rows of episodes.csv past that count
  // recorded episodes whose learning was lost with the process, and are
  // dropped, so that row N is episode N of the run. Throws when the file
  // cannot be rewritten.
  void KeepCountedEpisodeRows() const;
  uint64_t WeightsVersion() const;
  void PublishWeights();
  void PublishCurriculum();
  void RequestBatches(uint32_t credits);
  void Train(const msg::SampleBatch& batch);
  void DrainEpisodeResults();
  void SaveEpisodeMarks();
  double RecentSuccessRate() const;
  void MaybeReport();
  void FlushRecords();
  void SaveTrainingState();
  void Checkpoint();
  int Finish();

  LearnerServiceConfig config_;
  std::string run_dir_;
  std::string checkpoint_dir_;
  LearnerLink* link_;
  LearnerServiceTiming timing_;
  std::unique_ptr<R2d2Learner> learner_;
  CurriculumTracker curriculum_;
  BlobDtype weights_dtype_;
  std::optional<RecordFile> metrics_;
  std::optional<RecordFile> episodes_csv_;
  bool records_held_back_ = false;
  uint64_t failed_checkpoints_ = 0;
  bool checkpoint_failing_ = false;  // the newest checkpoint could not be written
  Clock::time_point start_ = Clock::now();  // of Run(); of construction for checkpoint-0
  double earlier_train_seconds_ = 0;        // of the learner processes before a resume
  PeriodStats period_;
  std::deque<bool> recent_success_;
  uint64_t request_id_ = 0;
  uint64_t weights_version_ = 0;
  // Versions restart from the checkpoint's update count after a restart:
  // actors compare them only within one incarnation (this process).
  const uint64_t incarnation_ = (uint64_t{std::random_device{}()} << 32) | std::random_device{}();
  uint64_t table_size_ = 0;
  uint64_t bad_batches_ = 0;
  int64_t episodes_ = 0;
  double learning_rate_;
};

}  // namespace trackgym::learner
