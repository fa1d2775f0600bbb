#include "sim/scenario/yaml_overrides.h"

#include "controller/yaml_reader.h"

namespace mocaman {

void applyOverride(YAML::Node root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("--set " + assignment + ": expected KEY=VALUE");
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + assignment + ": value is not valid YAML (" + e.msg + ")");
  }
  std::vector<std::string> keys;
  for (size_t start = 0;;) {
    const auto dot = path.find('.', start);
    keys.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node node = root;
  for (size_t i = 0; i < keys.size(); ++i) {
    const std::string& k = keys[i];
    if (k.empty()) throw ConfigError("--set " + assignment + ": empty key in '" + path + "'");
    const bool last = i + 1 == keys.size();
    if (node.IsSequence()) {
      if (k.find_first_not_of("0123456789") != std::string::npos || std::stoul(k) >= node.size())
        throw ConfigError("--set " + assignment + ": '" + k + "' is not an index of the list (size " +
                          std::to_string(node.size()) + ")");
      if (last) {
        node[std::stoul(k)] = value;
        return;
      }
      node.reset(node[std::stoul(k)]);
      continue;
    }
    if (!node.IsMap() && !node.IsNull())
      throw ConfigError("--set " + assignment + ": '" + keys[i - 1] + "' is not a map");
    if (last) {
      node[k] = value;
      return;
    }
    YAML::Node child = node[k];
    if (!child.IsDefined() || child.IsNull()) node[k] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[k]);
  }
}

YAML::Node deepMerge(const YAML::Node& base, const YAML::Node& over) {
  if (!over.IsDefined() || over.IsNull()) return YAML::Clone(base);
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& b = base;
    out[key] = b[key].IsDefined() ? deepMerge(b[key], kv.second) : YAML::Clone(kv.second);
  }
  return out;
}

std::vector<std::string> overridesFromMap(YamlMap& m, const std::string& key) {
  std::vector<std::string> out;
  const YAML::Node set = m.raw(key);
  if (!set.IsDefined() || set.IsNull()) return out;
  if (!set.IsMap()) m.fail(key, "expected a map of path: value");
  for (const auto& kv : set) {
    YAML::Emitter e;
    e << YAML::Flow << kv.second;
    out.push_back(kv.first.as<std::string>() + "=" + e.c_str());
  }
  return out;
}

}  // namespace mocaman
