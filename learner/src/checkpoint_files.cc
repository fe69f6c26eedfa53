// Verification of a learner checkpoint's files (checkpoint_files.h).
#include "checkpoint_files.h"

#include <fstream>
#include <sstream>

#include "trackgym/common/checksum.h"
#include "trackgym/common/config_loader.h"

namespace trackgym::learner {

namespace fs = std::filesystem;

namespace {

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// kOk when every file listed in the MANIFEST has its recorded size and CRC.
Status VerifyManifest(const fs::path& dir) {
  if (!fs::is_regular_file(dir / kCheckpointManifest)) {
    return Status::DataLoss("checkpoint " + dir.string() + " is incomplete (no MANIFEST)");
  }
  std::istringstream manifest(ReadFile(dir / kCheckpointManifest));
  size_t listed = 0;
  for (std::string name; manifest >> name;) {
    uint64_t size = 0;
    uint32_t crc = 0;
    manifest >> size >> std::hex >> crc >> std::dec;
    const std::string data = fs::is_regular_file(dir / name) ? ReadFile(dir / name) : std::string();
    if (data.size() != size || Crc32(data.data(), data.size()) != crc) {
      return Status::DataLoss("checkpoint " + dir.string() + ": " + name + " is truncated or corrupt");
    }
    listed += name == kAveragedWeights ? 0 : 1;
  }
  if (listed != std::size(kCheckpointFiles)) {
    return Status::DataLoss("checkpoint " + dir.string() + ": MANIFEST is incomplete");
  }
  return Status::Ok();
}

}  // namespace

Status ReadCheckpointState(const fs::path& dir, const std::string& architecture, const policy::ModelConfig& model,
                           CheckpointState* state) {
  if (Status s = VerifyManifest(dir); !s.ok()) return s;
  try {
    *state = LoadConfig<CheckpointState>((dir / "state.yaml").string());
  } catch (const ConfigError& e) {
    return Status::DataLoss(std::string("checkpoint state: ") + e.what());
  }
  if (state->counters.architecture != architecture) {
    return Status::InvalidArgument("checkpoint " + dir.string() + " holds a network of " +
                                   policy::NetworkShape(state->model) + " (" + state->counters.architecture +
                                   "); this run's network is " + policy::NetworkShape(model) + " (" + architecture + ")");
  }
  return Status::Ok();
}

}  // namespace trackgym::learner
