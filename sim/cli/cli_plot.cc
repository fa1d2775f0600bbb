#include <sys/wait.h>
#include <filesystem>
#include <iostream>
#include <memory>

#include "sim/cli/cli.h"
#include "sim/io/paths.h"

namespace mocaman {

// The dashboard is drawn by scripts/plot_run.py (matplotlib, the system's python3).
void registerPlot(CLI::App& app) {
  struct Args {
    std::string run, output;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("plot", "Draw one dashboard of a run (PNG)");
  cmd->add_option("RUN", a->run, "run directory")->required();
  cmd->add_option("-o,--output", a->output, "PNG file (default RUN/dashboard.png)");
  cmd->callback([a] {
    const std::string out = a->output.empty() ? a->run + "/dashboard.png" : a->output;
    if (!std::filesystem::is_directory(a->run)) {
      std::cerr << "mocaman plot: " << a->run << ": not a run directory\n";
      setExitCode(kExitBadInput);
      return;
    }
    auto quote = [](const std::string& s) {
      std::string q = "'";
      for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return q + "'";
    };
    const std::string cmdline =
        "/usr/bin/python3 " + quote(sourceDir() + "/scripts/plot_run.py") + " " + quote(a->run) + " -o " + quote(out);
    const int status = std::system(cmdline.c_str());
    setExitCode(WIFEXITED(status) ? WEXITSTATUS(status) : kExitBadInput);
  });
}

}  // namespace mocaman
