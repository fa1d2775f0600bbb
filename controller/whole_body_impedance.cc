#include "controller/whole_body_impedance.h"

#include <Eigen/Cholesky>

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
  // J M^-1 = [Jb Mb^-1, (Ma^-1 Ja^T)^T]
  const Eigen::Matrix<double, kArmDof, 6> X = arm_mass.llt().solve(Ja.transpose());
  Mat6x10 JMinv;
  JMinv.leftCols<kBaseDof>() = Jb * base_inverse_inertia.asDiagonal();
  JMinv.rightCols<kArmDof>() = X.transpose();
  const Vec3 wb = eta.base.cwiseProduct(eta.base).cwiseInverse();
  const double wa = 1.0 / (eta.arm * eta.arm);
  Mat6x10 A_t;  // J H^-2
  A_t.leftCols<kBaseDof>() = Jb * wb.asDiagonal();
  A_t.rightCols<kArmDof>() = wa * Ja;
  const Mat6 arm_part = Ja * X;
  const Mat6 lambda_inv = JMinv.leftCols<kBaseDof>() * Jb.transpose() + arm_part;  // J M^-1 J^T
  const Mat6 lambda_w_inv =
      JMinv.leftCols<kBaseDof>() * A_t.leftCols<kBaseDof>().transpose() + wa * arm_part;  // J M^-1 H^-2 J^T
  // Aw v = H^-2 J^T (Lambda_W v): never form Aw, solve for the two 6-vectors it acts on instead
  // (one 6x6 Cholesky, two right-hand sides).
  Eigen::Matrix<double, 6, 2> rhs;
  rhs.col(0).noalias() = lambda_inv * F;
  rhs.col(1).noalias() = JMinv * tau0;
  const Eigen::Matrix<double, 6, 2> y = lambda_w_inv.llt().solve(rhs);  // SPD: no pivoting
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
