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

inline Vec3 worldToBody(const Vec3& world, double yaw_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return Vec3(c * world(0) + s * world(1), -s * world(0) + c * world(1), world(2));
}

}  // namespace mocaman
