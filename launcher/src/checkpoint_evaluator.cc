#include "trackgym/launcher/checkpoint_evaluator.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/learner/load_policy.h"

namespace trackgym::launcher {
namespace {

namespace fs = std::filesystem;
constexpr char kMarker[] = "MANIFEST";  // R2d2Learner::SaveCheckpoint writes it last
constexpr char kStagingPrefix[] = ".evaluating-";
// The last four columns count the failures by how they ended; runs before
// they were added have only the first eight.
constexpr char kHeader[] =
    "time_s,update,episodes,successes,success_rate,mean_interception_steps,mean_return,best,"
    "collision,geofence,return_cutoff,time_limit";
constexpr int kColumns = 12;
constexpr int kColumnsWithoutEndings = 8;

// Mean rewards within the CSV's precision are equal, so that a resumed run
// compares as the first one did.
constexpr double kReturnTolerance = 1e-5;

bool Better(const sim::EpisodeTally& a, const sim::EpisodeTally& b) {
  if (a.success_rate() != b.success_rate()) return a.success_rate() > b.success_rate();
  return a.mean_return() > b.mean_return() + kReturnTolerance;
}

// The number after "checkpoint-" in a checkpoint directory's name.
int64_t CheckpointUpdate(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  return std::stoll(name.substr(name.find('-') + 1));
}

// Best effort: a staging directory that cannot be removed now is removed by
// the next evaluator's construction, and must not end the run.
void RemoveStaging(const std::string& staging) {
  std::error_code ec;
  fs::remove_all(staging, ec);
}

// Links every file of `checkpoint` into a fresh `staging` directory (copies
// where the file system cannot link). Checkpoint files are never rewritten
// in place, so the links hold the checkpoint as it was even if it is pruned.
Status StageCheckpoint(const std::string& checkpoint, const std::string& staging) {
  RemoveStaging(staging);
  std::error_code ec;
  fs::create_directories(staging, ec);
  for (const fs::directory_entry& file : fs::directory_iterator(checkpoint, ec)) {
    const fs::path to = fs::path(staging) / file.path().filename();
    fs::create_hard_link(file.path(), to, ec);
    if (ec) fs::copy_file(file.path(), to, ec);
    if (ec) break;
  }
  if (!ec) return Status::Ok();
  RemoveStaging(staging);
  return Status::Unavailable("cannot take checkpoint " + checkpoint + " (pruned meanwhile?): " + ec.message());
}

}  // namespace

CheckpointEvaluator::CheckpointEvaluator(const run::RunConfig& config, std::string run_dir)
    : config_(config), run_dir_(std::move(run_dir)) {
  if (!fs::is_directory(run_dir_)) throw std::runtime_error("no run directory " + run_dir_);
  // What an evaluator killed mid-evaluation left.
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(run_dir_, ec)) {
    if (entry.path().filename().string().rfind(kStagingPrefix, 0) == 0) fs::remove_all(entry.path(), ec);
  }
  ReadPreviousEvaluations();
}

std::string CheckpointEvaluator::best_checkpoint() const {
  return best_ ? run_dir_ + "/best/checkpoint-" + std::to_string(best_->update) : std::string();
}

void CheckpointEvaluator::ReadPreviousEvaluations() {
  std::ifstream in(csv_path());
  std::string line;
  while (std::getline(in, line)) {
    CheckpointEvaluation e;
    double success_rate, mean_steps, mean_return;
    int best;
    long long update;
    auto& ended = e.result.endings;
    const int columns = std::sscanf(
        line.c_str(), "%lf,%lld,%d,%d,%lf,%lf,%lf,%d,%d,%d,%d,%d", &e.time_s, &update, &e.result.episodes,
        &ended[static_cast<size_t>(Termination::kIntercepted)], &success_rate, &mean_steps, &mean_return, &best,
        &ended[static_cast<size_t>(Termination::kCollision)], &ended[static_cast<size_t>(Termination::kGeofence)],
        &ended[static_cast<size_t>(Termination::kReturnCutoff)], &ended[static_cast<size_t>(Termination::kTimeLimit)]);
    // A torn last line (the launcher killed while appending) is skipped.
    if (columns != kColumns && columns != kColumnsWithoutEndings) continue;
    e.update = update;
    e.result.total_return = mean_return * e.result.episodes;
    e.result.steps_in_successes = std::isnan(mean_steps) ? 0 : std::llround(mean_steps * e.result.successes());
    e.best = best != 0;
    last_update_ = std::max(last_update_, e.update);
    if (!best_ || Better(e.result, best_->result)) best_ = e;
  }
}

Status CheckpointEvaluator::Append(const CheckpointEvaluation& e) const {
  const bool fresh = !fs::exists(csv_path());
  std::ofstream out(csv_path(), std::ios::app);
  if (fresh) out << kHeader << '\n';
  char row[256];
  const sim::EpisodeTally& r = e.result;
  std::snprintf(row, sizeof(row), "%.1f,%lld,%d,%d,%.4f,%.2f,%.6f,%d,%d,%d,%d,%d\n", e.time_s,
                static_cast<long long>(e.update), r.episodes, r.successes(), r.success_rate(),
                r.mean_interception_steps(), r.mean_return(), e.best ? 1 : 0, r.ended(Termination::kCollision),
                r.ended(Termination::kGeofence), r.ended(Termination::kReturnCutoff), r.ended(Termination::kTimeLimit));
  out << row << std::flush;
  return out ? Status::Ok() : Status::Internal("cannot append to " + csv_path());
}

Status CheckpointEvaluator::EvaluateNewest(double time_s, const std::function<bool()>& keep_going,
                                           CheckpointEvaluation* out) {
  const std::string newest = NewestCheckpoint(run_dir_ + "/checkpoints", kMarker);
  // The learner names a checkpoint by its update count.
  const int64_t update = newest.empty() ? -1 : CheckpointUpdate(newest);
  if (update <= last_update_) return Status::NotFound("no new checkpoint");
  const std::string staging = run_dir_ + "/" + kStagingPrefix + std::to_string(update);
  if (Status s = StageCheckpoint(newest, staging); !s.ok()) return s;
  const policy::ModelConfig model = run::ActingModel(config_);
  learner::LoadedPolicy loaded;
  if (Status s = learner::LoadPolicy(staging, model, config_.training.evaluation.seed, &loaded); !s.ok()) {
    RemoveStaging(staging);
    return s;
  }
  EvaluationOptions options;
  options.episodes = config_.training.evaluation.episodes;
  options.seed = config_.training.evaluation.seed;
  CheckpointEvaluation e;
  e.update = update;
  e.time_s = time_s;
  e.result = EvaluatePolicy(EvaluationEnv(config_), model, loaded.policy.get(), options, keep_going);
  e.best = e.result.episodes == options.episodes && (!best_ || Better(e.result, best_->result));
  if (!e.best) RemoveStaging(staging);
  if (e.result.episodes < options.episodes) return Status::Unavailable("evaluation stopped");
  last_update_ = e.update;
  if (e.best) {
    const std::string best_dir = run_dir_ + "/best";
    std::error_code ec;
    fs::create_directories(best_dir, ec);
    if (Status s = PublishDirectory(staging, best_dir + "/checkpoint-" + std::to_string(e.update)); !s.ok()) {
      return s;
    }
    PruneCheckpoints(best_dir, kMarker, 1);
    best_ = e;
  }
  if (Status s = Append(e); !s.ok()) return s;
  *out = e;
  return Status::Ok();
}

}  // namespace trackgym::launcher
