#include "trackgym/common/config_loader.h"

#include <filesystem>

namespace trackgym {

YAML::Node ParseOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(assignment, "", "override must look like key.path=value", "--set");
  }
  const std::string path = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, text, std::string("not valid YAML: ") + e.what(), "--set");
  }
  std::vector<std::string> parts;
  std::stringstream stream(path);
  for (std::string part; std::getline(stream, part, '.');) {
    if (part.empty()) throw ConfigError(path, text, "empty component in key path", "--set");
    parts.push_back(part);
  }
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
    YAML::Node parent(YAML::NodeType::Map);
    parent[*it] = value;
    value = parent;
  }
  return value;
}

YAML::Node LoadYamlFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw ConfigError("", "", "config file not found", path);
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError("", "", std::string("not valid YAML: ") + e.what(), path);
  }
}

std::vector<std::pair<std::string, YAML::Node>> LoadYamlFileWithBases(const std::string& path) {
  constexpr int kMaxDepth = 16;
  std::vector<std::pair<std::string, YAML::Node>> chain;
  std::string file = path;
  while (true) {
    YAML::Node root = LoadYamlFile(file);
    std::string base;
    if (root.IsMap() && root["base"]) {
      const YAML::Node b = root["base"];
      if (!b.IsScalar() || b.Scalar().empty()) throw ConfigError("base", "", "must name a config file", file);
      base = (std::filesystem::path(file).parent_path() / b.Scalar()).lexically_normal().string();
      root.remove("base");
    }
    chain.emplace_back(file, root);
    if (base.empty()) break;
    for (const auto& [seen, node] : chain) {
      if (std::filesystem::exists(base) && std::filesystem::equivalent(seen, base)) {
        throw ConfigError("base", base, "makes a cycle of base files", file);
      }
    }
    if (chain.size() > kMaxDepth) throw ConfigError("base", base, "nests too deep", file);
    file = base;
  }
  return {chain.rbegin(), chain.rend()};
}

}  // namespace trackgym
