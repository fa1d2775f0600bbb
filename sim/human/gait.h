// Gait: the worker's legs as a kinematic gait model. Cadence follows walking speed by the walk
// ratio (step length over cadence, roughly constant over walking speeds: Sekiya and Nagasaki
// 1998; ~0.006 m/(steps/min)); the knee follows a normative knee-flexion curve over the stride
// (gait_normative.h), the left leg half a stride after the right. Standing still (trunk speed
// below 5 cm/s, smoothed) the stride stops advancing and both knees settle at the heel-strike
// angle: the knee does not oscillate while the worker stands painting. Kinematic only: the legs
// carry no load in the physics.
#pragma once
#include "sim/human/lag_gain.h"

namespace mocaman {

struct GaitConfig {
  double walk_ratio_m_per_steps_per_min = 0.006;  // step length [m] / cadence [steps/min]
  double standing_speed_mps = 0.05;               // below: standing (shuffling does not stride)
  double onset_s = 0.3;                           // how fast walking starts and stops
  double max_cadence_steps_per_min = 140.0;       // beyond: running, outside the model
};

// Cadence [steps/min] at a walking speed, from v = step length x cadence / 60 with a constant walk
// ratio: C = sqrt(60 v / walk_ratio).
double cadenceAt(double speed_mps, const GaitConfig& cfg = {});

class Gait {
 public:
  explicit Gait(const GaitConfig& cfg = {}) : cfg_(cfg), onset_(cfg.onset_s) {}
  // Each tick, with the trunk's horizontal speed.
  void update(double dt, double speed_mps);
  double kneeRight_rad() const { return knee_r_; }
  double kneeLeft_rad() const { return knee_l_; }
  double strideFraction() const { return stride_; }  // 0..1, right heel strike at 0
  double walking() const { return walking_; }        // 0 standing .. 1 walking

 private:
  GaitConfig cfg_;
  LagGain onset_;
  double stride_ = 0.0, walking_ = 0.0;
  double knee_r_, knee_l_;
  bool init_ = false;
};

}  // namespace mocaman
