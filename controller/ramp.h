// Linear ramp from the value at the moment of a retarget to a new target over a fixed duration:
// parameter switches (weights H, admittance gains, payload) stay continuous (bumpless).
#pragma once
#include <algorithm>

namespace mocaman {

template <class T>
class Ramp {
 public:
  Ramp() = default;
  explicit Ramp(const T& value) : from_(value), to_(value) {}

  void retarget(const T& target, double t, double duration_s) {
    from_ = value(t);
    to_ = target;
    t0_ = t;
    duration_s_ = duration_s;
  }
  T value(double t) const {
    if (duration_s_ <= 0.0 || t >= t0_ + duration_s_) return to_;
    const double a = std::clamp((t - t0_) / duration_s_, 0.0, 1.0);
    return from_ + (to_ - from_) * a;
  }
  const T& target() const { return to_; }

 private:
  T from_{}, to_{};
  double t0_ = 0.0, duration_s_ = 0.0;
};

}  // namespace mocaman
