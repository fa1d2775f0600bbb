// Admittance: Lambda_d xdd_d + D_d xd_d = f_m in 6-D, world frame (docs/control-law.md §4). Implicit
// (backward) Euler on the velocity, then the pose with the new velocity: translation by addition,
// orientation on SO(3) by the exponential map (R_d <- Exp(T w_d) R_d). The velocity is clamped to
// speed limits. Diagonal gains, one per axis: (3 linear, 3 angular).
#pragma once
#include "controller/eigen_types.h"

namespace mocaman {

struct AdmittanceGains {
  Vec6 inertia = Vec6::Ones();  // kg (x3), kg m^2 (x3)
  Vec6 damping = Vec6::Ones();  // N s/m (x3), N m s/rad (x3)
};

struct AdmittanceLimits {
  double max_linear_speed_mps = 0.6;
  double max_angular_speed_radps = 1.0;
};

class Admittance {
 public:
  explicit Admittance(const AdmittanceLimits& limits = {}) : limits_(limits) {}

  // x_d <- x, xd_d <- 0 (on enable: no jump of the reference).
  void reset(const Pose& x);
  // One step of length T with the wrench f (world frame, about the tcp).
  void step(const Vec6& f, const AdmittanceGains& gains, double T);
  // Hold: zero velocity, pose unchanged.
  void stop() { twist_.setZero(); }

  const Pose& pose() const { return pose_; }
  const Vec6& twist() const { return twist_; }

 private:
  AdmittanceLimits limits_;
  Pose pose_;
  Vec6 twist_ = Vec6::Zero();
};

}  // namespace mocaman
