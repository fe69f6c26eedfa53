#pragma once
// LoadPolicy: the policy a learner checkpoint holds — its averaged weights
// when it has them (a run with learner.policy_averaging > 0), else its
// online network — as an ActingPolicy, without building a learner (no
// target network, no optimizer state read). For evaluation and deployment.
// Thread-safe for distinct outputs; reads and checks every file the
// checkpoint's MANIFEST lists (as R2d2Learner::LoadCheckpoint does).

#include <cstdint>
#include <memory>
#include <string>

#include "trackgym/common/status.h"
#include "trackgym/policy/acting_policy.h"

namespace trackgym::learner {

struct LoadedPolicy {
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
