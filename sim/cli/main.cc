// mocaman: the command-line program. Each subcommand lives in its own cli_*.cc file; errors
// surface as one line on stderr and the exit codes of design.md §5.
#include <CLI/CLI.hpp>

#include <iostream>

#include "sim/cli/cli.h"

int main(int argc, char** argv) {
  mocaman::installMujocoHandlers();
  CLI::App app{"MOCA-MAN Sim: a simulation testbed for a human-guided mobile manipulator"};
  app.require_subcommand(1);
  mocaman::registerModelInfo(app);
  mocaman::registerRun(app);
  mocaman::registerCompare(app);
  mocaman::registerSweep(app);
  mocaman::registerRender(app);
  mocaman::registerBench(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : mocaman::kExitBadInput;
  }
  return mocaman::exitCode();
}
