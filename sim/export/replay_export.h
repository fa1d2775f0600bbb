// Writes a static web page that replays a run in the browser (web/replay/: MuJoCo's WebAssembly
// module poses the run's own model, three.js draws it): the page, its libraries (copied from the
// npm packages the setup installed: nothing is fetched from elsewhere, it works offline), the
// run's model files (the scene and every file it includes) and run.json (the logged rows).
#pragma once
#include <string>

namespace mocaman {

// Fills the directory `out_dir` (the output protocol's staging directory: sim/io/output_commit.h).
// Throws std::runtime_error naming the file for a missing run, model or library, IoError when a
// write fails.
void exportReplay(const std::string& run_dir, const std::string& out_dir);

}  // namespace mocaman
