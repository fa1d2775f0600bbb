// The cameras a picture of a run can be taken from: the model's own (by name) and "track", which
// follows the robot's base. Shared by the video renderer and the viewer.
#pragma once
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace mocaman {

// Throws std::runtime_error naming the known cameras for an unknown name.
mjvCamera sceneCamera(const mjModel* m, const std::string& name);

// "track" and the model's cameras, in the model's order after it.
std::vector<std::string> sceneCameraNames(const mjModel* m);

}  // namespace mocaman
