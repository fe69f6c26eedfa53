#pragma once
// YAML archives for config structs (Drake's "name-value visitor" idiom).
//
// A config struct lists its fields once:
//
//   template <typename Archive> void Serialize(Archive* a) {
//     a->Visit("domain_id", &domain_id);
//     a->Visit("transport", &transport);   // nested struct
//   }
//
// YamlReadArchive fills the fields present in a YAML map (absent ones keep
// their defaults) and rejects unknown keys and unconvertible values with a
// ConfigError naming the key, value and source. YamlWriteArchive emits every
// field, so write → read gives back an equal struct.
//
// Supported field types: bool, integers, double, std::string, std::vector of
// any of these, and nested structs with Serialize().

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "trackgym/common/config_error.h"

namespace trackgym {

class YamlReadArchive;

namespace internal {
template <typename T, typename = void>
struct HasSerialize : std::false_type {};
template <typename T>
struct HasSerialize<T, std::void_t<decltype(std::declval<T&>().Serialize(
                           std::declval<YamlReadArchive*>()))>> : std::true_type {};

template <typename T>
struct IsVector : std::false_type {};
template <typename T, typename A>
struct IsVector<std::vector<T, A>> : std::true_type {};

std::string Describe(const YAML::Node& node);
std::string JoinKey(const std::string& prefix, const std::string& name);
}  // namespace internal

class YamlReadArchive {
 public:
  // `node` must be a map (or null: every field keeps its default).
  YamlReadArchive(const YAML::Node& node, std::string key_prefix, std::string source);

  template <typename T>
  void Visit(const char* name, T* field) {
    visited_.insert(name);
    if (!node_.IsMap()) return;
    const YAML::Node child = node_[name];
    if (!child.IsDefined()) return;
    Read(child, internal::JoinKey(prefix_, name), field);
  }

  // Throws ConfigError for the first key in the map that no Visit named.
  void RejectUnknownKeys() const;

  // Reads a whole struct from `node`, rejecting unknown keys at every level.
  template <typename T>
  static void ReadStruct(const YAML::Node& node, const std::string& prefix,
                         const std::string& source, T* out) {
    if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
      throw ConfigError(prefix.empty() ? "<root>" : prefix, internal::Describe(node),
                        "expected a map of keys", source);
    }
    YamlReadArchive archive(node, prefix, source);
    out->Serialize(&archive);
    archive.RejectUnknownKeys();
  }

 private:
  template <typename T>
  void Read(const YAML::Node& node, const std::string& key, T* out) {
    if constexpr (internal::HasSerialize<T>::value) {
      ReadStruct(node, key, source_, out);
    } else if constexpr (internal::IsVector<T>::value) {
      if (!node.IsSequence()) Fail(key, node, "expected a list");
      T values;
      for (size_t i = 0; i < node.size(); ++i) {
        typename T::value_type v{};
        Read(node[i], key + "[" + std::to_string(i) + "]", &v);
        values.push_back(std::move(v));
      }
      *out = std::move(values);
    } else if constexpr (std::is_same_v<T, bool>) {
      *out = Scalar<bool>(node, key, "expected true or false");
    } else if constexpr (std::is_integral_v<T>) {
      const auto wide = Scalar<long long>(node, key, "expected an integer");
      if (wide < static_cast<long long>(std::numeric_limits<T>::min()) ||
          (wide > 0 && static_cast<unsigned long long>(wide) >
                           static_cast<unsigned long long>(std::numeric_limits<T>::max()))) {
        Fail(key, node, "integer out of range for this key");
      }
      *out = static_cast<T>(wide);
    } else if constexpr (std::is_floating_point_v<T>) {
      *out = static_cast<T>(Scalar<double>(node, key, "expected a number"));
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!node.IsScalar() && !node.IsNull()) Fail(key, node, "expected a string");
      *out = node.IsNull() ? std::string() : node.Scalar();
    } else {
      static_assert(sizeof(T) == 0, "unsupported config field type");
    }
  }

  template <typename V>
  V Scalar(const YAML::Node& node, const std::string& key, const char* expectation) {
    if (!node.IsScalar()) Fail(key, node, expectation);
    try {
      return node.as<V>();
    } catch (const YAML::Exception&) {
      Fail(key, node, expectation);
    }
    return V{};
  }

  [[noreturn]] void Fail(const std::string& key, const YAML::Node& node,
                         const std::string& reason) const;

  YAML::Node node_;
  std::string prefix_;
  std::string source_;
  std::set<std::string> visited_;
};

class YamlWriteArchive {
 public:
  template <typename T>
  void Visit(const char* name, const T* field) {
    node_[name] = Write(*field);
  }
  template <typename T>
  void Visit(const char* name, T* field) {
    Visit(name, static_cast<const T*>(field));
  }

  template <typename T>
  static YAML::Node WriteStruct(const T& value) {
    YamlWriteArchive archive;
    const_cast<T&>(value).Serialize(&archive);  // Serialize only reads through this archive
    return archive.node_;
  }

 private:
  template <typename T>
  static YAML::Node Write(const T& value) {
    if constexpr (internal::HasSerialize<T>::value) {
      return WriteStruct(value);
    } else if constexpr (internal::IsVector<T>::value) {
      YAML::Node list(YAML::NodeType::Sequence);
      for (const auto& v : value) list.push_back(Write(v));
      return list;
    } else {
      return YAML::Node(value);
    }
  }

  YAML::Node node_{YAML::NodeType::Map};
};

}  // namespace trackgym
