// Strict YAML reading for configuration files: every field is read by name with its unit in the
// key, a missing optional field gets its default written back into the node (so the node becomes
// the fully resolved configuration), and unknown keys are errors. Errors are ConfigError with
// "file:line: field 'a.b': reason". A vector field also accepts one number for all its entries.
#pragma once
#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "controller/eigen_types.h"

namespace mocaman {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class YamlMap {
 public:
  // `node` must be a map (or null, read as empty). `prefix` is the dotted path of this map.
  YamlMap(YAML::Node node, std::string file, std::string prefix = "");

  bool has(const std::string& key) const;
  // Required field.
  template <class T>
  T get(const std::string& key);
  // Optional field; the default is written into the node when absent.
  template <class T>
  T get(const std::string& key, const T& fallback);
  // A number that must be > 0 (or >= 0), required or with a default.
  double positive(const std::string& key);
  double positive(const std::string& key, double fallback);
  double nonNegative(const std::string& key);
  double nonNegative(const std::string& key, double fallback);
  // Sub-map; created empty when absent so that its defaults get written too.
  YamlMap map(const std::string& key);
  YAML::Node raw(const std::string& key);                    // marks the key used; the caller parses it
  void allow(const std::string& key) { used_.insert(key); }  // an optional key read elsewhere

  // Throws for the first key that was never read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& why) const;
  std::string where(const std::string& key) const;  // "file:line: field 'prefix.key'"
  const std::string& file() const { return file_; }
  std::string path(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

 private:
  template <class T>
  T convert(const std::string& key, const YAML::Node& value) const;
  YAML::Node node_;
  std::string file_, prefix_;
  std::set<std::string> used_;
};

}  // namespace mocaman
