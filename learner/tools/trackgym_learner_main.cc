// trackgym-learner: the training process of a cluster. Samples prioritized
// sequence batches from the replay server (with prefetch credits), trains the
// Q-network (R2d2Learner), sends the new priorities back, broadcasts weights
// every K updates, raises the curriculum level from the actors' episode
// results, checkpoints, and writes metrics into the run directory:
//   metrics.jsonl  one JSON object per status period (loss, mean Q, updates/s,
//                  trained steps/s, data-wait fraction, weights version, ...)
//   episodes.csv   one row per episode any actor finished
//   checkpoints/   checkpoint-<updates>, the newest `keep_checkpoints`
//
//   trackgym-learner --config run/config.yaml --run-dir run [--resume] [--set key=value]
//
// Stops on SIGINT/SIGTERM or after training.max_updates or max_episodes,
// with a checkpoint. training.checkpoint_at_episodes adds checkpoints at
// episode counts (marks/episodes-<N>); training.init_from starts a fresh run
// from another run's network weights.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <chrono>
#include <random>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <optional>
#include <sstream>

#include "trackgym/common/application.h"
#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/deadline.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/common/memory_reuse.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/process_status.h"
#include "trackgym/common/record_file.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"
#include "trackgym/config/trackgym_config.h"
#include "trackgym/learner/batch_builder.h"
#include "trackgym/learner/curriculum_tracker.h"
#include "trackgym/learner/r2d2_learner.h"
#include "trackgym/learner/weights_message.h"

namespace trackgym::learner {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr char kCheckpointMarker[] = "MANIFEST";  // R2d2Learner::SaveCheckpoint writes it last
constexpr char kLearnerId[] = "learner";
constexpr int kSuccessWindow = 100;                // episodes in the reported success rate

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// What a resumed run needs besides the learner checkpoint.
struct TrainingState {
  int curriculum_level = 0;
  int64_t episodes = 0;  // ended episodes of all actors, the count episode marks follow
  template <typename A> void Serialize(A* a) {
    a->Visit("curriculum_level", &curriculum_level);
    a->Visit("episodes", &episodes);
  }
  void Validate() const {}
};

// Sums over one status period.
struct PeriodStats {
  int updates = 0;
  double loss = 0, mean_q = 0, grad_norm = 0, policy_lag = 0;
  double learned_steps = 0;
  double wait_s = 0;
  Clock::time_point start = Clock::now();
};

class LearnerApp : public Application {
 public:
  LearnerApp(const TrackGymConfig& config, std::string run_dir, bool resume)
      : config_(config),
        run_dir_(std::move(run_dir)),
        checkpoint_dir_(run_dir_ + "/checkpoints"),
        learner_(config.model, config.learner),
        curriculum_(config.training.curriculum, config.env.curriculum.level, config.env.curriculum.max_level),
        participant_(std::make_shared<DdsParticipant>(config.transport, "trackgym-learner", SecurityRole::kLearner)),
        requests_(participant_, topics::kSampleRequests),
        batches_(participant_, topics::kSampleBatches,
                 [](const msg::SampleBatch& b) { return ValidateSampleBatch(b); },
                 static_cast<size_t>(config.training.prefetch_batches) + 2),
        priorities_(participant_, topics::kPriorityUpdates),
        weights_(participant_, topics::kWeights),
        results_(participant_, topics::kEpisodeResults,
                 [](const msg::EpisodeResult& r) { return ValidateEpisodeResult(r); }, 1024),
        curriculum_writer_(participant_, topics::kCurriculum),
        status_(participant_, topics::kStatus),
        weights_dtype_(config.training.weights_dtype == "float16" ? BlobDtype::kFloat16 : BlobDtype::kFloat32) {
    fs::create_directories(checkpoint_dir_);
    if (!resume || !Resume()) InitialWeights();
    metrics_.emplace(run_dir_ + "/metrics.jsonl");
    const bool new_episodes_file = !fs::exists(run_dir_ + "/episodes.csv");
    episodes_csv_.emplace(run_dir_ + "/episodes.csv");
    if (new_episodes_file) {
      episodes_csv_->Append("time_s,actor,episode_id,return,steps,success,termination,curriculum_level,weights_version");
    }
  }

