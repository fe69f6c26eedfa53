#pragma once
// ExperimentSpec: a grid of training runs compared the way the paper's
// Table I compares its methods (`trackgym experiment SPEC.yaml`). Every
// method is trained with every seed through the stages in order (e.g. basic,
// then complex from the basic stage's final weights); checkpoints at episode
// counts ("marks") are evaluated greedily and tabulated.
//
// One run's config, in order: the stage's config file, the method's config
// file (an overlay: only the keys it names change), the stage's `set`, the
// method's `set` (a method's own settings win), then what the runner fixes
// itself: the seed keys,
// training.max_episodes, training.checkpoint_at_episodes (the stage's marks
// and max_episodes) and, for a stage with `init_from`, training.init_from.
//
// Loading throws ConfigError naming the key and the file: unknown keys, an
// `init_from` that names no earlier stage, a mark above max_episodes, and any
// run config of the grid that does not load.

#include <cstdint>
#include <string>
#include <vector>

#include "trackgym/run/run_config.h"

namespace trackgym::launcher {

struct ExperimentMethod {
  std::string name;              // a row of the table, e.g. Dueling_Double_Ours
  std::string config;            // overlay file; "" = none
  std::vector<std::string> set;  // key=value overrides

  template <typename A> void Serialize(A* a) {
    a->Visit("name", &name);
    a->Visit("config", &config);
    a->Visit("set", &set);
  }
  void Validate() const;
};

struct ExperimentStage {
  std::string name;              // e.g. basic, complex
  std::string config;            // the stage's run config file (required)
  std::vector<std::string> set;
  std::string init_from;         // an earlier stage of the same method and seed; "" = random weights
  int64_t max_episodes = 0;      // the stage ends here (required)
  std::vector<int64_t> marks;    // episode counts evaluated (max_episodes always is)
  std::string duration = "24h";  // wall-clock cap of one run (trackgym train --duration)

  template <typename A> void Serialize(A* a) {
    a->Visit("name", &name);
    a->Visit("config", &config);
    a->Visit("set", &set);
    a->Visit("init_from", &init_from);
    a->Visit("max_episodes", &max_episodes);
    a->Visit("marks", &marks);
    a->Visit("duration", &duration);
  }
  void Validate() const;
  // marks, with max_episodes added when missing.
  std::vector<int64_t> EvaluatedMarks() const;
};

struct ExperimentEvaluation {
  int episodes = 100;        // greedy episodes per mark
  uint64_t seed = 1000000;   // of the first episode (then +1), as `trackgym eval`
  int level = -1;            // curriculum level; -1: each run's training.evaluation.level

  template <typename A> void Serialize(A* a) {
    a->Visit("episodes", &episodes);
    a->Visit("seed", &seed);
    a->Visit("level", &level);
  }
  void Validate() const;
};

struct ExperimentSpec {
  std::vector<uint64_t> seeds{1};
  int actors = 0;            // per run; 0: trackgym train's default (one per core)
  // Chains (one method and seed's stages) trained at once, each a whole
  // cluster; may be changed in DIR/spec.yaml between resumes. On 2 cores two
  // learners at learner.threads 1 make 1.5x the updates/s of one at 2
  // (docs/learner.md, "Runs side by side").
  int parallel = 1;
  int smoothing = 100;       // episodes in the figures' moving averages
  // false: a done run's replay checkpoints and experience log are deleted
  // (they serve only to resume it; ~2.5 GB per run of experiments/table1.yaml).
  bool keep_replay = true;
  std::vector<ExperimentMethod> methods;
  std::vector<ExperimentStage> stages;
  ExperimentEvaluation evaluation;

  template <typename A> void Serialize(A* a) {
    a->Visit("seeds", &seeds);
    a->Visit("actors", &actors);
    a->Visit("parallel", &parallel);
    a->Visit("smoothing", &smoothing);
    a->Visit("keep_replay", &keep_replay);
    a->Visit("methods", &methods);
    a->Visit("stages", &stages);
    a->Visit("evaluation", &evaluation);
  }
  // The spec alone: names, stages, marks. Files are checked by LoadExperimentSpec.
  void Validate() const;
};

// Loads `path`, makes its config paths absolute (relative ones are taken from
// the spec's directory, then from the working directory) and loads every run
// config of the grid once, so that a bad key fails now and not hours later.
ExperimentSpec LoadExperimentSpec(const std::string& path);

// The config of one run of the grid (see the order above). `init_from`: the
// checkpoint that starts it, when the stage has init_from.
run::RunConfig ExperimentRunConfig(const ExperimentSpec& spec, const ExperimentMethod& method,
                                   const ExperimentStage& stage, uint64_t seed, const std::string& init_from);

}  // namespace trackgym::launcher
