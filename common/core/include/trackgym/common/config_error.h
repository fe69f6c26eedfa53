#pragma once
// ConfigError: thrown when a config cannot be loaded or fails Validate().
// It names the key (dotted path), the offending value and the source (file or
// command-line override) so that the user can fix it without guessing.

#include <stdexcept>
#include <string>

namespace trackgym {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string key, std::string value, std::string reason, std::string source = "");

  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& reason() const { return reason_; }
  const std::string& source() const { return source_; }

  // Same error with `prefix.` prepended to the key.
  ConfigError WithPrefix(const std::string& prefix) const;
  // Same error attributed to `source` (kept if already set).
  ConfigError WithSource(const std::string& source) const;

 private:
  static std::string Format(const std::string& key, const std::string& value,
                            const std::string& reason, const std::string& source);
  std::string key_, value_, reason_, source_;
};

// Throws ConfigError(key, value, reason) unless `condition` holds.
void ConfigCheck(bool condition, const std::string& key, const std::string& value,
                 const std::string& reason);

// Runs section.Validate(), prefixing the key of any error with `name`.
template <typename Section>
void ValidateSection(const std::string& name, const Section& section) {
  try {
    section.Validate();
  } catch (const ConfigError& e) {
    throw e.WithPrefix(name);
  }
}

}  // namespace trackgym
