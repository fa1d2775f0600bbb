// A run's file without its provenance block (sim/io/provenance.h), which names the process that
// wrote it (command line, time): two runs of the same inputs agree byte for byte on the rest.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/scenario_run.h"

namespace mocaman::test {

// metrics.json: re-dumped without "provenance"; scenario.resolved.yaml: its text before the last
// top-level map `provenance:`; other files as they are.
inline std::string withoutProvenance(const std::string& path) {
  const std::string text = readFile(path);
  if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0) {
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(text, nullptr, false);
    if (j.is_discarded()) return text;
    j.erase("provenance");
    return j.dump(2);
  }
  const size_t at = text.rfind("\nprovenance:\n");
  return at == std::string::npos ? text : text.substr(0, at + 1);
}

}  // namespace mocaman::test
