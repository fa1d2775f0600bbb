#include "sim/io/paths.h"

#include <filesystem>

namespace mocaman {

std::string sourceDir() { return MOCAMAN_SOURCE_DIR; }
std::string defaultScenePath() { return sourceDir() + "/sim/tasks/painting/painting_cell.xml"; }
std::string defaultUrdfPath() { return sourceDir() + "/models/moca/moca.urdf"; }

std::string resolvePath(const std::string& base_dir, const std::string& p) {
  namespace fs = std::filesystem;
  const fs::path full = (!p.empty() && p[0] == '/') ? fs::path(p) : fs::path(base_dir) / p;
  return fs::absolute(full).lexically_normal().string();
}

}  // namespace mocaman
