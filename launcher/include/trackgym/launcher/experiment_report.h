#pragma once
// What an experiment (ExperimentSpec) reports: each run's mark evaluations
// (its marks.csv), the Table I of the whole grid in the paper's columns
// (table.md, table.csv: mean and min–max over seeds), and the paper's
// Figs. 6–7 drawn from the runs' episodes.csv (figure6.png: episode reward
// per episode of each stage, for the first method; figure7.png: every
// method's smoothed episode reward in the last stage).
//
// Files are written atomically. Call from one thread.

#include <cstdint>
#include <string>
#include <vector>

#include "trackgym/common/status.h"
#include "trackgym/launcher/experiment_spec.h"
#include "trackgym/launcher/policy_evaluation.h"

namespace trackgym::launcher {

// The greedy evaluation of one mark checkpoint of one run.
struct MarkEvaluation {
  int64_t episodes = 0;  // the mark: training episodes before the checkpoint
  int64_t update = 0;    // learner updates of the checkpoint
  sim::EpisodeTally result;
};

Status WriteMarkEvaluations(const std::string& path, const std::vector<MarkEvaluation>& marks);
// kNotFound without the file, kDataLoss for a malformed line.
Status ReadMarkEvaluations(const std::string& path, std::vector<MarkEvaluation>* marks);

// Where the grid's runs live: DIR/runs/<method>/seed-<seed>/<stage>.
std::string ExperimentRunDir(const std::string& dir, const std::string& method, uint64_t seed,
                             const std::string& stage);

// The seconds a run has trained, summed over resumes (its learner's
// TrainingState); 0 if unknown (no training state, or one written before
// TrackGym recorded the time).
double RunTrainSeconds(const std::string& run_dir);

// table.md and table.csv in `dir` from the runs done so far (missing runs
// are left out; a row says over how many seeds it is). table.md ends with
// the runs evaluated so far, their updates and training time, and the total.
Status WriteExperimentTable(const ExperimentSpec& spec, const std::string& dir);

// figure6.png and figure7.png in `dir` from the runs' episodes.csv (what
// exists so far; a run without episodes is left out).
Status WriteExperimentFigures(const ExperimentSpec& spec, const std::string& dir);

}  // namespace trackgym::launcher
