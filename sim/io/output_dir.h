// Output directories of runs: created on demand, never silently mixed with earlier results.
#pragma once
#include <string>

namespace mocaman {

// Makes `dir` ready for a run's files. An existing non-empty directory is refused (throws
// std::runtime_error naming it) unless `force`, which removes the files a run writes there.
void prepareOutputDir(const std::string& dir, bool force);

// True when progress lines are wanted: stderr is a terminal and CI is not set.
bool interactiveTerminal();

}  // namespace mocaman
