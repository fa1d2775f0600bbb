// Weighted whole-body Cartesian impedance (docs/control-law.md §2, the dimensionally consistent form):
//   Lambda   = (J M^-1 J^T)^-1,   W = H^T M^-1 H,   Lambda_W = (J M^-1 W^-1 M^-1 J^T)^-1
//   tau      = W^-1 M^-1 J^T Lambda_W Lambda^-1 F + (I - W^-1 M^-1 J^T Lambda_W J M^-1) tau_0
// With M = blockdiag(M_adm, M_arm) and H diagonal (the paper: diag(eta_B I_3, eta_A I_7); here the
// base yaw may carry its own weight, H = diag(eta_B, eta_B, eta_Byaw, eta_A I_7)) this is
//   tau = H^-2 J^T Lambda_W Lambda^-1 F + (I - H^-2 J^T Lambda_W J M^-1) tau_0,
//   Lambda_W = (J H^-2 M^-1 J^T)^-1,
// which is what is computed (no 10x10 inverse; Lambda^-1 = J M^-1 J^T needs no inverse either).
// F = -D_imp xd - K (x - x_d) with the log-map orientation error, or with velocity feed-forward
// F = -D_imp (xd - xd_d) - K (x - x_d).
#pragma once
#include "controller/eigen_types.h"

namespace mocaman {

struct ImpedanceGains {
  // Stiff enough to carry the 1.5 kg sprayer with ~1.5 cm of sag; damping ~0.7 of critical on
  // the Panda's ~3 kg apparent end-effector mass.
  Vec6 stiffness = (Vec6() << 1000, 1000, 1000, 100, 100, 100).finished();  // N/m (x3), Nm/rad (x3), world
  Vec6 damping = (Vec6() << 80, 80, 80, 6, 6, 6).finished();                // N s/m (x3), N m s/rad (x3)
  // Damping on the tracking error (xd - xd_d) instead of on the absolute velocity (the paper's
  // form): the admittance reference moves, and damping its motion adds the phase lag that lets a
  // stiff hand close an oscillation through the admittance (docs/stability.md, "The
  // default law"). false is the paper's law (scenarios/gains/paper.yaml).
  bool velocity_feedforward = true;
};

// Cartesian impedance wrench (world frame, about the tcp).
Vec6 cartesianImpedanceWrench(const Pose& x, const Vec6& xd, const Pose& x_d, const Vec6& xd_d,
                              const ImpedanceGains& gains);

// Inverse of blockdiag(diag(base_inertia), M_arm).
Mat10 wholeBodyInverseInertia(const Vec3& base_inertia, const Mat7& arm_mass);

struct WholeBodyTorques {
  Vec10 task = Vec10::Zero();  // the F part
  Vec10 null = Vec10::Zero();  // the projected tau_0 part
  Vec10 total() const { return task + null; }
};

// The diagonal of H: base x, y, yaw and the seven arm joints. Every weight > 0.
struct WholeBodyWeights {
  Vec3 base = Vec3::Ones();  // eta for base x, y, yaw
  double arm = 1.0;          // eta for every arm joint
  // The paper's H: one weight for the whole base.
  static WholeBodyWeights paper(double eta_base, double eta_arm) { return {Vec3::Constant(eta_base), eta_arm}; }
};

// The weighted law, reference form on the full M^-1.
WholeBodyTorques weightedWholeBodyTorques(const Mat6x10& J, const Mat10& Minv, const WholeBodyWeights& eta,
                                          const Vec6& F, const Vec10& tau0);

// The same law exploiting M = blockdiag(diag(base_inertia), M_arm): one 7x7 Cholesky solve and
// 6x6 products instead of 10x10 ones (what the 1 kHz loop runs; tests prove it equals the above).
// It takes the base's inverse inertia, so that a parked base is a base of infinite inertia (0):
// then the arm alone renders F, tau_arm = J_a^T F + (its null space).
WholeBodyTorques weightedWholeBodyTorques(const Mat6x10& J, const Vec3& base_inverse_inertia, const Mat7& arm_mass,
                                          const WholeBodyWeights& eta, const Vec6& F, const Vec10& tau0);

// The weighted null-space projector N_W = I - H^-2 J^T Lambda_W J M^-1 (for tests and analysis).
Mat10 weightedNullProjector(const Mat6x10& J, const Mat10& Minv, const WholeBodyWeights& eta);

}  // namespace mocaman
