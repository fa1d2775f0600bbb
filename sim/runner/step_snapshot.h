// StepSnapshot: what observers (the video renderer, the benchmark's recorder) see after each
// physics step, filled by the runner as MuJoCo's `simulate` copies its state before rendering.
// Pointers are valid for the duration of the observer call only.
#pragma once
#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "controller/types.h"
#include "sim/human/mannequin.h"
#include "sim/tasks/task.h"

namespace mocaman {

struct StepSnapshot {
  double time_s = 0.0;
  const mjModel* model = nullptr;
  const mjData* data = nullptr;
  // The robot's modes (the overlay) and its grasp.
  bool admittance_on = false;
  int behaviour = 1;
  Priority priority = Priority::kManipulation;
  bool gripper_closed = false, holding_tool = false;
  // The worker.
  Vec3 human_force_N = Vec3::Zero();
  Vec3 grip_p = Vec3::Zero();  // where the hand holds the handle
  std::array<bool, 4> pins{};
  bool tool_on = false;
  const MannequinPose* body = nullptr;
  // The task's surface marks so far and their surface's normal.
  const std::vector<SurfaceSpot>* spots = nullptr;
  Vec3 spot_normal = Vec3::UnitZ();
};

struct RunObserver {
  virtual ~RunObserver() = default;
  virtual void onStep(const StepSnapshot& snapshot) = 0;
};

}  // namespace mocaman
