#include "sim/io/provenance.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <ctime>
#include <mutex>
#include <utility>
#include <vector>

#include "mocaman_git.h"  // generated at build time by cmake/git_info.cmake

namespace mocaman {
namespace {

std::string g_command_line;

// A shell-readable command line: arguments with spaces or quotes are single-quoted.
std::string quoted(const std::string& a) {
  if (!a.empty() && a.find_first_of(" \t\n'\"\\$`*?;&|<>()") == std::string::npos) return a;
  std::string q = "'";
  for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string hostName() {
  char buf[256] = "";
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string compilerName() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

}  // namespace

void setProvenanceCommandLine(int argc, const char* const* argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) g_command_line += (i ? " " : "") + quoted(argv[i]);
}

const Provenance& provenance() {
  static std::once_flag once;
  static Provenance p;
  std::call_once(once, [] {
    p.version = MOCAMAN_PROJECT_VERSION;
    p.git_commit = MOCAMAN_GIT_COMMIT;
    p.git_dirty = MOCAMAN_GIT_DIRTY;
    p.git_describe = MOCAMAN_GIT_DESCRIBE;
    p.mujoco_version = mj_versionString();
    p.compiler = compilerName();
    p.command_line = g_command_line;
    p.utc_time = utcNow();
    p.host = hostName();
  });
  return p;
}

std::map<std::string, std::string> provenanceFields(const Provenance& p) {
  return {{"version", p.version},
          {"git_commit", p.git_commit},
          {"git_dirty", p.git_dirty ? "true" : "false"},
          {"git_describe", p.git_describe},
          {"mujoco_version", p.mujoco_version},
          {"compiler", p.compiler},
          {"command_line", p.command_line},
          {"utc_time", p.utc_time},
          {"host", p.host}};
}

std::string commitLabel(const Provenance& p) { return p.git_commit + (p.git_dirty ? "-dirty" : ""); }

nlohmann::ordered_json provenanceJson(const Provenance& p) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [k, v] : std::vector<std::pair<const char*, std::string>>{{"version", p.version},
                                                                             {"git_commit", p.git_commit},
                                                                             {"git_describe", p.git_describe},
                                                                             {"mujoco_version", p.mujoco_version},
                                                                             {"compiler", p.compiler},
                                                                             {"command_line", p.command_line},
                                                                             {"utc_time", p.utc_time},
                                                                             {"host", p.host}}) {
    j[k] = v;
    if (std::string(k) == "git_commit") j["git_dirty"] = p.git_dirty;
  }
  return j;
}

}  // namespace mocaman
