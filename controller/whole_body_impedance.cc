#include "controller/whole_body_impedance.h"

#include <Eigen/Cholesky>

#include "controller/small_cholesky.h"
#include "controller/so3.h"

namespace mocaman {
namespace {

Vec10 inverseSquaredWeights(const WholeBodyWeights& eta) {
  Vec10 h2inv;
  h2inv.head<kBaseDof>() = eta.base.cwiseProduct(eta.base).cwiseInverse();
  h2inv.tail<kArmDof>().setConstant(1.0 / (eta.arm * eta.arm));
  return h2inv;
}

// A = H^-2 J^T Lambda_W (N x 6) and J M^-1.
void weightedTaskMap(const Mat6x10& J, const Mat10& Minv, const WholeBodyWeights& eta, Mat10x6& Aw, Mat6x10& JMinv) {
  JMinv.noalias() = J * Minv;
  const Mat10x6 A = inverseSquaredWeights(eta).asDiagonal() * J.transpose();
  const Mat6 lambda_w_inv = JMinv * A;  // J M^-1 H^-2 J^T, SPD
  Aw.noalias() = A * lambda_w_inv.ldlt().solve(Mat6::Identity());
}

}  // namespace

Vec6 cartesianImpedanceWrench(const Pose& x, const Vec6& xd, const Pose& x_d, const Vec6& xd_d,
                              const ImpedanceGains& g) {
  Vec6 e;
  e.head<3>() = x.p - x_d.p;
  e.tail<3>() = orientationError(x.q, x_d.q);
  const Vec6 v_err = g.velocity_feedforward ? Vec6(xd - xd_d) : xd;
  return -g.damping.cwiseProduct(v_err) - g.stiffness.cwiseProduct(e);
}

Mat10 wholeBodyInverseInertia(const Vec3& base_inertia, const Mat7& arm_mass) {
  Mat10 Minv = Mat10::Zero();
  Minv.topLeftCorner<kBaseDof, kBaseDof>() = base_inertia.cwiseInverse().asDiagonal();
  Minv.bottomRightCorner<kArmDof, kArmDof>() = arm_mass.llt().solve(Mat7::Identity());
  return Minv;
}

WholeBodyTorques weightedWholeBodyTorques(const Mat6x10& J, const Mat10& Minv, const WholeBodyWeights& eta,
                                          const Vec6& F, const Vec10& tau0) {
  Mat10x6 Aw;
  Mat6x10 JMinv;
  weightedTaskMap(J, Minv, eta, Aw, JMinv);
  const Mat6 lambda_inv = JMinv * J.transpose();
  WholeBodyTorques out;
  out.task.noalias() = Aw * (lambda_inv * F);
  out.null = tau0 - Aw * (JMinv * tau0);
  return out;
}

WholeBodyTorques weightedWholeBodyTorques(const Mat6x10& J, const Vec3& base_inverse_inertia, const Mat7& arm_mass,
                                          const WholeBodyWeights& eta, const Vec6& F, const Vec10& tau0) {
  const auto Jb = J.leftCols<kBaseDof>();
  const auto Ja = J.rightCols<kArmDof>();
  // M_a = L L^T and Y = L^-1 J_a^T: then J_a M_a^-1 J_a^T = Y^T Y and J_a M_a^-1 tau_a = Y^T L^-1 tau_a,
  // so M_a^-1 itself is never formed.
  const SmallCholesky<kArmDof> L(arm_mass);
  Eigen::Matrix<double, kArmDof, 6> Y = Ja.transpose();
  L.forwardInPlace(Y);
  Eigen::Matrix<double, kArmDof, 1> z = tau0.tail<kArmDof>();
  L.forwardInPlace(z);
  const Eigen::Matrix<double, 6, kBaseDof> JbMb = Jb * base_inverse_inertia.asDiagonal();
  const Vec10 h2inv = inverseSquaredWeights(eta);
  const Vec3 wb = h2inv.head<kBaseDof>();
  const double wa = h2inv(kBaseDof);
  const Eigen::Matrix<double, 6, kBaseDof> JbMbW = JbMb * wb.asDiagonal();
  // Lambda_W^-1 = J M^-1 H^-2 J^T, SPD: its lower triangle only.
  Mat6 lambda_w_inv;
  for (int j = 0; j < 6; ++j)
    for (int i = j; i < 6; ++i) lambda_w_inv(i, j) = wa * Y.col(i).dot(Y.col(j)) + JbMbW.row(i).dot(Jb.row(j));
  // Aw v = H^-2 J^T (Lambda_W v): never form Aw, solve for the two 6-vectors it acts on instead
  // (one 6x6 Cholesky, two right-hand sides): Lambda^-1 F = J M^-1 J^T F and J M^-1 tau0.
  Eigen::Matrix<double, 6, 2> rhs;
  rhs.col(0).noalias() = JbMb * (Jb.transpose() * F);
  rhs.col(0).noalias() += Y.transpose() * (Y * F);
  rhs.col(1).noalias() = JbMb * tau0.head<kBaseDof>();
  rhs.col(1).noalias() += Y.transpose() * z;
  const SmallCholesky<6> Lw(lambda_w_inv);
  const Eigen::Matrix<double, 6, 2> y =
      Lw.ok() ? Lw.solve(rhs)
              : Eigen::Matrix<double, 6, 2>(lambda_w_inv.selfadjointView<Eigen::Lower>().ldlt().solve(rhs));
  Mat6x10 A_t;  // J H^-2
  A_t.leftCols<kBaseDof>() = Jb * wb.asDiagonal();
  A_t.rightCols<kArmDof>() = wa * Ja;
  WholeBodyTorques out;
  out.task.noalias() = A_t.transpose() * y.col(0);
  out.null.noalias() = -A_t.transpose() * y.col(1);
  out.null += tau0;
  return out;
}

Mat10 weightedNullProjector(const Mat6x10& J, const Mat10& Minv, const WholeBodyWeights& eta) {
  Mat10x6 Aw;
  Mat6x10 JMinv;
  weightedTaskMap(J, Minv, eta, Aw, JMinv);
  return Mat10::Identity() - Aw * JMinv;
}

}  // namespace mocaman
