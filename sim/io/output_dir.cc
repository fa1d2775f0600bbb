#include "sim/io/output_dir.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace mocaman {

void prepareOutputDir(const std::string& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw std::runtime_error(dir + ": exists and is not a directory");
  if (fs::exists(dir, ec) && !fs::is_empty(dir, ec)) {
    if (!force)
      throw std::runtime_error(dir + ": holds earlier results (use --force to replace them, or -o another directory)");
    for (const char* f : {"trajectory.csv", "events.csv", "metrics.json", "scenario.resolved.yaml"})
      fs::remove(fs::path(dir) / f, ec);
  }
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw std::runtime_error(dir + ": cannot create directory");
  if (::access(dir.c_str(), W_OK) != 0) throw std::runtime_error(dir + ": not writable");
}

bool interactiveTerminal() { return ::isatty(2) && !std::getenv("CI"); }

}  // namespace mocaman
