#include "trackgym/run/preset_path.h"

#include <filesystem>
#include <vector>

#include "trackgym/common/config_error.h"
#include "trackgym/common/executable_dir.h"

namespace trackgym::run {

namespace fs = std::filesystem;

std::string ResolvePreset(const std::string& name_or_path, const std::string& flag) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 5 && name_or_path.compare(name_or_path.size() - 5, 5, ".yaml") == 0);
  if (is_path) return name_or_path;
  const std::string file = name_or_path + ".yaml";
  std::vector<fs::path> places{fs::path("configs") / file};
  if (const fs::path exe = ExecutableDir(); !exe.empty()) {
    places.push_back((exe / ".." / "share" / "trackgym" / "configs" / file).lexically_normal());
  }
  places.push_back(fs::path(TRACKGYM_SOURCE_CONFIGS_DIR) / file);
  std::string looked;
  for (const fs::path& p : places) {
    if (fs::is_regular_file(p)) return p.string();
    looked += (looked.empty() ? "" : ", ") + p.string();
  }
  throw ConfigError(flag, name_or_path, "no preset of that name (looked for " + looked + ")");
}

}  // namespace trackgym::run
