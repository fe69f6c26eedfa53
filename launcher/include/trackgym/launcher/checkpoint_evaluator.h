#pragma once
// CheckpointEvaluator: evaluates each new learner checkpoint of a run while
// it trains and keeps the best one, so that what a run delivers does not
// depend on the moment it stops (a policy can gain or lose half its success
// rate within a few hundred updates).
//
// EvaluateNewest() takes the newest complete checkpoint in run_dir/checkpoints
// when it has more updates than the last one evaluated — hard links to its
// files in run_dir/.evaluating-<updates>, so the learner may prune it
// meanwhile —, loads only its policy (learner::LoadPolicy: no optimizer, no
// target network), and plays `training.evaluation.episodes` greedy episodes
// on seeds from `training.evaluation.seed` (see EvaluationSchedule). Each
// evaluation is appended to run_dir/evaluations.csv. One whose success rate
// beats every earlier one (ties: the higher mean reward) becomes
// run_dir/best/checkpoint-<updates> (the whole learner checkpoint, renamed
// into place, so it resumes and transfers like any other), and the previous
// best is then removed. A resumed run continues from evaluations.csv.
//
// Blocking for the evaluation's env steps (seconds); call from one thread.
// Construction throws std::runtime_error for an unusable run directory.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "trackgym/common/status.h"
#include "trackgym/run/run_config.h"
#include "trackgym/launcher/policy_evaluation.h"

namespace trackgym::launcher {

struct CheckpointEvaluation {
  int64_t update = 0;  // learner updates of the checkpoint
  double time_s = 0;   // when it was evaluated, as the caller counts time
  sim::EpisodeTally result;
  bool best = false;   // the best so far when it was evaluated
};

class CheckpointEvaluator {
 public:
  CheckpointEvaluator(const run::RunConfig& config, std::string run_dir);

  // kOk: *out is the evaluation of a new checkpoint. kNotFound: no complete
  // checkpoint newer than the last evaluated. kUnavailable: keep_going()
  // turned false first (nothing recorded). Other codes: the checkpoint could
  // not be loaded (it may have been pruned meanwhile) or the best not saved.
  Status EvaluateNewest(double time_s, const std::function<bool()>& keep_going, CheckpointEvaluation* out);

  const std::optional<CheckpointEvaluation>& best() const { return best_; }
  // The best checkpoint's directory ("" before the first evaluation).
  std::string best_checkpoint() const;
  std::string csv_path() const { return run_dir_ + "/evaluations.csv"; }

 private:
  void ReadPreviousEvaluations();
  Status Append(const CheckpointEvaluation& e) const;

  run::RunConfig config_;
  std::string run_dir_;
  int64_t last_update_ = -1;
  std::optional<CheckpointEvaluation> best_;
};

}  // namespace trackgym::launcher
