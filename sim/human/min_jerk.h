// Minimum-jerk interpolation: s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, the smooth point-to-point
// profile of human reaching (Flash & Hogan 1985).
#pragma once
#include <algorithm>

namespace mocaman {

struct MinJerk {
  double s;     // progress in [0, 1]
  double sdot;  // d s / d t [1/s]
};

inline MinJerk minJerk(double t, double duration) {
  if (duration <= 0.0 || t >= duration) return {1.0, 0.0};
  if (t <= 0.0) return {0.0, 0.0};
  const double x = t / duration;
  const double x2 = x * x, x3 = x2 * x;
  return {x3 * (10.0 - 15.0 * x + 6.0 * x2), 30.0 * x2 * (1.0 - 2.0 * x + x2) / duration};
}

}  // namespace mocaman
