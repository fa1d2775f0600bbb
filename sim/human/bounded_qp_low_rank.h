// The static optimisation's QP in the shape it has: activations 0 <= a <= 1 minimising
//   |a|^2 + sum_k (A_k a - b_k)^2 over two-sided rows + sum_k min(0, A_k a - b_k)^2 over one-sided ones,
// the identity plus a few rows (21 activations, 8 rows: four torques, four stiffnesses that count
// only where they fall short). It is bounded_qp.h's box QP with the one-sided rows' slacks
// minimised out in closed form (asBoxQp below writes it back in that form), solved on its R-sized
// dual side instead of its (N + slacks)-sized primal one: for the rows' weighted residual
// mu = A a - b the minimiser is a = clamp(-A^T mu, 0, 1), and mu minimises a convex piecewise
// quadratic whose Newton system is R x R, (I + A_F A_F^T) d = -grad (F: the free activations).
// Newton's method on it (semismooth: Qi and Sun 1993; for such active-set problems, Hintermueller,
// Ito and Kunisch 2002) with a line search finds the piece holding the minimiser and then lands
// on it exactly. Warm-started from the last tick's mu, one step a tick is the rule: one 8 x 8
// Cholesky instead of several of 25 x 25 for the primal active-set method.
#pragma once
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <limits>

#include "sim/human/bounded_qp.h"

