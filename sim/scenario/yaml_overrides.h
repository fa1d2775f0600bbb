// `--set a.b.c=value` overrides on a YAML tree, and the deep merge of a gains file under a
// scenario's inline controller block. Values are parsed as YAML (numbers, lists, booleans).
#pragma once
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace mocaman {

// Applies "path=value"; sequence elements are addressed by index (human.script.3.walk.speed_mps).
// Throws ConfigError "--set <arg>: <reason>".
void applyOverride(YAML::Node root, const std::string& assignment);

// A deep copy of `base` with every key of `over` replacing or merging into it.
YAML::Node deepMerge(const YAML::Node& base, const YAML::Node& over);

}  // namespace mocaman
