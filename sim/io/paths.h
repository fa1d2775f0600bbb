// Where the shipped models and scenarios are: the source tree this binary was built from.
#pragma once
#include <string>

namespace mocaman {

std::string sourceDir();         // MOCAMAN_SOURCE_DIR at build time
std::string defaultScenePath();  // sim/tasks/painting/painting_cell.xml
std::string defaultUrdfPath();   // models/moca/moca.urdf

// Absolute, normalised path of `p` relative to base_dir (resolved files must work from anywhere).
std::string resolvePath(const std::string& base_dir, const std::string& p);

}  // namespace mocaman