namespace mocaman {

template <int N, int R>
struct LowRankQp {
  Eigen::Matrix<double, R, N> A = Eigen::Matrix<double, R, N>::Zero();
  Eigen::Matrix<double, R, 1> b = Eigen::Matrix<double, R, 1>::Zero();
  std::array<bool, R> one_sided{};  // the row counts only while A_k a < b_k
};

struct LowRankQpResult {
  int iterations = 0;
  bool converged = false;  // the sets repeated after a full Newton step: exact to rounding
};

// mu: the rows' weighted residuals, the warm start on entry (last tick's) and the solution's on
// return; a: the activations clamp(-A^T mu). On mu the problem is the dual's: minimise the convex,
// piecewise quadratic phi(mu) = |mu|^2 + 2 mu.b - sum_i h((A^T mu)_i), h(u) = min over a in [0, 1] of
// a^2 + 2 u a, subject to mu_k <= 0 on the one-sided rows; grad phi / 2 = mu + b - A a(mu), and on
// the current piece its Hessian / 2 is I + A_F A_F^T. Each iteration takes the Newton step of the
// current piece on the rows not held (a one-sided row at 0 whose step or gradient points outward
// is held: the stiffness is already made); where that step lands on another piece, it goes instead
// to the exact minimum of phi along it (phi' is piecewise linear there, so the minimum is found by
// walking its breakpoints), not beyond a one-sided row's bound.
template <int N, int R>
LowRankQpResult solveLowRankQp(const LowRankQp<N, R>& p, Eigen::Matrix<double, R, 1>& mu,
                               Eigen::Matrix<double, N, 1>& a, int max_iterations = 30) {
  using VecN = Eigen::Matrix<double, N, 1>;
  using VecR = Eigen::Matrix<double, R, 1>;
  using MatR = Eigen::Matrix<double, R, R>;
  auto isOneSided = [&](int k) { return p.one_sided[static_cast<size_t>(k)]; };
  // The activations mu implies and their free set (0 < a < 1) as a 0/1 mask.
  auto activations = [&](const VecR& m, VecN& x, VecN& free) {
    const VecN u = p.A.transpose() * m;
    for (int i = 0; i < N; ++i) {
      x(i) = u(i) >= 0.0 ? 0.0 : u(i) <= -1.0 ? 1.0 : -u(i);
      free(i) = u(i) < 0.0 && u(i) > -1.0 ? 1.0 : 0.0;
    }
  };
  for (int k = 0; k < R; ++k)
    if (isOneSided(k)) mu(k) = std::min(mu(k), 0.0);
  VecN free;
  activations(mu, a, free);
  LowRankQpResult out;
  for (out.iterations = 1; out.iterations <= max_iterations; ++out.iterations) {
    const VecR grad = mu + p.b - p.A * a;
    VecR rows;  // 1: the row moves; 0: held at mu_k = 0
    for (int k = 0; k < R; ++k) rows(k) = isOneSided(k) && mu(k) >= 0.0 && grad(k) <= 0.0 ? 0.0 : 1.0;
    VecR step;
    for (;;) {
      const Eigen::Matrix<double, R, N> Ar = rows.asDiagonal() * p.A;
      MatR M = MatR::Identity();
      M.noalias() += (Ar * free.asDiagonal()) * Ar.transpose();
      step = -Eigen::LLT<MatR>(M).solve(rows.cwiseProduct(grad));
      bool again = false;
      for (int k = 0; k < R; ++k)
        if (rows(k) > 0.0 && isOneSided(k) && mu(k) >= 0.0 && step(k) > 0.0) rows(k) = 0.0, again = true;
      if (!again) break;
    }
    if (rows.cwiseProduct(grad).squaredNorm() == 0.0) {  // stationary to the last bit
      out.converged = true;
      return out;
    }
    // The longest step the one-sided rows allow.
    double alpha_max = std::numeric_limits<double>::infinity();
    for (int k = 0; k < R; ++k)
      if (isOneSided(k) && step(k) > 0.0) alpha_max = std::min(alpha_max, -mu(k) / step(k));
    VecN x_new, free_new;
    if (alpha_max >= 1.0) {
      const VecR mu_new = mu + step;
      activations(mu_new, x_new, free_new);
      // The same piece: the same free set, and the others on the same bounds (exactly 0 or 1). The
      // step lands on the piece's minimiser with the held rows at 0: the problem's, where each held
      // row's gradient still points outward.
      if (free_new == free && (x_new - a).cwiseProduct(VecN::Ones() - free).isZero(0.0)) {
        mu = mu_new, a = x_new;
        const VecR grad_new = mu + p.b - p.A * a;
        bool held_ok = true;
        for (int k = 0; k < R; ++k) held_ok = held_ok && (rows(k) > 0.0 || grad_new(k) <= 0.0);
        if (held_ok) {
          out.converged = true;
          return out;
        }
        continue;
      }
    }
    // phi'(t) / 2 along the step is d.(mu + t d + b) - v.a(mu + t d), v = A^T d: increasing and
    // linear between the breakpoints where some (A^T mu)_i + t v_i crosses 0 or -1.
    const VecN u = p.A.transpose() * mu, v = p.A.transpose() * step;
    const double d_mu_b = step.dot(mu + p.b), d_d = step.squaredNorm();
    auto slope = [&](double t) {
      double s = d_mu_b + t * d_d;
      for (int i = 0; i < N; ++i) s -= v(i) * std::clamp(-(u(i) + t * v(i)), 0.0, 1.0);
      return s;
    };
    std::array<double, 2 * N + 1> breaks{};
    int nb = 0;
    for (int i = 0; i < N; ++i)
      if (v(i) != 0.0)
        for (double level : {0.0, -1.0}) {
          const double t = (level - u(i)) / v(i);
          if (t > 0.0 && t < alpha_max) breaks[static_cast<size_t>(nb++)] = t;
        }
    const bool bounded = alpha_max < std::numeric_limits<double>::infinity();
    if (bounded) breaks[static_cast<size_t>(nb++)] = alpha_max;
    std::sort(breaks.begin(), breaks.begin() + nb);
    double t0 = 0.0, s0 = slope(0.0), t = -1.0;
    for (int j = 0; j < nb && t < 0.0; ++j) {
      const double t1 = breaks[static_cast<size_t>(j)], s1 = slope(t1);
      if (s1 >= 0.0)  // the minimum is in [t0, t1], where the slope is linear
        t = t0 + (t1 - t0) * (-s0) / (s1 - s0);
      else
        t0 = t1, s0 = s1;
    }
    if (t < 0.0) t = bounded ? alpha_max : t0 - s0 / (slope(t0 + 1.0) - s0);  // past the last breakpoint
    const VecR mu_old = mu;
    mu += t * step;
    for (int k = 0; k < R; ++k)
      if (isOneSided(k) && (mu(k) > 0.0 || (t == alpha_max && step(k) > 0.0 && -mu_old(k) / step(k) == alpha_max)))
        mu(k) = 0.0;  // a row that reached its bound lands on it exactly
    activations(mu, a, free);
  }
  out.iterations = max_iterations;
  return out;
}

// The same problem as bounded_qp.h's box QP in (a, s), one slack s_k >= 0 per one-sided row after
// the activations: |a|^2 + |A a - b - E s|^2 with E placing the slacks on their rows (a row's
// shortfall counts, its excess goes into the slack). The fallback where the iteration above does not
// converge, and the tests' bridge to the brute-force reference.
template <int N, int R>
void asBoxQp(const LowRankQp<N, R>& p, QpMatrix& H, QpVector& g, QpVector& lo, QpVector& hi) {
  static_assert(N + R <= kMaxQp, "the box QP's size limit");
  int ns = 0;
  Eigen::Matrix<double, R, R> E = Eigen::Matrix<double, R, R>::Zero();  // E(k, slack) = 1
  for (int k = 0; k < R; ++k)
    if (p.one_sided[static_cast<size_t>(k)]) E(k, ns++) = 1.0;
  const int n = N + ns;
  H = QpMatrix::Zero(n, n);
  g = QpVector::Zero(n);
  lo = QpVector::Zero(n);
  hi = QpVector::Constant(n, 1e30);
  hi.head(N).setOnes();
  H.topLeftCorner(N, N) = 2.0 * (Eigen::Matrix<double, N, N>::Identity() + p.A.transpose() * p.A);
  g.head(N) = -2.0 * p.A.transpose() * p.b;
  const auto Es = E.leftCols(ns);
  H.block(0, N, N, ns) = -2.0 * p.A.transpose() * Es;
  H.block(N, 0, ns, N) = H.block(0, N, N, ns).transpose();
  H.block(N, N, ns, ns) = 2.0 * Es.transpose() * Es;
  g.tail(ns) = 2.0 * Es.transpose() * p.b;
}

}  // namespace mocaman
