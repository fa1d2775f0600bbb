// Scenario checks that need the model: every name the scenario uses (trace paths, walk target
// sites, the metrics target, expect: metrics) must exist, and the model's timestep must be the
// control period. Run does them on construction; commands call checkScenario to fail with a
// one-line error before anything is written, without building a run.
#pragma once
#include "sim/scenario/scenario.h"
#include "sim/tasks/task.h"
#include "sim/world/mj_handles.h"
#include "sim/world/world.h"

namespace mocaman {

// Resolves the scenario's names against the world and task (walk targets get their positions)
// and returns the metrics target. Throws ConfigError "file:line: field '...': reason".
Vec3 resolveScenarioNames(Scenario& scenario, const World& world, const Task& task);

// Loads the model (or copies `compiled`), builds the world and task, resolves the names. Returns
// the compiled model for the run to share.
MjModelPtr checkScenario(Scenario& scenario, const mjModel* compiled = nullptr);

}  // namespace mocaman
