#pragma once
// TrainingConfig: what the learner process does around each update — batch
// size and prefetching, weight broadcasts, checkpoints, the curriculum, and
// when to stop — and how the launcher evaluates checkpoints (the `training`
// section of a run's YAML file). No LibTorch.

#include <cstdint>
#include <string>
#include <vector>

namespace trackgym::learner {

struct CurriculumSchedule {
  bool enabled = true;
  // The level rises by one when at least `window` episodes were played at the
  // current level and the success rate of the last `window` passes this.
  double success_threshold = 0.7;
  int window = 50;
  // Episode counts (ascending) by which the level rises at the latest: from
  // the run's raise_by_episodes[i]-th episode on it is at least i + 1, however
  // the episodes went — the paper moves the target away "as training
  // progressed", and a schedule in episodes gives every method the same task
  // at the same episode. Empty: the success rate alone decides.
  std::vector<int64_t> raise_by_episodes;

  template <typename A> void Serialize(A* a) {
    a->Visit("enabled", &enabled);
    a->Visit("success_threshold", &success_threshold);
    a->Visit("window", &window);
    a->Visit("raise_by_episodes", &raise_by_episodes);
  }
  void Validate() const;
};

// Greedy evaluation of each learner checkpoint while a run trains (by the
// `trackgym train` launcher, which keeps the best one). Its seeds are kept
// apart from `trackgym eval`'s default (1,000,000) so that a reported result
// is not measured on the episodes that chose the checkpoint.
struct EvaluationSchedule {
  int episodes = 50;  // per checkpoint; 0: no evaluation while training
  uint64_t seed = 3000000;
  // The curriculum level evaluated, here and by `trackgym eval` unless it is
  // given --level: a run that trains through a curriculum is judged on the
  // task it leads to. -1: env.curriculum.level.
  int level = -1;

  template <typename A> void Serialize(A* a) {
    a->Visit("episodes", &episodes);
    a->Visit("seed", &seed);
    a->Visit("level", &level);
  }
  void Validate() const;
};

struct TrainingConfig {
  int batch_size = 32;            // sequences per update
  int prefetch_batches = 4;       // batches the replay server may prepare ahead
  int weights_period = 10;        // updates between weight broadcasts
  std::string weights_dtype = "float32";  // float32 | float16 on the wire
  double checkpoint_period_s = 300;
  int keep_checkpoints = 2;
  int64_t max_updates = 0;        // stop after this many updates; 0: until stopped
  // Stop once this many episodes (of all actors) have ended; 0: until stopped.
  // The paper counts training in episodes, not minutes.
  int64_t max_episodes = 0;
  // Besides the timed checkpoints: one at each of these episode counts
  // (ascending), as marks/episodes-<N> in the run directory, never pruned.
  std::vector<int64_t> checkpoint_at_episodes;
  // A learner checkpoint whose network weights (online and target) start a
  // fresh run — transfer learning; optimizer, counters, replay and curriculum
  // start afresh. "" : random initial weights. A resumed run continues from
  // its own checkpoints instead.
  std::string init_from;
  double status_period_s = 1.0;
  CurriculumSchedule curriculum;
  EvaluationSchedule evaluation;

  template <typename A> void Serialize(A* a) {
    a->Visit("batch_size", &batch_size);
    a->Visit("prefetch_batches", &prefetch_batches);
    a->Visit("weights_period", &weights_period);
    a->Visit("weights_dtype", &weights_dtype);
    a->Visit("checkpoint_period_s", &checkpoint_period_s);
    a->Visit("keep_checkpoints", &keep_checkpoints);
    a->Visit("max_updates", &max_updates);
    a->Visit("max_episodes", &max_episodes);
    a->Visit("checkpoint_at_episodes", &checkpoint_at_episodes);
    a->Visit("init_from", &init_from);
    a->Visit("status_period_s", &status_period_s);
    a->Visit("curriculum", &curriculum);
    a->Visit("evaluation", &evaluation);
  }
  void Validate() const;
};

}  // namespace trackgym::learner
