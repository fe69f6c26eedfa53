#include "trackgym/launcher/checkpoint_paths.h"

#include <filesystem>
#include <stdexcept>

#include "trackgym/common/checkpoint_directory.h"

namespace trackgym::launcher {

namespace fs = std::filesystem;

std::string CheckpointDirOf(const std::string& given) {
  if (fs::exists(fs::path(given) / "MANIFEST")) return "";
  for (const std::string& dir : {given + "/checkpoints", given}) {
    if (!NewestCheckpoint(dir, "MANIFEST").empty()) return dir;
  }
  throw std::runtime_error(given + ": no learner checkpoint there");
}

std::string ResolveCheckpoint(const std::string& given) {
  const std::string dir = CheckpointDirOf(given);
  return dir.empty() ? given : NewestCheckpoint(dir, "MANIFEST");
}

std::string FindRunConfig(const std::string& checkpoint) {
  for (fs::path p = fs::absolute(checkpoint); !p.empty() && p != p.root_path(); p = p.parent_path()) {
    if (fs::exists(p / "config.yaml")) return (p / "config.yaml").string();
  }
  throw std::runtime_error("no config.yaml above " + checkpoint + "; pass --config");
}

}  // namespace trackgym::launcher
