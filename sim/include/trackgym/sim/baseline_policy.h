#pragma once
// BaselinePolicy: the references a learned policy is judged against, none of
// them learned — uniformly random actions, always forward, or the scripted
// pursuit (scripted_pursuit.h: privileged state, not the camera). Call from
// one thread; O(1) per action.

#include <cstdint>
#include <optional>
#include <random>
#include <string>

#include "trackgym/sim/drone_env.h"

namespace trackgym::sim {

enum class BaselineKind { kScripted, kRandom, kForward };

// "scripted", "random" or "forward"; nullopt for any other name.
std::optional<BaselineKind> ParseBaselineKind(const std::string& name);

class BaselinePolicy {
 public:
  // `seed` seeds the random policy's actions (the others ignore it).
  BaselinePolicy(BaselineKind kind, uint64_t seed) : kind_(kind), rng_(seed) {}

  // The action for `env`'s current state, in [0, kNumActions).
  int Choose(const DroneEnv& env);

 private:
  BaselineKind kind_;
  std::mt19937_64 rng_;
};

}  // namespace trackgym::sim
