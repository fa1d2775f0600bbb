// Gait: the worker's legs and trunk as a kinematic gait model of its own body and speed
// (gait_scaling.h). Each stride takes two steps of Grieve's length for the worker's leg at the
// trunk's speed; its duration varies from stride to stride by the subject's stride-time CV, drawn
// per trial from its seed. Over the stride the knee follows the normative knee-flexion curve
// (gait_normative.h) with its stance and range excursions scaled to the speed (slower: less
// flexed), the left leg half a stride after the right, and the centre of mass sways vertically
// twice a stride (highest in mid single support) and sideways once (over the stance foot) by the
// excursions measured at that speed, while it walks somewhere (a walk step; not while it
// side-steps along the wall painting); the worker carries the sway at its trunk, so the shoulder,
// the arm and the hand carry it to whatever they hold. Standing still (trunk speed below 5 cm/s)
// the stride stops, the knees settle at the heel-strike angle and the sway fades (0.3 s): the
// knee does not oscillate while the worker stands painting. Kinematic only: the legs carry no load.
#pragma once
#include <cstdint>
#include <random>
#include <string>

#include "sim/human/gait_scaling.h"
#include "sim/human/gait_stats.h"
#include "sim/human/lag_gain.h"

namespace mocaman {

struct GaitConfig {
  double leg_length_m = legLength_m(1.75);
  double stride_time_cv = 0.0;               // 0: every stride lasts the model's stride time
  uint64_t seed = 1;                         // the trial's: which strides run long or short
  double lateral_sway_scale = 1.0;           // tests only (Subject::lateral_sway_scale)
  double standing_speed_mps = 0.05;          // below: standing (shuffling does not stride)
  double onset_s = 0.3;                      // how fast walking starts and stops
  double max_cadence_steps_per_min = 140.0;  // beyond: running, outside the model
};

// The seed of one person's strides in one trial: the trial's seed mixed with the subject's name
// (FNV-1a), so that two subjects run with the same trial seed do not share their stride-to-stride
// fluctuations, while one subject's trial repeats exactly.
uint64_t gaitSeed(uint64_t trial_seed, const std::string& subject_name);

class Gait {
 public:
  explicit Gait(const GaitConfig& cfg = {});
  // Each tick, with the trunk's horizontal speed; `walk_step`: the worker is walking somewhere
  // (a walk step), not side-stepping along its work. Only a walk step's strides are counted in the
  // summary, and only a walk step sways the trunk: the excursions are forward walking's, and no
  // source gives a side-stepping painter's (its knees still stride).
  void update(double dt, double speed_mps, bool walk_step = true);
  double kneeRight_rad() const { return knee_r_; }
  double kneeLeft_rad() const { return knee_l_; }
  double strideFraction() const { return stride_; }  // 0..1, right heel strike at 0
  double walking() const { return walking_; }        // 0 standing .. 1 walking
  // The centre of mass's offset from its mean path: sideways (+: to the left of the heading) and up.
  double lateral_m() const { return lateral_m_; }
  double vertical_m() const { return vertical_m_; }
  const GaitSummary& summary() const { return summary_; }
  const GaitConfig& config() const { return cfg_; }

 private:
  void drawStride();
  GaitConfig cfg_;
  LagGain onset_;
  std::mt19937_64 rng_;
  double stride_ = 0.0, walking_ = 0.0, swaying_ = 0.0, speed_lp_ = 0.0;
  double stride_factor_ = 1.0;  // this stride's duration over the model's
  double knee_r_ = 0.0, knee_l_ = 0.0, lateral_m_ = 0.0, vertical_m_ = 0.0;
  // The stride under way: its time and path, and whether it all walked.
  double cur_time_s_ = 0.0, cur_dist_m_ = 0.0;
  bool cur_valid_ = true;
  GaitSummary summary_;
};

}  // namespace mocaman
