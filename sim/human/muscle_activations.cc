#include "sim/human/muscle_activations.h"

#include <algorithm>
#include <cmath>

namespace mocaman {
namespace {
// Weights per Nm^2 and per (Nm/rad)^2 against activations squared: a muscle makes tens of Nm and
// hundreds of Nm/rad at full activation, so either equality is held to far below 1 % while the
// Hessian's condition stays near 1e9 (well inside double precision).
constexpr double kTorqueWeight = 1e6, kStiffnessWeight = 1e2;
}  // namespace

MuscleTiming& muscleTiming() {
  thread_local MuscleTiming t;
  return t;
}

MuscleCapacity muscleCapacity(const mjModel* m, const mjData* d, const std::array<int, kArmMuscles>& actuators,
                              const int dofs[4]) {
  MuscleCapacity c;
  for (int i = 0; i < kArmMuscles; ++i) {
    const int a = actuators[static_cast<size_t>(i)];
    const mjtNum* lr = m->actuator_lengthrange + 2 * a;
    const mjtNum* gp = m->actuator_gainprm + mjNGAIN * a;
    const mjtNum len = d->actuator_length[a], vel = d->actuator_velocity[a];
    // Force = gain * activation + bias, both negative for a pull (MuJoCo's convention).
    const double gain = mju_muscleGain(len, vel, lr, m->actuator_acc0[a], gp);
    const double bias = mju_muscleBias(len, lr, m->actuator_acc0[a], m->actuator_biasprm + mjNBIAS * a);
    const double optimal_m = (lr[1] - lr[0]) / std::max(1e-9, gp[1] - gp[0]);  // MuJoCo's L0
    for (int j = 0; j < 4; ++j) {
      const double moment = d->actuator_moment[a * m->nv + dofs[j]];
      c.torque_Nm(j, i) = moment * gain;
      c.passive_Nm(j) += moment * bias;
      c.stiffness_Nm_per_rad(j, i) = kShortRangeStiffnessGamma * (-gain) / optimal_m * moment * moment;
    }
  }
  return c;
}

LowRankQp<kArmMuscles, 8> activationQp(const MuscleCapacity& c, const Vec4& tau, const Vec4& stiffness) {
  // Weighted torque rows, then one-sided stiffness rows (a joint asking none: its row stays zero and
  // counts for nothing).
  LowRankQp<kArmMuscles, 8> p;
  const double wt = std::sqrt(kTorqueWeight), wk = std::sqrt(kStiffnessWeight);
  p.A.topRows<4>() = wt * c.torque_Nm;
  p.b.head<4>() = wt * (tau - c.passive_Nm);
  for (int j = 0; j < 4; ++j) {
    p.one_sided[static_cast<size_t>(4 + j)] = true;
    if (stiffness(j) <= 0.0) continue;
    p.A.row(4 + j) = wk * c.stiffness_Nm_per_rad.row(j);
    p.b(4 + j) = wk * stiffness(j);
  }
  return p;
}

namespace {

ActivationSolution solveOnce(const MuscleCapacity& c, const Vec4& tau, const Vec4& stiffness,
                             const ActivationSolution& warm) {
  constexpr int n = kArmMuscles;
  const LowRankQp<n, 8> p = activationQp(c, tau, stiffness);
  Eigen::Matrix<double, n, 1> x;
  // A warm start is only a guess: one poisoned by a non-finite tick (a torque asked of NaN) would
  // otherwise be carried into every tick after it, so such a start begins cold instead.
  Eigen::Matrix<double, 8, 1> mu = warm.row_residuals;
  if (!mu.allFinite()) mu.setZero();
  const LowRankQpResult lr = solveLowRankQp(p, mu, x);
  QpResult q{lr.iterations, lr.converged};
  if (!lr.converged) {  // the 25-variable box QP from last tick's activations
    QpMatrix H;
    QpVector g, lo, hi;
    asBoxQp(p, H, g, lo, hi);
    QpVector y = QpVector::Zero(g.size());
    for (int i = 0; i < n; ++i)
      y(i) = std::isfinite(warm.a[static_cast<size_t>(i)]) ? warm.a[static_cast<size_t>(i)] : 0.0;
    q = solveBoxQp(H, g, lo, hi, y);
    x = y.head(n).cwiseMax(0.0).cwiseMin(1.0);
    mu = p.A * x - p.b;
    mu.tail<4>() = mu.tail<4>().cwiseMin(0.0);
  }
  ActivationSolution out;
  Eigen::Matrix<double, n, 1> a;
  for (int i = 0; i < n; ++i) a(i) = out.a[static_cast<size_t>(i)] = std::clamp(x(i), 0.0, 1.0);
  out.torque_Nm = c.torque_Nm * a + c.passive_Nm;
  out.stiffness_Nm_per_rad = c.stiffness_Nm_per_rad * a;
  out.torque_shortfall_Nm = (tau - out.torque_Nm).norm();
  out.stiffness_shortfall_Nm_per_rad = (stiffness - out.stiffness_Nm_per_rad).cwiseMax(0.0).norm();
  out.row_residuals = mu;
  out.iterations = q.iterations;
  out.converged = q.converged;
  out.torque_made = out.torque_shortfall_Nm <= kMuscleShortfallTolerance * tau.norm() + 1e-3;
  return out;
}

}  // namespace

ActivationSolution solveActivations(const MuscleCapacity& c, const Vec4& tau, const Vec4& stiffness,
                                    const ActivationSolution& warm) {
  ActivationSolution full = solveOnce(c, tau, stiffness, warm);
  if (full.torque_made || stiffness.maxCoeff() <= 0.0) return full;
  // The torque first: the stiffness it cannot afford is given up, at the largest fraction of the
  // asked stiffness (to 1/16) at which the muscles still make the torque.
  ActivationSolution made = solveOnce(c, tau, Vec4::Zero(), full);
  made.stiffness_fraction = 0.0;
  made.stiffness_shortfall_Nm_per_rad = (stiffness - made.stiffness_Nm_per_rad).cwiseMax(0.0).norm();
  if (!made.torque_made) return made;  // beyond the muscles' strength: the shortfall is the torque's
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double f = 0.5 * (lo + hi);
    ActivationSolution s = solveOnce(c, tau, f * stiffness, made);
    if (!s.torque_made) {
      hi = f;
      continue;
    }
    lo = f;
    made = s;
    made.stiffness_fraction = f;
  }
  made.stiffness_shortfall_Nm_per_rad = (stiffness - made.stiffness_Nm_per_rad).cwiseMax(0.0).norm();
  return made;
}

}  // namespace mocaman
