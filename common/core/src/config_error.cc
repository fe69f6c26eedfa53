#include "trackgym/common/config_error.h"

namespace trackgym {

ConfigError::ConfigError(std::string key, std::string value, std::string reason, std::string source)
    : std::runtime_error(Format(key, value, reason, source)),
      key_(std::move(key)),
      value_(std::move(value)),
      reason_(std::move(reason)),
      source_(std::move(source)) {}

std::string ConfigError::Format(const std::string& key, const std::string& value,
                                const std::string& reason, const std::string& source) {
  if (key.empty()) return source.empty() ? reason : source + ": " + reason;  // about a whole file
  std::string text = "config key '" + key + "'";
  if (!value.empty()) text += " = '" + value + "'";
  text += ": " + reason;
  if (!source.empty()) text += " (in " + source + ")";
  return text;
}

ConfigError ConfigError::WithPrefix(const std::string& prefix) const {
  return ConfigError(key_.empty() ? prefix : prefix + "." + key_, value_, reason_, source_);
}

ConfigError ConfigError::WithSource(const std::string& source) const {
  return ConfigError(key_, value_, reason_, source_.empty() ? source : source_);
}

void ConfigCheck(bool condition, const std::string& key, const std::string& value,
                 const std::string& reason) {
  if (!condition) throw ConfigError(key, value, reason);
}

}  // namespace trackgym
