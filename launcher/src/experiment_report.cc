#include "trackgym/launcher/experiment_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "trackgym/common/durable_file.h"
#include "trackgym/launcher/duration.h"
#include "trackgym/launcher/learning_curves.h"
#include "trackgym/learner/training_state.h"

namespace trackgym::launcher {
namespace {

namespace fs = std::filesystem;

constexpr char kHeader[] =
    "episodes,update,eval_episodes,successes,success_rate,mean_interception_steps,mean_return,"
    "collision,geofence,return_cutoff,time_limit";

// Mean, min and max of some values (none: nullopt).
struct Spread {
  double mean = 0, min = 0, max = 0;
  int n = 0;
};

std::optional<Spread> SpreadOf(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  Spread s;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  for (double v : values) s.mean += v;
  s.n = static_cast<int>(values.size());
  s.mean /= s.n;
  return s;
}

std::string Format(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

// "63 [58, 68]" for several seeds, "63" for one, "-" for none.
std::string Cell(const std::optional<Spread>& s, int decimals) {
  if (!s) return "-";
  if (s->n == 1 || s->min == s->max) return Format(s->mean, decimals);
  return Format(s->mean, decimals) + " [" + Format(s->min, decimals) + ", " + Format(s->max, decimals) + "]";
}

std::string CsvCells(const std::optional<Spread>& s, int decimals) {
  if (!s) return ",,";
  return Format(s->mean, decimals) + "," + Format(s->min, decimals) + "," + Format(s->max, decimals);
}

// The per-episode mean over seeds of each seed's episode returns (an index
// is averaged over the seeds that reached it), up to the stage's last episode
// (actors finish a few more while a run stops).
// Adds the seeds that had episodes to `*seeds_found`.
std::vector<double> SeedMeanReturns(const ExperimentSpec& spec, const std::string& dir, const std::string& method,
                                    const ExperimentStage& stage, std::set<uint64_t>* seeds_found) {
  std::vector<double> sum;
  std::vector<int> count;
  for (uint64_t seed : spec.seeds) {
    std::vector<EpisodeRow> rows;
    if (!ReadEpisodes(ExperimentRunDir(dir, method, seed, stage.name) + "/episodes.csv", &rows).ok()) continue;
    if (rows.empty()) continue;
    seeds_found->insert(seed);
    if (rows.size() > static_cast<size_t>(stage.max_episodes)) rows.resize(static_cast<size_t>(stage.max_episodes));
    if (rows.size() > sum.size()) {
      sum.resize(rows.size(), 0);
      count.resize(rows.size(), 0);
    }
    for (size_t i = 0; i < rows.size(); ++i) {
      sum[i] += rows[i].episode_return;
      ++count[i];
    }
  }
  for (size_t i = 0; i < sum.size(); ++i) sum[i] /= count[i];
  return sum;
}

// What a figure's curves average: the seeds that had data so far (a grid
// cut short has fewer than the spec lists).
std::string SeedsLabel(const std::set<uint64_t>& seeds) {
  return seeds.size() == 1 ? "seed " + std::to_string(*seeds.begin())
                           : "mean of " + std::to_string(seeds.size()) + " seeds";
}

// The "## Runs" section of table.md: every run with mark evaluations, in
// the grid's order, its updates (at its last mark), training time and the
// total.
std::string RunsSection(const ExperimentSpec& spec, const std::string& dir) {
  std::ostringstream md;
  double total = 0;
  int runs = 0, unknown = 0;
  for (const ExperimentMethod& method : spec.methods) {
    for (uint64_t seed : spec.seeds) {
      for (const ExperimentStage& stage : spec.stages) {
        const std::string run_dir = ExperimentRunDir(dir, method.name, seed, stage.name);
        std::vector<MarkEvaluation> marks;
        if (!ReadMarkEvaluations(run_dir + "/marks.csv", &marks).ok() || marks.empty()) continue;
        if (runs++ == 0) {
          md << "\n## Runs\n\nTraining time: wall clock of the learner, summed over resumes.";
          if (spec.parallel > 1) {
            md << " Up to " << spec.parallel << " runs trained at once (`parallel`), sharing the machine: the total"
               << " adds their overlapping times, so the experiment took less wall clock than it.";
          }
          md << "\n\n| Method | Seed | Stage | Episodes | Updates | Training time |\n| --- | --- | --- | --- | --- | --- |\n";
        }
        const double seconds = RunTrainSeconds(run_dir);
        total += seconds;
        unknown += seconds > 0 ? 0 : 1;
        md << "| " << method.name << " | " << seed << " | " << stage.name << " | " << marks.back().episodes << " | "
           << marks.back().update << " | " << (seconds > 0 ? FormatHms(seconds) : "–") << " |\n";
      }
    }
  }
  if (runs == 0) return "";
  md << "\nTotal: " << FormatHms(total) << " over " << runs << (runs == 1 ? " run" : " runs");
  if (unknown > 0) md << " (" << unknown << " without a recorded time, not counted)";
  md << ".\n";
  return md.str();
}

}  // namespace

double RunTrainSeconds(const std::string& run_dir) {
  learner::TrainingState state;
  return learner::ReadTrainingState(run_dir, &state).ok() ? state.train_seconds : 0;
}

std::string ExperimentRunDir(const std::string& dir, const std::string& method, uint64_t seed,
                             const std::string& stage) {
  return dir + "/runs/" + method + "/seed-" + std::to_string(seed) + "/" + stage;
}

Status WriteMarkEvaluations(const std::string& path, const std::vector<MarkEvaluation>& marks) {
  std::ostringstream out;
  out << kHeader << '\n';
  for (const MarkEvaluation& m : marks) {
    const sim::EpisodeTally& r = m.result;
    char row[256];
    std::snprintf(row, sizeof(row), "%lld,%lld,%d,%d,%.4f,%.2f,%.6f,%d,%d,%d,%d\n",
                  static_cast<long long>(m.episodes), static_cast<long long>(m.update), r.episodes, r.successes(),
                  r.success_rate(), r.mean_interception_steps(), r.mean_return(), r.ended(Termination::kCollision),
                  r.ended(Termination::kGeofence), r.ended(Termination::kReturnCutoff),
                  r.ended(Termination::kTimeLimit));
    out << row;
  }
  return ReplaceFileAtomically(path, out.str());
}

Status ReadMarkEvaluations(const std::string& path, std::vector<MarkEvaluation>* marks) {
  std::ifstream in(path);
  if (!in) return Status::NotFound("no " + path);
  std::string line;
  std::getline(in, line);  // header
  for (int number = 2; std::getline(in, line); ++number) {
    MarkEvaluation m;
    long long episodes = 0, update = 0;
    double success_rate = 0, mean_steps = 0, mean_return = 0;
    auto& ended = m.result.endings;
    const int fields = std::sscanf(
        line.c_str(), "%lld,%lld,%d,%d,%lf,%lf,%lf,%d,%d,%d,%d", &episodes, &update, &m.result.episodes,
        &ended[static_cast<size_t>(Termination::kIntercepted)], &success_rate, &mean_steps, &mean_return,
        &ended[static_cast<size_t>(Termination::kCollision)], &ended[static_cast<size_t>(Termination::kGeofence)],
        &ended[static_cast<size_t>(Termination::kReturnCutoff)], &ended[static_cast<size_t>(Termination::kTimeLimit)]);
    if (fields != 11) return Status::DataLoss(path + ":" + std::to_string(number) + ": malformed line");
    m.episodes = episodes;
    m.update = update;
    m.result.total_return = mean_return * m.result.episodes;
    m.result.steps_in_successes = std::isnan(mean_steps) ? 0 : std::llround(mean_steps * m.result.successes());
    marks->push_back(m);
  }
  return Status::Ok();
}

Status WriteExperimentTable(const ExperimentSpec& spec, const std::string& dir) {
  std::ostringstream md, csv;
  csv << "stage,episodes,method,seeds,success_mean,success_min,success_max,steps_mean,steps_min,steps_max,"
         "reward_mean,reward_min,reward_max\n";
  md << "# Table I: greedy evaluation of each method's checkpoints at episode counts\n\n"
     << spec.evaluation.episodes << " episodes per checkpoint from seed " << spec.evaluation.seed
     << "; each cell: mean over training seeds [min, max]. Interception steps: mean over the successful "
        "episodes of the seeds that had any.\n";
  for (const ExperimentStage& stage : spec.stages) {
    // method → mark → one evaluation per seed
    std::map<std::string, std::map<int64_t, std::vector<MarkEvaluation>>> found;
    for (const ExperimentMethod& method : spec.methods) {
      for (uint64_t seed : spec.seeds) {
        std::vector<MarkEvaluation> marks;
        const std::string path = ExperimentRunDir(dir, method.name, seed, stage.name) + "/marks.csv";
        if (!ReadMarkEvaluations(path, &marks).ok()) continue;
        for (const MarkEvaluation& m : marks) found[method.name][m.episodes].push_back(m);
      }
    }
    if (found.empty()) continue;
    md << "\n## Stage " << stage.name << "\n\n| Episode | Method | Succ % | Interc. steps | Reward | seeds |\n"
       << "| --- | --- | --- | --- | --- | --- |\n";
    for (int64_t mark : stage.EvaluatedMarks()) {
      for (const ExperimentMethod& method : spec.methods) {
        const auto it = found[method.name].find(mark);
        if (it == found[method.name].end()) continue;
        std::vector<double> success, steps, reward;
        for (const MarkEvaluation& m : it->second) {
          success.push_back(100 * m.result.success_rate());
          if (m.result.successes() > 0) steps.push_back(m.result.mean_interception_steps());
          reward.push_back(m.result.mean_return());
        }
        const auto s = SpreadOf(success), st = SpreadOf(steps), r = SpreadOf(reward);
        md << "| " << mark << " | " << method.name << " | " << Cell(s, 0) << " | " << Cell(st, 0) << " | "
           << Cell(r, 1) << " | " << success.size() << " |\n";
        csv << stage.name << ',' << mark << ',' << method.name << ',' << success.size() << ',' << CsvCells(s, 1)
            << ',' << CsvCells(st, 1) << ',' << CsvCells(r, 2) << '\n';
      }
    }
  }
  md << RunsSection(spec, dir);
  if (Status s = ReplaceFileAtomically(dir + "/table.md", md.str()); !s.ok()) return s;
  return ReplaceFileAtomically(dir + "/table.csv", csv.str());
}

Status WriteExperimentFigures(const ExperimentSpec& spec, const std::string& dir) {
  const std::string average = std::to_string(spec.smoothing) + "-ep. average";
  std::vector<Curve> stages;
  std::set<uint64_t> stage_seeds;
  const std::string& first = spec.methods.front().name;
  for (const ExperimentStage& stage : spec.stages) {
    std::vector<double> returns = SeedMeanReturns(spec, dir, first, stage, &stage_seeds);
    if (returns.empty()) continue;
    stages.push_back({stage.name, returns, MovingAverage(returns, spec.smoothing)});
  }
  if (stages.empty()) return Status::Ok();
  if (Status s = PlotRewardCurves(
          stages, "Fig. 6: " + first + ", episode reward (" + SeedsLabel(stage_seeds) + ", " + average + ")",
          dir + "/figure6.png");
      !s.ok()) {
    return s;
  }
  std::vector<Curve> methods;
  std::set<uint64_t> method_seeds;
  const ExperimentStage& last = spec.stages.back();
  for (const ExperimentMethod& method : spec.methods) {
    const std::vector<double> returns = SeedMeanReturns(spec, dir, method.name, last, &method_seeds);
    if (!returns.empty()) methods.push_back({method.name, {}, MovingAverage(returns, spec.smoothing)});
  }
  if (methods.empty()) return Status::Ok();
  return PlotRewardCurves(
      methods, "Fig. 7: episode reward, " + last.name + " (" + SeedsLabel(method_seeds) + ", " + average + ")",
      dir + "/figure7.png");
}

}  // namespace trackgym::launcher