  int run() override {
    start_ = Clock::now();
    PublishWeights();
    PublishCurriculum();
    while (!stop_.stopped() && !requests_.WaitForReaders(1, 500ms).ok()) {
    }
    if (stop_.stopped()) return Finish();
    spdlog::info("learner: replay server found; training from update {}", learner_.updates());
    RequestBatches(static_cast<uint32_t>(config_.training.prefetch_batches));
    auto last_batch = Clock::now();
    auto next_checkpoint = FirstCheckpointAfter(Clock::now(), config_.training.checkpoint_period_s);
    while (!stop_.stopped() && !Finished()) {
      msg::SampleBatch batch;
      const auto wait_start = Clock::now();
      const Status got = batches_.Take(100ms, &batch);
      period_.wait_s += Seconds(Clock::now() - wait_start);
      DrainEpisodeResults();
      MaybeReport();
      if (!got.ok()) {
        // Requests are volatile: re-ask if the server restarted or missed one.
        if (Clock::now() - last_batch > 5s) {
          RequestBatches(static_cast<uint32_t>(config_.training.prefetch_batches));
          last_batch = Clock::now();
        }
        continue;
      }
      if (batch.learner_id() != kLearnerId) continue;
      last_batch = Clock::now();
      RequestBatches(1);
      Train(batch);
      if (Clock::now() >= next_checkpoint) {
        Checkpoint();
        next_checkpoint = After(Clock::now(), config_.training.checkpoint_period_s);
      }
    }
    return Finish();
  }

  void stop() override { stop_.Stop(); }

 private:
  // training.max_updates or training.max_episodes reached.
  bool Finished() const {
    const TrainingConfig& t = config_.training;
    return (t.max_updates > 0 && learner_.updates() >= t.max_updates) ||
           (t.max_episodes > 0 && episodes_ >= t.max_episodes);
  }

  void InitialWeights() {
    const std::string& from = config_.training.init_from;
    if (from.empty()) return;
    if (Status s = learner_.LoadWeights(from); !s.ok()) {
      throw std::runtime_error("training.init_from " + from + ": " + s.ToString());
    }
    spdlog::info("initial network weights from {}", from);
    Checkpoint();  // checkpoint-0: the transferred policy, evaluated before any training here
  }

  // False when there is nothing to resume from.
  bool Resume() {
    if (CompleteCheckpoints(checkpoint_dir_, kCheckpointMarker).empty()) {
      spdlog::warn("--resume: no checkpoint in {}; starting fresh", checkpoint_dir_);
      return false;
    }
    Status refused;
    const std::string latest = LoadNewestCheckpoint(
        checkpoint_dir_, kCheckpointMarker, [&](const std::string& path) { return learner_.LoadCheckpoint(path); },
        &refused);
    if (latest.empty()) throw std::runtime_error("--resume: no checkpoint in " + checkpoint_dir_ + " loads: " + refused.ToString());
    const std::string state_file = run_dir_ + "/training_state.yaml";
    if (fs::exists(state_file)) {
      const auto state = LoadConfig<TrainingState>(state_file, {});
      curriculum_ = CurriculumTracker(config_.training.curriculum, state.curriculum_level,
                                      config_.env.curriculum.max_level, static_cast<uint64_t>(state.episodes));
      episodes_ = state.episodes;
    }
    spdlog::info("resumed from {} (update {}, episode {}, curriculum level {})", latest, learner_.updates(),
                 episodes_, curriculum_.level());
    return true;
  }

  uint64_t WeightsVersion() const { return static_cast<uint64_t>(learner_.updates()) + 1; }

  void PublishWeights() {
    msg::Weights w = ToWeightsMessage(ExportWeights(learner_.online(), weights_dtype_), WeightsVersion(),
                                      static_cast<uint64_t>(learner_.updates()));
    w.learner_incarnation(incarnation_);
    if (Status s = weights_.Write(w); !s.ok()) spdlog::warn("weights broadcast: {}", s.ToString());
    weights_version_ = w.version();
  }

  void PublishCurriculum() {
    msg::Curriculum c;
    c.schema_version(msg::WIRE_SCHEMA_VERSION);
    c.level(static_cast<uint32_t>(curriculum_.level()));
    c.success_rate(curriculum_.success_rate());
    c.episodes(curriculum_.episodes());
    if (Status s = curriculum_writer_.Write(c); !s.ok()) spdlog::warn("curriculum: {}", s.ToString());
  }

  void RequestBatches(uint32_t credits) {
    msg::SampleRequest r;
    r.schema_version(msg::WIRE_SCHEMA_VERSION);
    r.learner_id(kLearnerId);
    r.request_id(++request_id_);
    r.batch_size(static_cast<uint32_t>(config_.training.batch_size));
    r.credits(credits);
    if (Status s = requests_.Write(r, 1000ms); !s.ok()) spdlog::warn("sample request: {}", s.ToString());
  }

