#include "controller/admittance.h"

#include "controller/so3.h"

namespace mocaman {
void Admittance::reset(const Pose& x) {
  pose_ = x;
  pose_.q.normalize();
  twist_.setZero();
}

void Admittance::step(const Vec6& f, const AdmittanceGains& g, double T) {
  // Backward Euler: (Lambda + T D) v_k = Lambda v_{k-1} + T f_k, per axis.
  twist_ = (g.inertia.cwiseProduct(twist_) + T * f).cwiseQuotient(g.inertia + T * g.damping);
  clampNorm(twist_.head<3>(), limits_.max_linear_speed_mps);
  clampNorm(twist_.tail<3>(), limits_.max_angular_speed_radps);
  pose_.p += T * twist_.head<3>();
  pose_.q = (quatExp(T * twist_.tail<3>()) * pose_.q).normalized();
}

}  // namespace mocaman
