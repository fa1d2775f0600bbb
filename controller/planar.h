// Planar base frames: the omnidirectional base reports and takes body-frame twists
// (vx_mps, vy_mps, wz_radps); the whole-body model uses world-frame rates (xdot, ydot, yawdot).
#pragma once
#include <cmath>

#include "controller/eigen_types.h"

namespace mocaman {

inline Vec3 bodyToWorld(const Vec3& body, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return Vec3(c * body(0) - s * body(1), s * body(0) + c * body(1), body(2));
}

// A yaw error in [-pi, pi]. IEEE remainder by 2 pi leaves an angle already in range unchanged, bit
// for bit (its quotient rounds to 0, ties to even), so that common case skips the library call.
inline double wrapToPi(double angle_rad) {
  return std::abs(angle_rad) <= M_PI ? angle_rad : std::remainder(angle_rad, 2.0 * M_PI);
}

inline Vec3 worldToBody(const Vec3& world, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return Vec3(c * world(0) + s * world(1), -s * world(0) + c * world(1), world(2));
}

}  // namespace mocaman
