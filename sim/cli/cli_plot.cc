#include <sys/wait.h>
#include <filesystem>
#include <iostream>
#include <memory>

#include "sim/cli/cli.h"
#include "sim/io/output_commit.h"
#include "sim/io/paths.h"

namespace mocaman {
namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

// The dashboard is drawn by scripts/plot_run.py (matplotlib, the system's python3) into the
// output protocol's staging file (sim/io/output_commit.h).
void registerPlot(CLI::App& app) {
  struct Args {
    std::string run, output;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("plot", "Draw one dashboard of a run (PNG)");
  cmd->add_option("RUN", a->run, "run directory")->required();
  cmd->add_option("-o,--output", a->output, "PNG file (default RUN/dashboard.png)");
  cmd->add_flag("--force", a->force, "replace an existing PNG file");
  cmd->callback([a] {
    runGuarded("plot", [&] {
      const std::string out = a->output.empty() ? a->run + "/dashboard.png" : a->output;
      if (!std::filesystem::is_directory(a->run)) throw std::runtime_error(a->run + ": not a run directory");
      OutputCommit commit(out, OutputKind::kFile, a->force || a->output.empty());  // its own dashboard: redrawn
      const std::string cmdline = "/usr/bin/python3 " + shellQuote(dataDir() + "/scripts/plot_run.py") + " " +
                                  shellQuote(a->run) + " -o " + shellQuote(commit.staging()) + " >/dev/null";
      const int status = std::system(cmdline.c_str());
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : kExitSystemError;
      if (code != kExitOk) return code;
      commit.commit();
      std::printf("%s\n", out.c_str());
      return kExitOk;
    });
  });
}

}  // namespace mocaman
