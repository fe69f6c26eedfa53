#pragma once
// Loading config structs from YAML files plus command-line overrides.
//
//   auto cfg = LoadConfig<run::RunConfig>("configs/basic.yaml", {"transport.domain_id=7"});
//
// Order: defaults, then the file, then each override in turn, then the
// struct's DeriveDefaults() if it has one, then Validate(). Any problem throws ConfigError naming key, value and source
// (the file, or the override as typed). Call from main / construction only.
//
// A file may start from another: a top-level `base: other.yaml` (relative
// to the file's directory) is read first, and the file's own keys then
// change it, so a preset states only what differs from its base.

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "trackgym/common/config_error.h"
#include "trackgym/common/yaml_archive.h"

namespace trackgym {

// Parses "a.b.c=value" into a YAML map {a: {b: {c: value}}}; the value is
// read as YAML (so "[1, 2]" is a list). Throws ConfigError when malformed.
YAML::Node ParseOverride(const std::string& assignment);

// Parses a file into YAML; throws ConfigError for a missing file or bad YAML.
YAML::Node LoadYamlFile(const std::string& path);

// The chain of files `path` is built on, most basic first, ending with
// `path` itself, each with its `base` key removed. Throws ConfigError for a
// missing or unreadable file, a `base` that is not a file name, or a cycle.
std::vector<std::pair<std::string, YAML::Node>> LoadYamlFileWithBases(const std::string& path);

// Applies the config file at `path` (and its bases) on top of `config`:
// keys it does not mention keep their current values. No Validate().
template <typename T>
void ApplyConfigFile(const std::string& path, T* config) {
  for (const auto& [file, root] : LoadYamlFileWithBases(path)) YamlReadArchive::ReadStruct(root, "", file, config);
}

template <typename T>
void ApplyOverrides(const std::vector<std::string>& overrides, T* config) {
  for (const auto& assignment : overrides) {
    YamlReadArchive::ReadStruct(ParseOverride(assignment), "", "--set " + assignment, config);
  }
}

// A config may derive some values from others once everything is applied
// (a member `void DeriveDefaults()`, e.g. the network's input size from the
// camera's); others have nothing to derive.
template <typename T>
auto DeriveDefaults(T* config, int) -> decltype(config->DeriveDefaults(), void()) {
  config->DeriveDefaults();
}
template <typename T>
void DeriveDefaults(T*, long) {}

// Applies `overrides` to `config`, derives defaults, then Validate(), whose
// errors name `source`.
template <typename T>
T OverriddenAndValidated(T config, const std::string& source, const std::vector<std::string>& overrides) {
  ApplyOverrides(overrides, &config);
  DeriveDefaults(&config, 0);
  try {
    config.Validate();
  } catch (const ConfigError& e) {
    throw e.WithSource(overrides.empty() ? source : source + " with --set overrides");
  }
  return config;
}

template <typename T>
T LoadConfigFromYaml(const YAML::Node& root, const std::string& source,
                     const std::vector<std::string>& overrides = {}) {
  T config;
  YamlReadArchive::ReadStruct(root, "", source, &config);
  return OverriddenAndValidated(std::move(config), source, overrides);
}

template <typename T>
T LoadConfig(const std::string& path, const std::vector<std::string>& overrides = {}) {
  T config;
  ApplyConfigFile(path, &config);
  return OverriddenAndValidated(std::move(config), path, overrides);
}

// Defaults plus overrides only (no file).
template <typename T>
T LoadConfigDefaults(const std::vector<std::string>& overrides = {}) {
  return LoadConfigFromYaml<T>(YAML::Node(YAML::NodeType::Map), "defaults", overrides);
}

// `path` plus overrides, or the defaults plus overrides when `path` is empty
// (a `--config` flag left out).
template <typename T>
T LoadConfigOrDefaults(const std::string& path, const std::vector<std::string>& overrides = {}) {
  return path.empty() ? LoadConfigDefaults<T>(overrides) : LoadConfig<T>(path, overrides);
}

// Like LoadConfigOrDefaults, but reads only the top-level `sections` of the
// file (and of its bases): a tool that needs a few sections of a run's
// config (say transport and logging) takes the whole file and ignores the
// keys it has no struct for, instead of refusing them as unknown.
template <typename T>
T LoadConfigSections(const std::string& path, const std::vector<std::string>& sections,
                     const std::vector<std::string>& overrides = {}) {
  T config;
  if (path.empty()) return OverriddenAndValidated(std::move(config), "defaults", overrides);
  for (const auto& [file, root] : LoadYamlFileWithBases(path)) {
    YAML::Node own(YAML::NodeType::Map);
    for (const auto& section : sections) {
      if (root[section]) own[section] = root[section];
    }
    YamlReadArchive::ReadStruct(own, "", file, &config);
  }
  return OverriddenAndValidated(std::move(config), path, overrides);
}

template <typename T>
std::string ConfigToYaml(const T& config) {
  YAML::Emitter out;
  out << YamlWriteArchive::WriteStruct(config);
  return std::string(out.c_str()) + "\n";
}

}  // namespace trackgym
