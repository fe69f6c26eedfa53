#pragma once
// LoadPolicy: the policy a learner checkpoint holds — its averaged weights
// when it has them (a run with learner.policy_averaging > 0), else its
// online network — as an ActingPolicy, without building a learner (no
// target network, no optimizer state read). For evaluation and deployment.
// Thread-safe for distinct outputs; reads and checks every file the
// checkpoint's MANIFEST lists (as R2d2Learner::LoadCheckpoint does).
//
// No LibTorch in this header: code that only hands the policy on (to an
// evaluation) compiles without it; code that acts with it includes
// trackgym/policy/acting_policy.h.

#include <cstdint>
#include <memory>
#include <string>

#include "trackgym/common/status.h"
#include "trackgym/policy/model_config.h"

namespace trackgym::policy {
class ActingPolicy;
}

namespace trackgym::learner {

struct LoadedPolicy {
  LoadedPolicy();
  LoadedPolicy(LoadedPolicy&&) noexcept;
  LoadedPolicy& operator=(LoadedPolicy&&) noexcept;
  ~LoadedPolicy();

  std::unique_ptr<policy::ActingPolicy> policy;
  int64_t updates = 0;  // the checkpoint's update count
};

// `model`: the acting network's shape (presets applied, as actors build it);
// `seed`: its exploration. kInvalidArgument when the checkpoint holds another
// network (the message names both shapes), kDataLoss when it is incomplete
// or corrupt; `out` is unchanged then.
Status LoadPolicy(const std::string& checkpoint, const policy::ModelConfig& model, uint64_t seed,
                  LoadedPolicy* out);

}  // namespace trackgym::learner
