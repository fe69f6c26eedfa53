#pragma once
// Evaluation of a Q-network in its environment, in the columns of the
// paper's Table I: success %, mean interception steps over the successful
// episodes, mean episode reward. Episode e uses seed `seed + e`, so two
// evaluations of one network on one config give the same numbers.
//
// Blocking: about a millisecond per env step on this machine's CPU (one
// LibTorch thread). Call from one thread; it builds its own environment
// (OSMesa context, ODE world) on that thread.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "trackgym/common/status.h"
#include "trackgym/run/run_config.h"
#include "trackgym/learner/learner_config.h"
#include "trackgym/policy/model_config.h"
#include "trackgym/sim/env_config.h"
#include "trackgym/sim/episode_tally.h"

// Taken by pointer, so that this header (and TrainCluster's) needs no LibTorch.
namespace trackgym::policy {
class ActingPolicy;
}

namespace trackgym::launcher {

struct EvaluationOptions {
  int episodes = 100;
  uint64_t seed = 1000000;
  double epsilon = 0;      // 0: greedy
  std::string record_dir;  // one video per episode in here, unless empty
  bool record_frames = false;  // and every step as a PNG beside it
};

// Plays up to options.episodes episodes with `policy`; stops early (between
// steps; the unfinished episode is not counted) once keep_going() is false.
sim::EpisodeTally EvaluatePolicy(const sim::EnvConfig& env_config, const policy::ModelConfig& model,
                                policy::ActingPolicy* policy, const EvaluationOptions& options,
                                const std::function<bool()>& keep_going);

}  // namespace trackgym::launcher
