#include "trackgym/learner/learner_service.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/deadline.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/common/process_status.h"
#include "trackgym/learner/batch_builder.h"
#include "trackgym/learner/r2d2_learner.h"
#include "trackgym/learner/training_state.h"
#include "trackgym/policy/network_weights.h"
#include "trackgym/policy/precision.h"
#include "trackgym/policy/weights_message.h"

namespace trackgym::learner {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr char kCheckpointMarker[] = "MANIFEST";  // R2d2Learner::SaveCheckpoint writes it last
constexpr int kSuccessWindow = 100;                // episodes in the reported success rate

double Seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Says which precision the passes run in; an explicit bfloat16 the CPU only
// emulates is honoured but warned about, since it costs most of the run.
void ReportPrecision(const std::string& precision) {
  const bool native = policy::CpuHasNativeBfloat16();
  if (precision == "bfloat16" && !native) {
    spdlog::warn("learner.precision is bfloat16 but this CPU has no native bfloat16 (AVX512-BF16 or AMX-BF16): "
                 "the network passes run an order of magnitude slower than in float32; set auto or float32");
  }
  spdlog::info("learner: network passes in {} (learner.precision {})", policy::ResolvePrecision(precision, native),
               precision);
}

}  // namespace

LearnerService::LearnerService(const LearnerServiceConfig& config, std::string run_dir, bool resume, LearnerLink* link,
                               LearnerServiceTiming timing)
    : config_(config),
      run_dir_(std::move(run_dir)),
      checkpoint_dir_(run_dir_ + "/checkpoints"),
      link_(link),
      timing_(timing),
      learner_(std::make_unique<R2d2Learner>(config.model, config.learner)),
      curriculum_(config.training.curriculum, config.curriculum_level, config.curriculum_max_level),
      weights_dtype_(config.training.weights_dtype == "float16" ? BlobDtype::kFloat16 : BlobDtype::kFloat32),
      learning_rate_(config.learner.LearningRateAt(0)) {
  ReportPrecision(config.learner.precision);
  fs::create_directories(checkpoint_dir_);
  if (!resume || !Resume()) InitialWeights();
  metrics_.emplace(run_dir_ + "/metrics.jsonl");
  const bool new_episodes_file = !fs::exists(run_dir_ + "/episodes.csv");
  episodes_csv_.emplace(run_dir_ + "/episodes.csv");
  if (new_episodes_file) {
    episodes_csv_->Append("time_s,actor,episode_id,return,steps,success,termination,curriculum_level,weights_version,target_hovered");
  }
}

LearnerService::~LearnerService() = default;

uint64_t LearnerService::WeightsVersion() const { return static_cast<uint64_t>(learner_->updates()) + 1; }

