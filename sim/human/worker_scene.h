// A task's scene with the worker's arm added: the scene file's text with its includes made
// absolute, the worker's bodies appended to the world, and the keyframes' qpos extended by the
// arm's joints (at zero: the run poses the arm at its first tick). Written content-addressed into
// the system's temporary directory (identical subjects and scenes share one file) and returned.
#pragma once
#include <string>

#include "controller/eigen_types.h"
#include "sim/human/subject.h"

namespace mocaman {

// payload_kg > 0: a mass held at the grip (the tool the worker carries alone, world.h).
std::string sceneWithWorker(const std::string& scene_path, const Subject& subject, double payload_kg = 0.0);

// The shoulder's height above the floor as a fraction of body height (Winter 2009, Fig. 4.1).
constexpr double kShoulderHeightFraction = 0.818;

}  // namespace mocaman
