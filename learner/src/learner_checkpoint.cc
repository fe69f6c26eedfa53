// R2d2Learner checkpoints: atomic directories with a MANIFEST written last
// (their files: checkpoint_files.h).
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "checkpoint_files.h"
#include "trackgym/common/checksum.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/learner/r2d2_learner.h"
#include "trackgym/policy/network_weights.h"

namespace trackgym::learner {

namespace fs = std::filesystem;

namespace {

// The bytes torch::save writes for `value` (a module or an optimizer).
template <typename T>
std::string Serialized(const T& value) {
  std::ostringstream out;
  torch::save(value, out);
  return out.str();
}

}  // namespace

Status R2d2Learner::SaveCheckpoint(const std::string& path) const {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(tmp, ec);
  fs::create_directories(tmp, ec);
  if (ec) return Status::Internal("cannot create " + tmp + ": " + ec.message());
  const auto fail = [&](Status s) {
    fs::remove_all(tmp, ec);  // a failed checkpoint leaves nothing behind (the disk may be full)
    return s;
  };
  // Serialised in memory first, so that every byte written is checked and
  // the MANIFEST's sizes and CRCs are those of what was meant to be written.
  std::vector<std::pair<std::string, std::string>> files;
  try {
    files.emplace_back("online.pt", Serialized(online_));
    files.emplace_back("target.pt", Serialized(target_));
    files.emplace_back("optimizer.pt", Serialized(*optimizer_));
    if (averaged_) files.emplace_back(kAveragedWeights, Serialized(averaged_));
  } catch (const c10::Error& e) {
    return fail(Status::Internal(std::string("saving checkpoint: ") + e.what_without_backtrace()));
  }
  CheckpointState state;
  state.counters = {updates_, policy::ArchitectureSignature(online_)};
  state.model = model_;
  state.learning = learning_;
  files.emplace_back("state.yaml", ConfigToYaml(state));
  std::ostringstream manifest;
  for (const auto& [name, bytes] : files) {
    if (Status s = WriteFileDurably(tmp + "/" + name, bytes); !s.ok()) return fail(s);
    char crc[9];
    std::snprintf(crc, sizeof(crc), "%08x", Crc32(bytes.data(), bytes.size()));
    manifest << name << " " << bytes.size() << " " << crc << "\n";
  }
  // Last: a checkpoint without a complete MANIFEST is never used.
  if (Status s = WriteFileDurably(tmp + "/" + kCheckpointManifest, manifest.str()); !s.ok()) return fail(s);
  return PublishDirectory(tmp, path);
}

Status R2d2Learner::LoadWeights(const std::string& path) {
  const fs::path dir(path);
  CheckpointState state;
  if (Status s = ReadCheckpointState(dir, policy::ArchitectureSignature(online_), model_, &state); !s.ok()) return s;
  policy::QNetwork online(model_), target(model_);
  // The policy a checkpoint is evaluated with is its averaged network when it
  // has one; that policy, not the online snapshot (which scored 61% where the
  // average scored 94%, docs/table1.md), starts the new run as online and
  // target network alike, like any run's first update.
  const bool averaged = fs::exists(dir / kAveragedWeights);
  try {
    torch::load(online, (dir / (averaged ? kAveragedWeights : "online.pt")).string());
    if (!averaged) torch::load(target, (dir / "target.pt").string());
  } catch (const c10::Error& e) {
    return Status::DataLoss(std::string("checkpoint ") + path + ": " + e.what_without_backtrace());
  }
  policy::CopyParameters(online, online_);
  policy::CopyParameters(averaged ? online : target, target_);
  if (averaged_) policy::CopyParameters(online_, averaged_);
  return Status::Ok();
}

Status R2d2Learner::LoadCheckpoint(const std::string& path) {
  const fs::path dir(path);
  CheckpointState state;
  if (Status s = ReadCheckpointState(dir, policy::ArchitectureSignature(online_), model_, &state); !s.ok()) return s;
  policy::QNetwork online(model_), target(model_), averaged{nullptr};
  auto optimizer = std::make_unique<torch::optim::Adam>(
      online->parameters(), torch::optim::AdamOptions(learning_.learning_rate).eps(learning_.adam_epsilon));
  try {
    torch::load(online, (dir / "online.pt").string());
    torch::load(target, (dir / "target.pt").string());
    torch::load(*optimizer, (dir / "optimizer.pt").string());
    if (averaged_) {
      averaged = policy::QNetwork(model_);
      // A checkpoint of a run without averaging starts the average at its online weights.
      if (fs::exists(dir / kAveragedWeights)) {
        torch::load(averaged, (dir / kAveragedWeights).string());
      } else {
        policy::CopyParameters(online, averaged);
      }
    }
  } catch (const c10::Error& e) {
    return Status::DataLoss(std::string("checkpoint ") + path + ": " + e.what_without_backtrace());
  }
  for (auto& p : target->parameters()) p.set_requires_grad(false);
  if (averaged) {
    for (auto& p : averaged->parameters()) p.set_requires_grad(false);
  }
  online_ = online;
  target_ = target;
  averaged_ = averaged;
  optimizer_ = std::move(optimizer);
  updates_ = state.counters.updates;
  return Status::Ok();
}

}  // namespace trackgym::learner
