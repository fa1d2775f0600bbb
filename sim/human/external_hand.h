// ExternalHandInput: what a worker outside the simulator (a Python model, a viewer's mouse and
// keys) puts on the handle each tick in place of the scripted human (`human.kind: external`).
// It is held between updates: a caller may set it every 1 ms tick or at a lower rate of its own.
#pragma once
#include <array>

#include "controller/eigen_types.h"

namespace mocaman {

struct ExternalHandInput {
  Vec3 force_N = Vec3::Zero();    // on the handle at its grip point, world frame
  Vec3 moment_Nm = Vec3::Zero();  // about the grip point, world frame
  std::array<bool, 4> pins{};     // the board's 4 buttons, true = pressed
  bool spray_on = false;          // the worker's trigger of the task's tool (the painting nozzle)
};

}  // namespace mocaman
