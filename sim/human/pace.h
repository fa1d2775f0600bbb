// Force pacing: the worker's plan is indexed by progress, not by time, and the progress rate is
// set by the guiding force it feels at the hand (docs/modelling.md derives the law). At or below
// the comfort force it keeps its preferred pace; beyond, the pace falls linearly and stops at the
// most it will drag (it waits for the robot). The felt force is the hand's force low-passed over
// the subject's reaction time (the time it takes to act on what the hand feels).
#pragma once
#include <algorithm>

#include "sim/human/lag_gain.h"

namespace mocaman {

enum class Pacing { kClock, kForce };

// The optimal progress rate (a fraction of the preferred one) at felt force F: the minimiser over
// r in [0, 1] of (1 - r)^2 / 2 + r (F - F_c)_+ / (F_max - F_c).
inline double paceRatio(double felt_N, double comfort_N, double max_N) {
  return std::clamp((max_N - felt_N) / (max_N - comfort_N), 0.0, 1.0);
}

class ForcePacer {
 public:
  ForcePacer(double comfort_N, double max_N, double felt_lag_s)
      : comfort_N_(comfort_N), max_N_(max_N), lag_(std::max(felt_lag_s, 1e-3)) {}
  // One tick with the force the hand put on the handle last tick; returns the pace ratio.
  double update(double dt, double force_N) {
    felt_N_ += lag_(dt) * (force_N - felt_N_);
    pace_ = paceRatio(felt_N_, comfort_N_, max_N_);
    return pace_;
  }
  double pace() const { return pace_; }
  double feltForce_N() const { return felt_N_; }

 private:
  double comfort_N_, max_N_;
  LagGain lag_;
  double felt_N_ = 0.0, pace_ = 1.0;
};

}  // namespace mocaman
