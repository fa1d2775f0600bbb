// The coupled-instability detector: the RMS of the hand force in the band where the worker -
// admittance - impedance - arm loop oscillates (0.5-5 Hz; measured modes 1.3-1.8 Hz, docs/stability.md),
// averaged over a sliding window, and its maximum over the run. The band excludes the worker's
// intended motion (passes of several seconds, below 0.5 Hz) and sensor noise and contact chatter
// (above 5 Hz), which the old high-pass oscillation index mixed up with the mode.
#pragma once
#include <cmath>

#include "controller/eigen_types.h"

namespace mocaman {

// A second-order Butterworth section (bilinear transform, prewarped; the audio-EQ cookbook's
// forms): low-pass or high-pass at cutoff_hz.
class Biquad {
 public:
  Biquad() = default;
  Biquad(double dt, double cutoff_hz, bool high_pass) {
    const double w = 2.0 * M_PI * cutoff_hz * dt, c = std::cos(w), alpha = std::sin(w) / std::sqrt(2.0);
    const double a0 = 1.0 + alpha;
    const double k = high_pass ? (1.0 + c) / 2.0 : (1.0 - c) / 2.0;
    b0_ = k / a0, b1_ = (high_pass ? -2.0 : 2.0) * k / a0, b2_ = k / a0;
    a1_ = -2.0 * c / a0, a2_ = (1.0 - alpha) / a0;
  }
  double step(double x) {
    double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
    // A decaying output would sink into subnormal numbers, whose arithmetic is ~100 times slower;
    // below 1e-200 it is zero for every purpose of a force filter.
    if (std::abs(y) < 1e-200) y = 0.0;
    x2_ = x1_, x1_ = x, y2_ = y1_, y1_ = y;
    return y;
  }

 private:
  double b0_ = 1, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0, x1_ = 0, x2_ = 0, y1_ = 0, y2_ = 0;
};

class BandForceRms {
 public:
  BandForceRms(double dt, double lo_hz = 0.5, double hi_hz = 5.0, double window_s = 1.0, double settle_s = 2.0)
      : dt_(dt), alpha_(1.0 - std::exp(-dt / window_s)), settle_s_(settle_s) {
    for (int i = 0; i < 3; ++i) hp_[i] = Biquad(dt, lo_hz, true), lp_[i] = Biquad(dt, hi_hz, false);
  }
  void add(const Vec3& f) {
    double sq = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double y = lp_[i].step(hp_[i].step(f(i)));
      sq += y * y;
    }
    ms_ += alpha_ * (sq - ms_);
    t_ += dt_;
    if (t_ >= settle_s_) max_ = std::max(max_, std::sqrt(ms_));  // the filters' start-up transient excluded
  }
  double rms() const { return std::sqrt(ms_); }  // now, over the window [N]
  double max() const { return max_; }            // over the run after settling [N]

 private:
  Biquad hp_[3], lp_[3];
  double dt_, alpha_, settle_s_, ms_ = 0.0, t_ = 0.0, max_ = 0.0;
};

}  // namespace mocaman
