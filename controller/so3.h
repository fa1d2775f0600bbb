// Rotation helpers on unit quaternions: the log map used for orientation errors (docs/control-law.md §2)
// and the exponential map used to integrate angular velocity (docs/control-law.md §4).
#pragma once
#include <cmath>

#include "controller/eigen_types.h"

namespace mocaman {

// R <- R Rot_k for a turn about the coordinate axis k (0 x, 1 y, 2 z) of cosine c and sine s:
// columns k+1 and k+2 (cyclic) turn into each other and column k stays (12 flops instead of a
// 3x3 product; the same sums as the product, less its terms with an exact zero).
inline void turnColumns(Mat3& R, int k, double c, double s) {
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const Vec3 ca = R.col(a), cb = R.col(b);
  R.col(a) = c * ca + s * cb;
  R.col(b) = c * cb - s * ca;
}

// R <- R Rot_k(angle) for the coordinate axis k taken with `sign`.
inline void turnAboutLocalAxis(Mat3& R, int k, double sign, double angle) {
  turnColumns(R, k, std::cos(angle), sign * std::sin(angle));
}

// Rotation vector (axis * angle, angle in [0, pi]) of a unit quaternion.
inline Vec3 quatLog(Eigen::Quaterniond q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // shortest path
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();  // small angle: theta ~ 2 s
  const double theta = 2.0 * std::atan2(s, q.w());
  return q.vec() * (theta / s);
}

// Unit quaternion of the rotation vector phi.
inline Eigen::Quaterniond quatExp(const Vec3& phi) {
  const double theta = phi.norm();
  if (theta < 1e-9) {
    Eigen::Quaterniond q(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z());
    return q.normalized();
  }
  const Vec3 v = std::sin(0.5 * theta) / theta * phi;
  return Eigen::Quaterniond(std::cos(0.5 * theta), v.x(), v.y(), v.z());
}

// World-frame orientation error of `q` relative to `q_d`: log(q * q_d^-1), i.e. the rotation that
// takes the desired orientation to the actual one, expressed in the world frame.
inline Vec3 orientationError(const Eigen::Quaterniond& q, const Eigen::Quaterniond& q_d) {
  return quatLog(q * q_d.conjugate());
}

// Scales v down to norm max_norm when longer (direction kept).
template <class V>
inline void clampNorm(V&& v, double max_norm) {
  const double n = v.norm();
  if (n > max_norm) v *= max_norm / n;
}

// 3-D force/moment deadband without a step at the threshold: f (1 - delta/|f|)_+ .
inline Vec3 normDeadband(const Vec3& f, double delta) {
  const double n = f.norm();
  if (n <= delta) return Vec3::Zero();
  return f * (1.0 - delta / n);
}

}  // namespace mocaman
