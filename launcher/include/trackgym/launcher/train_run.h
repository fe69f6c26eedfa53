#pragma once
// TrainRun: the run directory of `trackgym train`, ready for a cluster —
// what the train flags ask for, resolved once, before any process starts.
//  - a new run (--config, --run-dir, default runs/train-<date>-<time>): the
//    preset with --seed (actor, learner and replay seeds), --init-from
//    (training.init_from, the newest checkpoint of what it names; a network
//    that does not fit is refused here, naming both shapes), --from-log
//    (replay.feed_log_dir; refused without a log segment there) and then
//    the user's --set; refused when the directory already holds a run;
//  - --resume DIR: DIR/config.yaml with the same overrides; refused when
//    DIR holds no config.yaml (without a learner checkpoint it only warns:
//    the learner starts from update 0);
//  - then, unless the config sets them: a fresh transport.run_id (which
//    scopes all of the run's DDS traffic), replay checkpoints in
//    DIR/replay_checkpoints, the recovery log in DIR/experience_log (pruned
//    unless --log-experience), with --secure a CA and identities in
//    DIR/security; the result written to DIR/config.yaml atomically, and
//    DIR/logs created.
// The run directory stays locked (RunDirectoryLock) while the TrainRun
// lives; a second launcher on it is refused. Throws ConfigError for bad
// flags or keys, std::runtime_error for the rest.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "trackgym/common/run_directory_lock.h"
#include "trackgym/run/run_config.h"

namespace trackgym::launcher {

struct TrainOptions {
  std::string config_path = "basic";  // a preset name (run::ResolvePreset) or a file
  std::vector<std::string> overrides;
  std::optional<int> actors;  // default: one per core (the rate limiter keeps them from starving the learner)
  std::string duration = "60m";
  std::string run_dir;
  std::string resume;
  std::optional<uint64_t> seed;
  std::string init_from;
  std::string from_log;
  bool log_experience = false;
  std::optional<int> listen_port;  // also serve the run to joining hosts (trackgym actors --join)
  int remote_actors = 4;           // actor ids kept for them
  bool secure = false;             // DDS Security with a run-local CA and identities
};

struct TrainRun {
  run::RunConfig config;  // as in config.yaml
  std::string dir;
  std::string config_path;  // dir/config.yaml
  bool resume = false;
  std::unique_ptr<RunDirectoryLock> lock;
};

TrainRun PrepareTrainRun(const TrainOptions& options);

}  // namespace trackgym::launcher
