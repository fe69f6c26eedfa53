// LoadPolicy (load_policy.h): a checkpoint's acting weights, without a learner.
#include "trackgym/learner/load_policy.h"

#include <filesystem>

#include "checkpoint_files.h"

namespace trackgym::learner {

namespace fs = std::filesystem;

Status LoadPolicy(const std::string& checkpoint, const policy::ModelConfig& model, uint64_t seed,
                  LoadedPolicy* out) {
  const fs::path dir(checkpoint);
  auto acting = std::make_unique<policy::ActingPolicy>(model, seed);
  CheckpointState state;
  if (Status s = ReadCheckpointState(dir, acting->network(), model, &state); !s.ok()) return s;
  const fs::path weights = fs::exists(dir / kAveragedWeights) ? dir / kAveragedWeights : dir / "online.pt";
  try {
    torch::load(acting->network(), weights.string());
  } catch (const c10::Error& e) {
    return Status::DataLoss(std::string("checkpoint ") + checkpoint + ": " + e.what_without_backtrace());
  }
  out->policy = std::move(acting);
  out->updates = state.counters.updates;
  return Status::Ok();
}

}  // namespace trackgym::learner
