// `mocaman model-info`: a human-readable summary of an MJCF model.
#pragma once
#include <mujoco/mujoco.h>

#include <ostream>

namespace mocaman {

// DoFs, joints with limits, actuators with control ranges, sensors, masses per body and in
// total, and cameras.
void printModelInfo(const mjModel* m, std::ostream& out);

}  // namespace mocaman
