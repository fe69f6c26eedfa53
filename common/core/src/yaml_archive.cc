#include "trackgym/common/yaml_archive.h"

namespace trackgym {

namespace internal {

std::string Describe(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::string JoinKey(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

}  // namespace internal

YamlReadArchive::YamlReadArchive(const YAML::Node& node, std::string key_prefix, std::string source)
    : node_(node), prefix_(std::move(key_prefix)), source_(std::move(source)) {}

void YamlReadArchive::RejectUnknownKeys() const {
  if (!node_.IsMap()) return;
  for (const auto& entry : node_) {
    // A YAML key may itself be a list or a map ("? {a: 1}: 2"): not a name.
    if (!entry.first.IsScalar()) {
      throw ConfigError(internal::JoinKey(prefix_, "?"), internal::Describe(entry.first),
                        "a key must be a plain name, not a list or a map", source_);
    }
    const std::string name = entry.first.Scalar();
    if (visited_.count(name) == 0) {
      std::string known;
      for (const auto& k : visited_) known += (known.empty() ? "" : ", ") + k;
      throw ConfigError(internal::JoinKey(prefix_, name), internal::Describe(entry.second),
                        "unknown key (known keys here: " + known + ")", source_);
    }
  }
}

void YamlReadArchive::Fail(const std::string& key, const YAML::Node& node,
                           const std::string& reason) const {
  throw ConfigError(key, internal::Describe(node), reason, source_);
}

}  // namespace trackgym
