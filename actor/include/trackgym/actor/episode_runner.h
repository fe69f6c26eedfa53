#pragma once
// EpisodeRunner: what an actor does between its DDS calls — plays episodes
// with its own acting policy (ε-greedy, recurrent state carried along),
// encodes observations, keeps the frame stack and cuts the experience into
// sequences. Knows nothing of transport: completed sequences go to a sink,
// and a hook before every action lets the caller swap in new weights. The
// actor process and the actor_steps benchmark run this same loop.
//
// Not thread-safe: one thread owns it. Per step: one Q-network forward pass
// (two at a truncation), one env step, O(T) sequence work.

#include <trackgym/msg/Experience.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "trackgym/actor/episode_config.h"
#include "trackgym/actor/observation_encoder.h"
#include "trackgym/actor/sequence_builder.h"
#include "trackgym/common/status.h"
#include "trackgym/policy/weights_blob.h"
#include "trackgym/sim/drone_env.h"

// Held by pointer, so that this header (and ActorService's) needs no LibTorch.
namespace trackgym::policy {
class ActingPolicy;
}

namespace trackgym::actor {

class FrameHistory;

struct EpisodeHooks {
  // Before every action; returns the weights version the action is chosen with.
  std::function<uint64_t()> before_act = [] { return uint64_t{0}; };
  // Receives the sequences a step completed; false ends the episode (shutdown).
  std::function<bool(std::vector<msg::Sequence>&&)> publish = [](std::vector<msg::Sequence>&&) { return true; };
  // After every step that did not end the episode; false ends it (shutdown).
  std::function<bool()> keep_going = [] { return true; };
};

class EpisodeRunner {
 public:
  // Acts with learner::AlgorithmModel(config.model, config.learner). Throws
  // std::invalid_argument / ConfigError on a config the env or network refuses.
  EpisodeRunner(const EpisodeConfig& config, int actor_id, uint64_t policy_seed);
  ~EpisodeRunner();

  // Plays one episode from env().Reset(seed) at the env's curriculum level.
  // Returns its last step, or nullopt when a hook ended it early (its
  // unfinished sequences are dropped).
  std::optional<sim::StepResult> Run(uint64_t episode_id, uint64_t seed, double epsilon, const EpisodeHooks& hooks);

  sim::DroneEnv& env() { return env_; }
  // The weights it acts with from the next action on; kInvalidArgument (and
  // the network unchanged) for another architecture.
  Status LoadWeights(const policy::WeightsBlob& blob);

  int64_t env_steps() const { return env_steps_; }
  double act_seconds() const { return act_s_; }  // in the Q-network
  double env_seconds() const { return env_s_; }  // in the environment (physics and rendering)

 private:
  policy::ModelConfig model_;
  sim::DroneEnv env_;
  std::unique_ptr<policy::ActingPolicy> policy_;
  ObservationEncoder encoder_;
  std::unique_ptr<FrameHistory> history_;
  SequenceBuilder builder_;
  int64_t env_steps_ = 0;
  double act_s_ = 0, env_s_ = 0;
};

}  // namespace trackgym::actor
