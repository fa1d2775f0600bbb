// Exports a run directory (trajectory.csv, events.csv) as MCAP with JSON-schema channels, one
// message per logged row (and per event), stamped with the run's simulated time:
//   /robot/state      base pose, arm joints, tcp pose and velocity
//   /robot/setpoint   the admittance reference x_d
//   /human/wrench     the worker's wrench on the handle
//   /sensor/ft        the raw F/T reading (sensor frame)
//   /robot/command    arm torques and the base twist command
//   /robot/modes      admittance, behaviour, priority, gripper, grasp, faults, buttons
//   /worker/state     the worker's joint angles and intended hand position
//   /worker/state     the worker's joint angles and intended hand position
//   /events           events.csv, one message per line
#pragma once
#include <string>

namespace mocaman {

// Throws std::runtime_error naming the file for a missing or malformed run; writes atomically.
void exportRunMcap(const std::string& run_dir, const std::string& out_path);

}  // namespace mocaman
