#include <iostream>
#include <memory>
#include <stdexcept>

#include "sim/cli/cli.h"
#include "sim/io/paths.h"
#include "sim/world/mj_handles.h"
#include "sim/world/model_info.h"

namespace mocaman {

void registerModelInfo(CLI::App& app) {
  auto model = std::make_shared<std::string>(defaultScenePath());
  CLI::App* cmd =
      app.add_subcommand("model-info", "Print DoFs, actuators, sensors, masses, limits and cameras of a model");
  cmd->add_option("MODEL", *model, "MJCF file (default: the painting cell)");
  cmd->callback([model] {
    runGuarded("model-info", [model] {
      MjModelPtr m = loadMjModel(*model);
      printModelInfo(m.get(), std::cout);
      return kExitOk;
    });
  });
}

}  // namespace mocaman
