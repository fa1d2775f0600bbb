// The "without MOCA-MAN" condition of the paper's experiment: the same biomechanical worker alone.
// It takes the sprayer from its stand (the 1.5 kg now hangs in its right hand: a point mass at
// the grip, part of its gravity feed-forward), carries it to the wall at a self-selected walking
// speed, and paints the same paths with the same passes and speed as the robot-guided run, by
// the same motor control (IK, muscle impedance, reaction-delayed visual correction of the paint
// point, motor noise). The wrist is not modelled: the sprayer is held aimed at the wall. Physics:
// the worker's arm alone in MuJoCo (sim/human/worker_arm.h), at 1 kHz; the task's scene only
// scores the paint (its wall). Writes trajectory.csv (the worker's columns, as the guided run
// logs them), events.csv (its steps, in the guided run's format) and metrics.json.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "sim/human/subject.h"

namespace mocaman {

struct SoloTrace {
  std::string path;
  int passes = 4;
  double speed_mps = 0.1, standoff_m = 0.15, approach_speed_mps = 0.1;
};

struct SoloConfig {
  std::string scene_path;  // the task's scene: its wall, paths and the sprayer on its stand
  Subject subject;
  uint64_t seed = 1;
  // Self-selected walking speed carrying a light load: adults' comfortable speed 1.27-1.46 m/s
  // (Bohannon 1997); a 1.5 kg hand-held load is assumed not to change it.
  double walking_speed_mps = 1.3;
  std::vector<SoloTrace> traces;
  double payload_kg = 1.5;
  double feedback_gain_per_s = 2.0;  // visual correction of the paint point (as the guided worker)
  double log_rate_hz = 100.0;
};

struct SoloResult {
  std::vector<std::pair<std::string, double>> metrics;
  double sim_time_s = 0.0, wall_time_s = 0.0;
};

// Throws std::runtime_error for a scene that lacks the sprayer, wall or a path.
SoloResult runSolo(const SoloConfig& config, const std::string& out_dir);

}  // namespace mocaman
