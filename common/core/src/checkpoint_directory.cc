#include "trackgym/common/checkpoint_directory.h"

#include <algorithm>
#include <filesystem>

#include <spdlog/spdlog.h>

namespace trackgym {

namespace fs = std::filesystem;

std::vector<std::pair<uint64_t, std::string>> CompleteCheckpoints(const std::string& dir,
                                                                  const std::string& marker) {
  static const std::string kPrefix = "checkpoint-";
  std::vector<std::pair<uint64_t, std::string>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0) continue;
    const std::string number = name.substr(kPrefix.size());
    if (number.empty() || !std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      continue;  // temporaries such as checkpoint-7.tmp
    }
    if (!fs::is_regular_file(entry.path() / marker)) continue;
    found.emplace_back(std::stoull(number), entry.path().string());
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::string NewestCheckpoint(const std::string& dir, const std::string& marker) {
  const auto found = CompleteCheckpoints(dir, marker);
  return found.empty() ? "" : found.back().second;
}

std::string LoadNewestCheckpoint(const std::string& dir, const std::string& marker,
                                 const std::function<Status(const std::string&)>& load, Status* last_error) {
  const auto found = CompleteCheckpoints(dir, marker);
  for (auto it = found.rbegin(); it != found.rend(); ++it) {
    Status s = load(it->second);
    if (s.ok()) return it->second;
    spdlog::warn("skipping checkpoint {}: {}{}", it->second, s.ToString(),
                 std::next(it) == found.rend() ? "" : "; trying the one before it");
    if (last_error != nullptr) *last_error = std::move(s);
  }
  return "";
}

void PruneCheckpoints(const std::string& dir, const std::string& marker, size_t keep) {
  auto found = CompleteCheckpoints(dir, marker);
  std::error_code ec;
  for (size_t i = 0; i + keep < found.size(); ++i) fs::remove_all(found[i].second, ec);
}

}  // namespace trackgym