  void Train(const msg::SampleBatch& batch) {
    TrainingBatch training;
    if (Status s = BuildTrainingBatch(batch, learner_.model_config(), config_.actor.sequence_length, &training);
        !s.ok()) {
      ++bad_batches_;
      spdlog::error("dropped a batch: {}", s.ToString());
      return;
    }
    const UpdateResult result = learner_.Update(training);
    msg::PriorityUpdate update;
    update.schema_version(msg::WIRE_SCHEMA_VERSION);
    update.learner_id(kLearnerId);
    update.keys(batch.keys());
    update.priorities(result.priorities);
    if (Status s = priorities_.Write(update, 1000ms); !s.ok()) spdlog::warn("priority update: {}", s.ToString());
    if (result.update % config_.training.weights_period == 0) PublishWeights();
    double lag = 0;
    for (const auto& s : batch.sequences()) lag += static_cast<double>(WeightsVersion()) - static_cast<double>(s.weights_version());
    ++period_.updates;
    period_.loss += result.loss;
    period_.mean_q += result.mean_q;
    period_.grad_norm += result.grad_norm;
    period_.policy_lag += lag / static_cast<double>(batch.sequences().size());
    period_.learned_steps += static_cast<double>(result.learned_steps);
    learning_rate_ = result.learning_rate;
    table_size_ = batch.table_size();
  }

  void DrainEpisodeResults() {
    msg::EpisodeResult r;
    while (results_.Take(0ms, &r).ok()) {
      recent_success_.push_back(r.success());
      if (recent_success_.size() > kSuccessWindow) recent_success_.pop_front();
      std::ostringstream row;
      row << Seconds(Clock::now() - start_) << ',' << r.actor_id() << ',' << r.episode_id() << ','
          << r.episode_return() << ',' << r.steps() << ',' << (r.success() ? 1 : 0) << ','
          << TerminationName(static_cast<Termination>(r.termination())) << ',' << r.curriculum_level() << ','
          << r.weights_version();
      episodes_csv_->Append(row.str());
      ++episodes_;
      if (curriculum_.Observe(r.success(), static_cast<int>(r.curriculum_level()))) {
        spdlog::info("curriculum level {} (after {} episodes)", curriculum_.level(), curriculum_.episodes());
        PublishCurriculum();
        SaveTrainingState();
      }
      SaveEpisodeMarks();
    }
  }

  // A checkpoint at each training.checkpoint_at_episodes count reached.
  void SaveEpisodeMarks() {
    for (int64_t mark : config_.training.checkpoint_at_episodes) {
      if (episodes_ < mark) break;
      const std::string path = run_dir_ + "/marks/episodes-" + std::to_string(mark);
      if (fs::exists(path)) continue;
      fs::create_directories(run_dir_ + "/marks");
      if (Status s = learner_.SaveCheckpoint(path); !s.ok()) {
        spdlog::error("episode-mark checkpoint {} failed: {}", path, s.ToString());
        continue;
      }
      spdlog::info("episode-mark checkpoint {} (update {})", path, learner_.updates());
    }
  }

  double RecentSuccessRate() const {
    if (recent_success_.empty()) return 0;
    return static_cast<double>(std::count(recent_success_.begin(), recent_success_.end(), true)) /
           static_cast<double>(recent_success_.size());
  }

  void MaybeReport() {
    const auto now = Clock::now();
    const double elapsed = Seconds(now - period_.start);
    if (elapsed < config_.training.status_period_s) return;
    const double n = std::max(1, period_.updates);
    const Counters counters{
        {"updates", static_cast<double>(learner_.updates())},
        {"updates_per_s", period_.updates / elapsed},
        {"trained_steps_per_s", period_.learned_steps / elapsed},
        {"data_wait_fraction", std::min(1.0, period_.wait_s / elapsed)},
        {"loss", period_.loss / n},
        {"mean_q", period_.mean_q / n},
        {"grad_norm", period_.grad_norm / n},
        {"learning_rate", learning_rate_},
        {"policy_lag_updates", period_.policy_lag / n},
        {"weights_version", static_cast<double>(weights_version_)},
        {"episodes", static_cast<double>(episodes_)},
        {"success_rate", RecentSuccessRate()},
        {"curriculum_level", static_cast<double>(curriculum_.level())},
        {"level_success_rate", curriculum_.success_rate()},
        {"table_size", static_cast<double>(table_size_)},
        {"bad_batches", static_cast<double>(bad_batches_)},
        {"rejected_batches", static_cast<double>(batches_.counters().rejected)},
        {"dropped_samples",
         static_cast<double>(batches_.counters().rejected + results_.counters().rejected)},
        {"failed_checkpoints", static_cast<double>(failed_checkpoints_)},
        {"writes_failing", checkpoint_failing_ || records_held_back_ ? 1.0 : 0.0}};
    (void)status_.Write(MakeProcessStatus("learner", "learner", Seconds(now - start_), counters), 500ms);
    std::ostringstream line;
    line << "{\"time_s\":" << Seconds(now - start_);
    for (const auto& [name, value] : counters) line << ",\"" << name << "\":" << value;
    line << "}";
    metrics_->Append(line.str());
    FlushRecords();
    period_ = PeriodStats{};
  }

