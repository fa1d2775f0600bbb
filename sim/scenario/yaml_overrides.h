// `--set a.b.c=value` overrides on a YAML tree, and the deep merge of a gains file under a
// scenario's inline controller block. Values are parsed as YAML (numbers, lists, booleans).
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "controller/yaml_reader.h"

namespace mocaman {

// Applies "path=value"; sequence elements are addressed by index (human.script.3.walk.speed_mps).
// Throws ConfigError "--set <arg>: <reason>".
void applyOverride(YAML::Node root, const std::string& assignment);

// A file's `key: {path: value, ...}` map (sweeps, experiments) as "path=value" assignments; absent
// or null: none. ConfigError naming the file's field when it is not a map.
std::vector<std::string> overridesFromMap(YamlMap& m, const std::string& key);

// A deep copy of `base` with every key of `over` replacing or merging into it.
YAML::Node deepMerge(const YAML::Node& base, const YAML::Node& over);

}  // namespace mocaman
