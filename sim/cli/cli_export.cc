#include <filesystem>
#include <iostream>
#include <memory>

#include "sim/cli/cli.h"
#include "sim/export/replay_export.h"
#include "sim/export/run_export.h"

namespace mocaman {

void registerExport(CLI::App& app) {
  struct Args {
    std::string run, format = "mcap", output;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("export", "Export a run directory to a file robotics tools open (MCAP)");
  cmd->add_option("RUN", a->run, "run directory (trajectory.csv, events.csv)")->required();
  cmd->add_option("--format", a->format, "mcap");
  cmd->add_option("-o,--output", a->output, "output file")->required();
  cmd->add_flag("--force", a->force, "replace an existing output file");
  cmd->callback([a] {
    runGuarded("export", [&] {
      if (a->format != "mcap") throw std::runtime_error("--format " + a->format + ": unknown (mcap)");
      if (std::filesystem::exists(a->output) && !a->force)
        throw std::runtime_error(a->output + ": exists (use --force to replace it)");
      exportRunMcap(a->run, a->output);
      std::printf("%s -> %s\n", a->run.c_str(), a->output.c_str());
      return kExitOk;
    });
  });
}

void registerReplay(CLI::App& app) {
  struct Args {
    std::string run, output;
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("replay", "Write a static web page that replays a run in the browser");
  cmd->add_option("RUN", a->run, "run directory")->required();
  cmd->add_option("-o,--output", a->output, "directory of the page (serve it, open index.html)")->required();
  cmd->add_flag("--force", a->force, "replace an existing page directory");
  cmd->callback([a] {
    runGuarded("replay", [&] {
      if (a->force) std::filesystem::remove_all(a->output);
      exportReplay(a->run, a->output);
      std::printf("%s -> %s/index.html (serve the folder: python3 -m http.server -d %s)\n", a->run.c_str(),
                  a->output.c_str(), a->output.c_str());
      return kExitOk;
    });
  });
}

}  // namespace mocaman
