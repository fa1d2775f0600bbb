// The gain 1 - exp(-dt / tau) of a first-order lag discretised exactly, kept for the last dt: the
// loops run at a fixed step, so the exponential is taken once, not every tick.
#pragma once
#include <cmath>

namespace mocaman {

class LagGain {
 public:
  explicit LagGain(double tau_s) : tau_s_(tau_s) {}
  double operator()(double dt) {
    if (dt != dt_) dt_ = dt, gain_ = 1.0 - std::exp(-dt / tau_s_);
    return gain_;
  }

 private:
  double tau_s_, dt_ = -1.0, gain_ = 0.0;
};

}  // namespace mocaman
