#pragma once
// EvalCommand: `trackgym eval` — one checkpoint (a file, or the newest
// checkpoint of a run, checkpoints/ or best/ directory that loads; a damaged
// one is skipped with a warning naming it) evaluated over N episodes on the
// run's own task or on --env's (the scene, target, curriculum, time limit and
// evaluation level of configs/<env>.yaml or of a preset file, flown with the
// run's drone, camera and reward), at that evaluation level or --level,
// greedily or with --epsilon; prints the paper's Table I row and how the
// episodes ended; with --record, the episodes as videos (and frames).
// Run() blocks and returns 0, or 1 when the checkpoint does not load or no
// episode ran; Stop() may be called from any thread and ends after the
// current episode. Construction throws ConfigError for a bad config or flag.

#include <cstdint>
#include <string>
#include <vector>

#include "trackgym/common/application.h"
#include "trackgym/run/run_config.h"

namespace trackgym::launcher {

struct EvalOptions {
  std::string checkpoint;
  std::string config_path;  // default: the run's config.yaml
  std::vector<std::string> overrides;
  std::string env;  // a preset of configs/ (basic, complex, complex_indoor) or a YAML file: the task to evaluate on
  int episodes = 100;
  int level = -1;  // -1: the config's training.evaluation.level, else env.curriculum.level
  double epsilon = 0.0;
  uint64_t seed = 1000000;  // far from the actors' seeds
  std::string record;
  bool frames = false;  // with --record: also every step as a PNG
};

class EvalCommand : public Application {
 public:
  explicit EvalCommand(const EvalOptions& options);

  int run() override;
  void stop() override { stop_.Stop(); }

  // What it evaluates with: the run's config with --env's task and --level.
  const run::RunConfig& config() const { return config_; }
  const std::string& checkpoint() const { return checkpoint_; }

 private:
  EvalOptions options_;
  std::string checkpoint_;
  run::RunConfig config_;
  StopToken stop_;
};

}  // namespace trackgym::launcher