int LearnerService::Run(const StopToken& stop) {
  start_ = Clock::now();
  PublishWeights();
  PublishCurriculum();
  while (!stop.stopped() && !link_->ReplayServerFound(500ms)) {
  }
  if (stop.stopped()) return Finish();
  spdlog::info("learner: replay server found; training from update {}", learner_->updates());
  RequestBatches(static_cast<uint32_t>(config_.training.prefetch_batches));
  auto last_batch = Clock::now();
  auto next_checkpoint = FirstCheckpointAfter(Clock::now(), config_.training.checkpoint_period_s);
  while (!stop.stopped() && !Finished()) {
    msg::SampleBatch batch;
    const auto wait_start = Clock::now();
    const Status got = link_->TakeBatch(timing_.batch_wait, &batch);
    period_.wait_s += Seconds(Clock::now() - wait_start);
    DrainEpisodeResults();
    MaybeReport();
    if (!got.ok()) {
      // Requests are volatile: re-ask if the server restarted or missed one.
      if (Clock::now() - last_batch > timing_.re_request_after) {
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

bool LearnerService::Finished() const {
  const TrainingConfig& t = config_.training;
  return (t.max_updates > 0 && learner_->updates() >= t.max_updates) ||
         (t.max_episodes > 0 && episodes_ >= t.max_episodes);
}

void LearnerService::InitialWeights() {
  const std::string& from = config_.training.init_from;
  if (from.empty()) return;
  if (Status s = learner_->LoadWeights(from); !s.ok()) {
    throw std::runtime_error("training.init_from " + from + ": " + s.ToString());
  }
  spdlog::info("initial network weights from {}", from);
  Checkpoint();  // checkpoint-0: the transferred policy, evaluated before any training here
}

// False when there is nothing to resume from.
bool LearnerService::Resume() {
  if (CompleteCheckpoints(checkpoint_dir_, kCheckpointMarker).empty()) {
    spdlog::warn("--resume: no checkpoint in {}; starting fresh", checkpoint_dir_);
    KeepCountedEpisodeRows();
    return false;
  }
  Status refused;
  const std::string latest = LoadNewestCheckpoint(
      checkpoint_dir_, kCheckpointMarker, [&](const std::string& path) { return learner_->LoadCheckpoint(path); },
      &refused);
  if (latest.empty()) throw std::runtime_error("--resume: no checkpoint in " + checkpoint_dir_ + " loads: " + refused.ToString());
  TrainingState state;
  if (Status s = ReadTrainingState(run_dir_, &state); s.ok()) {
    curriculum_ = CurriculumTracker(config_.training.curriculum, state.curriculum_level,
                                    config_.curriculum_max_level, static_cast<uint64_t>(state.episodes));
    episodes_ = state.episodes;
    earlier_train_seconds_ = state.train_seconds;
    KeepCountedEpisodeRows();
  } else if (s.code() != StatusCode::kNotFound) {
    throw std::runtime_error("--resume: " + s.ToString());
  }
  spdlog::info("resumed from {} (update {}, episode {}, curriculum level {})", latest, learner_->updates(),
               episodes_, curriculum_.level());
  return true;
}

void LearnerService::KeepCountedEpisodeRows() const {
  const std::string path = run_dir_ + "/episodes.csv";
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  std::string kept, line;
  int64_t rows = -1;  // the header is not an episode
  while (rows < episodes_ && std::getline(in, line)) {
    kept += line + '\n';
    ++rows;
  }
  if (!std::getline(in, line)) return;  // nothing past the count
  int64_t dropped = 1;
  while (std::getline(in, line)) ++dropped;
  in.close();
  if (Status s = ReplaceFileAtomically(path, kept); !s.ok()) {
    throw std::runtime_error("--resume: " + s.ToString());
  }
  spdlog::warn("--resume: dropped the last {} rows of {}: episodes past the checkpoint resumed from, whose learning "
               "was lost; the run counts on from episode {}",
               dropped, path, episodes_);
}

void LearnerService::PublishWeights() {
  msg::Weights w = policy::ToWeightsMessage(policy::ExportWeights(learner_->online(), weights_dtype_), WeightsVersion(),
                                    static_cast<uint64_t>(learner_->updates()));
  w.learner_incarnation(incarnation_);
  if (Status s = link_->PublishWeights(w); !s.ok()) spdlog::warn("weights broadcast: {}", s.ToString());
  weights_version_ = w.version();
}

void LearnerService::PublishCurriculum() {
  msg::Curriculum c;
  c.schema_version(msg::WIRE_SCHEMA_VERSION);
  c.level(static_cast<uint32_t>(curriculum_.level()));
  c.success_rate(curriculum_.success_rate());
  c.episodes(curriculum_.episodes());
  if (Status s = link_->PublishCurriculum(c); !s.ok()) spdlog::warn("curriculum: {}", s.ToString());
}

void LearnerService::RequestBatches(uint32_t credits) {
  msg::SampleRequest r;
  r.schema_version(msg::WIRE_SCHEMA_VERSION);
  r.learner_id(kLearnerId);
  r.request_id(++request_id_);
  r.batch_size(static_cast<uint32_t>(config_.training.batch_size));
  r.credits(credits);
  if (Status s = link_->RequestBatches(r); !s.ok()) spdlog::warn("sample request: {}", s.ToString());
}

void LearnerService::Train(const msg::SampleBatch& batch) {
  TrainingBatch training;
  if (Status s = BuildTrainingBatch(batch, learner_->model_config(), config_.sequence_length, &training);
      !s.ok()) {
    ++bad_batches_;
    spdlog::error("dropped a batch: {}", s.ToString());
    return;
  }
  const UpdateResult result = learner_->Update(training);
  msg::PriorityUpdate update;
  update.schema_version(msg::WIRE_SCHEMA_VERSION);
  update.learner_id(kLearnerId);
  update.keys(batch.keys());
  update.priorities(result.priorities);
  if (Status s = link_->SendPriorities(update); !s.ok()) spdlog::warn("priority update: {}", s.ToString());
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

void LearnerService::DrainEpisodeResults() {
  msg::EpisodeResult r;
  while (link_->TakeEpisodeResult(&r)) {
    recent_success_.push_back(r.success());
    if (recent_success_.size() > kSuccessWindow) recent_success_.pop_front();
    std::ostringstream row;
    row << Seconds(Clock::now() - start_) << ',' << r.actor_id() << ',' << r.episode_id() << ','
        << r.episode_return() << ',' << r.steps() << ',' << (r.success() ? 1 : 0) << ','
        << TerminationName(static_cast<Termination>(r.termination())) << ',' << r.curriculum_level() << ','
        << r.weights_version() << ',' << (r.target_hovered() ? 1 : 0);
    episodes_csv_->Append(row.str());
    ++episodes_;
    if (curriculum_.Observe(r.success(), static_cast<int>(r.curriculum_level()), !r.target_hovered())) {
      spdlog::info("curriculum level {} (after {} episodes)", curriculum_.level(), curriculum_.episodes());
      PublishCurriculum();
      SaveTrainingState();
    }
    SaveEpisodeMarks();
  }
}

// A checkpoint at each training.checkpoint_at_episodes count reached.
void LearnerService::SaveEpisodeMarks() {
  for (int64_t mark : config_.training.checkpoint_at_episodes) {
    if (episodes_ < mark) break;
    const std::string path = run_dir_ + "/marks/episodes-" + std::to_string(mark);
    if (fs::exists(path)) continue;
    fs::create_directories(run_dir_ + "/marks");
    if (Status s = learner_->SaveCheckpoint(path); !s.ok()) {
      spdlog::error("episode-mark checkpoint {} failed: {}", path, s.ToString());
      continue;
    }
    spdlog::info("episode-mark checkpoint {} (update {})", path, learner_->updates());
  }
}

double LearnerService::RecentSuccessRate() const {
  if (recent_success_.empty()) return 0;
  return static_cast<double>(std::count(recent_success_.begin(), recent_success_.end(), true)) /
         static_cast<double>(recent_success_.size());
}

void LearnerService::MaybeReport() {
  const auto now = Clock::now();
  const double elapsed = Seconds(now - period_.start);
  if (elapsed < config_.training.status_period_s) return;
  const double n = std::max(1, period_.updates);
  const Counters counters{
      {"updates", static_cast<double>(learner_->updates())},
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
      {"rejected_batches", static_cast<double>(link_->rejected_batches())},
      {"dropped_samples", static_cast<double>(link_->rejected_batches() + link_->rejected_results())},
      {"failed_checkpoints", static_cast<double>(failed_checkpoints_)},
      {"writes_failing", checkpoint_failing_ || records_held_back_ ? 1.0 : 0.0}};
  link_->PublishStatus(MakeProcessStatus("learner", "learner", Seconds(now - start_), counters));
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
void LearnerService::FlushRecords() {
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

void LearnerService::SaveTrainingState() {
  TrainingState state;
  state.curriculum_level = curriculum_.level();
  state.episodes = episodes_;
  state.train_seconds = earlier_train_seconds_ + Seconds(Clock::now() - start_);
  if (Status s = WriteTrainingState(run_dir_, state); !s.ok()) {
    spdlog::error("training state: {}", s.ToString());
  }
}

void LearnerService::Checkpoint() {
  const std::string path = checkpoint_dir_ + "/checkpoint-" + std::to_string(learner_->updates());
  if (fs::exists(path)) return;
  if (Status s = learner_->SaveCheckpoint(path); !s.ok()) {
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

int LearnerService::Finish() {
  DrainEpisodeResults();
  if (learner_->updates() > 0) {
    PublishWeights();
    Checkpoint();
  }
  SaveTrainingState();  // also for a run that ended before its first update: its episodes and time
  FlushRecords();
  spdlog::info("learner: {} updates", learner_->updates());
  return 0;
}

}  // namespace trackgym::learner