  // A full disk holds the run's records back (in memory) until it has room
  // again; said once when it starts and once when it ends.
  void FlushRecords() {
    Status first_failure = Status::Ok();
    for (RecordFile* file : {&*metrics_, &*episodes_csv_}) {
      if (Status s = file->Flush(); !s.ok() && first_failure.ok()) first_failure = s;
    }
    if (!first_failure.ok() && !records_held_back_) {
      spdlog::error("{}; the records are kept in memory until there is room", first_failure.ToString());
    } else if (first_failure.ok() && records_held_back_) {
      spdlog::info("metrics and episodes written again ({} records dropped while the disk was full)",
                   metrics_->dropped_records() + episodes_csv_->dropped_records());
    }
    records_held_back_ = !first_failure.ok();
  }

  void SaveTrainingState() {
    TrainingState state;
    state.curriculum_level = curriculum_.level();
    state.episodes = episodes_;
    if (Status s = ReplaceFileAtomically(run_dir_ + "/training_state.yaml", ConfigToYaml(state)); !s.ok()) {
      spdlog::error("training state: {}", s.ToString());
    }
  }

  void Checkpoint() {
    const std::string path = checkpoint_dir_ + "/checkpoint-" + std::to_string(learner_.updates());
    if (fs::exists(path)) return;
    if (Status s = learner_.SaveCheckpoint(path); !s.ok()) {
      ++failed_checkpoints_;
      checkpoint_failing_ = true;
      spdlog::error("learner checkpoint failed: {}", s.ToString());
      return;
    }
    checkpoint_failing_ = false;
    SaveTrainingState();
    PruneCheckpoints(checkpoint_dir_, kCheckpointMarker, static_cast<size_t>(config_.training.keep_checkpoints));
    spdlog::info("learner checkpoint {}", path);
  }

  int Finish() {
    DrainEpisodeResults();
    if (learner_.updates() > 0) {
      PublishWeights();
      Checkpoint();
    }
    FlushRecords();
    spdlog::info("learner: {} updates", learner_.updates());
    return 0;
  }

  TrackGymConfig config_;
  std::string run_dir_;
  std::string checkpoint_dir_;
  R2d2Learner learner_;
  CurriculumTracker curriculum_;
  std::shared_ptr<DdsParticipant> participant_;
  TopicWriter<msg::SampleRequest> requests_;
  TopicReader<msg::SampleBatch> batches_;
  TopicWriter<msg::PriorityUpdate> priorities_;
  TopicWriter<msg::Weights> weights_;
  TopicReader<msg::EpisodeResult> results_;
  TopicWriter<msg::Curriculum> curriculum_writer_;
  TopicWriter<msg::ProcessStatus> status_;
  BlobDtype weights_dtype_;
  std::optional<RecordFile> metrics_;
  std::optional<RecordFile> episodes_csv_;
  bool records_held_back_ = false;
  uint64_t failed_checkpoints_ = 0;
  bool checkpoint_failing_ = false;  // the newest checkpoint could not be written
  StopToken stop_;
  Clock::time_point start_;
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
  double learning_rate_ = config_.learner.LearningRateAt(0);
};

}  // namespace
}  // namespace trackgym::learner

int main(int argc, char** argv) {
  trackgym::BlockShutdownSignals();
  trackgym::KeepFreedMemoryForReuse();
  std::string config_path, run_dir = "runs/learner";
  std::vector<std::string> overrides;
  bool resume = false;
  CLI::App cli("TrackGym learner: trains the Q-network from the replay server over DDS");
  cli.add_option("--config", config_path, "run config YAML (default: built-in defaults)");
  cli.add_option("--set", overrides, "override a config key, e.g. --set learner.learning_rate=3e-4");
  cli.add_option("--run-dir", run_dir, "metrics, episodes and checkpoints go here");
  cli.add_flag("--resume", resume, "continue from the newest checkpoint in RUN_DIR/checkpoints");
  CLI11_PARSE(cli, argc, argv);
  return trackgym::RunMain("trackgym-learner", [&] {
    const auto config = trackgym::LoadConfigOrDefaults<trackgym::TrackGymConfig>(config_path, overrides);
    trackgym::InitLogging(config.logging, "trackgym-learner");
    torch::set_num_threads(config.learner.threads);
    torch::manual_seed(config.learner.seed);  // the networks' initial weights
    trackgym::learner::LearnerApp app(config, run_dir, resume);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
