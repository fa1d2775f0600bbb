// Force pacing: the worker's plan is indexed by progress, not by time, and the progress rate is
// set by the guiding force it feels at the hand (docs/modelling.md derives the law). At or below
// the comfort force it keeps its preferred pace; beyond, the pace falls linearly and stops at the
// most it will drag (it waits for the robot). The felt force is the hand's force low-passed over
// the subject's reaction time (the time it takes to act on what the hand feels). While it paints,
// the miss it sees (the paint off the mark) slows it the same way (MissTolerance).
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

// A tolerance the worker keeps while it moves (the spray on the mark): within `ok` no cost, at
// `max` the worker waits (speed falls with the tolerance left: Drury 1971's path-following law).
struct MissTolerance {
  double ok_m = 0.0, max_m = 0.0;  // max_m <= ok_m: no such tolerance
};

// With a seen miss e besides the felt force, the cost gains r (e - e_ok)_+ / (e_max - e_ok): the
// minimiser is r = clamp(1 - (F - F_c)_+ / (F_max - F_c) - (e - e_ok)_+ / (e_max - e_ok), 0, 1).
inline double paceRatio(double felt_N, double comfort_N, double max_N, double miss_m, const MissTolerance& tol) {
  double r = 1.0 - std::max(0.0, felt_N - comfort_N) / (max_N - comfort_N);
  if (tol.max_m > tol.ok_m) r -= std::max(0.0, miss_m - tol.ok_m) / (tol.max_m - tol.ok_m);
  return std::clamp(r, 0.0, 1.0);
}

class ForcePacer {
 public:
  ForcePacer(double comfort_N, double max_N, double felt_lag_s)
      : comfort_N_(comfort_N), max_N_(max_N), lag_(std::max(felt_lag_s, 1e-3)) {}
  // One tick with the force the hand put on the handle last tick and the miss it sees (already
  // as late as its eyes are); returns the pace ratio.
  double update(double dt, double force_N, double miss_m = 0.0, const MissTolerance& tol = {}) {
    felt_N_ += lag_(dt) * (force_N - felt_N_);
    pace_ = paceRatio(felt_N_, comfort_N_, max_N_, miss_m, tol);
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
