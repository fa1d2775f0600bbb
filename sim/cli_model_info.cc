#include <iostream>
#include <memory>
#include <stdexcept>

#include "sim/cli.h"
#include "sim/mj_handles.h"
#include "sim/model_info.h"
#include "sim/paths.h"

namespace mocaman {

void registerModelInfo(CLI::App& app) {
  auto model = std::make_shared<std::string>(defaultScenePath());
  CLI::App* cmd = app.add_subcommand("model-info", "Print DoFs, actuators, sensors, masses, limits and cameras of a model");
  cmd->add_option("MODEL", *model, "MJCF file (default: the painting cell)");
  cmd->callback([model] {
    try {
      MjModelPtr m = loadMjModel(*model);
      printModelInfo(m.get(), std::cout);
      setExitCode(kExitOk);
    } catch (const std::exception& e) {
      std::cerr << "mocaman model-info: " << e.what() << "\n";
      setExitCode(kExitBadInput);
    }
  });
}

}  // namespace mocaman
