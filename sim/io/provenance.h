// What made an output: the program's version and the exact commit it was built from (with a
// dirty flag for uncommitted changes), the MuJoCo library it runs on, the compiler, the command
// line, the UTC time the process started and the host. Written into every metrics.json, resolved
// scenario, sweep and study manifest and MCAP file; never into a trajectory (those stay
// byte-identical between runs), and compare/golden ignore it.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace mocaman {

struct Provenance {
  std::string version, git_commit, git_describe, mujoco_version, compiler, command_line, utc_time, host;
  bool git_dirty = false;
};

// Records the command line (main calls it once; without it the command line is empty).
void setProvenanceCommandLine(int argc, const char* const* argv);
// This process's provenance; the time is taken at the first call.
const Provenance& provenance();
// As a flat string map (name -> value), the form YAML, JSON and MCAP metadata all hold.
std::map<std::string, std::string> provenanceFields(const Provenance& p);
// The commit as one field: 40 hex digits, "-dirty" appended for uncommitted changes (a table's
// git_commit column).
std::string commitLabel(const Provenance& p);
// The provenance block of every JSON the project writes (git_dirty a boolean, the rest strings).
nlohmann::ordered_json provenanceJson(const Provenance& p);

}  // namespace mocaman
