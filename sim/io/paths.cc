#include "sim/io/paths.h"

namespace mocaman {

std::string sourceDir() { return MOCAMAN_SOURCE_DIR; }
std::string defaultScenePath() { return sourceDir() + "/sim/tasks/painting/painting_cell.xml"; }
std::string defaultUrdfPath() { return sourceDir() + "/models/moca/moca.urdf"; }

}  // namespace mocaman
