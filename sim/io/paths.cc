#include "sim/io/paths.h"

#include <cstdlib>
#include <filesystem>

namespace mocaman {
namespace {

namespace fs = std::filesystem;

std::string findDataDir() {
  if (const char* env = std::getenv("MOCAMAN_DATA"); env && *env) return fs::absolute(env).lexically_normal().string();
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path share = exe.parent_path().parent_path() / "share" / "mocaman";
    if (fs::is_directory(share / "scenarios", ec)) return share.string();
  }
  return MOCAMAN_SOURCE_DIR;
}

}  // namespace

std::string dataDir() {
  static const std::string dir = findDataDir();
  return dir;
}
std::string defaultScenePath() { return dataDir() + "/sim/tasks/painting/painting_cell.xml"; }
std::string defaultUrdfPath() { return dataDir() + "/models/moca/moca.urdf"; }

std::string resolvePath(const std::string& base_dir, const std::string& p) {
  const fs::path full = (!p.empty() && p[0] == '/') ? fs::path(p) : fs::path(base_dir) / p;
  return fs::absolute(full).lexically_normal().string();
}

}  // namespace mocaman
