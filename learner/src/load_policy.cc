// LoadPolicy (load_policy.h): a checkpoint's acting weights, without a
// learner; VerifyCheckpoint (verify_checkpoint.h): whether it fits a network.
#include "trackgym/learner/load_policy.h"

#include <filesystem>

#include "checkpoint_files.h"
#include "trackgym/learner/verify_checkpoint.h"
#include "trackgym/policy/acting_policy.h"

namespace trackgym::learner {

namespace fs = std::filesystem;

LoadedPolicy::LoadedPolicy() = default;
LoadedPolicy::LoadedPolicy(LoadedPolicy&&) noexcept = default;
LoadedPolicy& LoadedPolicy::operator=(LoadedPolicy&&) noexcept = default;
LoadedPolicy::~LoadedPolicy() = default;

Status LoadPolicy(const std::string& checkpoint, const policy::ModelConfig& model, uint64_t seed,
                  LoadedPolicy* out) {
  const fs::path dir(checkpoint);
  auto acting = std::make_unique<policy::ActingPolicy>(model, seed);
  CheckpointState state;
  const std::string architecture = policy::ArchitectureSignature(acting->network());
  if (Status s = ReadCheckpointState(dir, architecture, model, &state); !s.ok()) return s;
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

Status VerifyCheckpoint(const std::string& checkpoint, const policy::ModelConfig& model) {
  CheckpointState state;
  return ReadCheckpointState(checkpoint, policy::ArchitectureSignature(policy::QNetwork(model)), model, &state);
}

}  // namespace trackgym::learner
