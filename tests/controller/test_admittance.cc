// Admittance (docs/control-law.md §4, docs/stability.md): closed form of the backward-Euler discretisation, its O(T)
// distance from the continuous response, discrete passivity, SO(3) integration, reset.
#include <gtest/gtest.h>

#include <random>

#include "controller/admittance.h"
#include "controller/so3.h"

namespace mocaman {
namespace {

AdmittanceGains gains(double lambda, double damping) {
  AdmittanceGains g;
  g.inertia.setConstant(lambda);
  g.damping.setConstant(damping);
  return g;
}

TEST(Admittance, StepResponseMatchesTheDiscreteClosedFormOnEveryAxis) {
  const double T = 1e-3, L = 5.0, D = 70.0, f = 10.0;
  AdmittanceLimits lim{100.0, 100.0};
  for (int axis = 0; axis < 6; ++axis) {
    Admittance adm(lim);
    adm.reset(Pose{});
    Vec6 w = Vec6::Zero();
    w(axis) = f;
    const double a = L / (L + T * D);
    for (int k = 1; k <= 3000; ++k) {
      adm.step(w, gains(L, D), T);
      const double v = f / D * (1.0 - std::pow(a, k));
      EXPECT_NEAR(adm.twist()(axis), v, 1e-9);
      if (axis < 3) {  // p_k = T sum_j v_j
        const double p = T * f / D * (k - a * (1.0 - std::pow(a, k)) / (1.0 - a));
        EXPECT_NEAR(adm.pose().p(axis), p, 1e-9);
      }
      for (int other = 0; other < 6; ++other)
        if (other != axis) {
          EXPECT_EQ(adm.twist()(other), 0.0);
        }
    }
  }
}

TEST(Admittance, StaysWithinTheStatedDistanceOfTheContinuousResponse) {
  // v_k = f/D (1 - a^k), a = 1/(1+c), c = T D / L, against v(t) = f/D (1 - exp(-D t / L)).
  // exp(-k c) <= a^k <= exp(-k c) exp(k c^2 / 2), so |error| <= f/D max_x (x c/2) e^{-x(1-c/2)}
  //   <= f/D * c / (2 e (1 - c/2)): the discretisation's O(T) bound.
  const double T = 1e-3, f = 20.0;
  for (const auto& [L, D] : {std::pair{5.0, 40.0}, {5.0, 120.0}, {0.5, 4.0}, {1.0, 200.0}}) {
    Admittance adm(AdmittanceLimits{100.0, 100.0});
    adm.reset(Pose{});
    const double c = T * D / L;
    const double bound = f / D * c / (2.0 * M_E * (1.0 - c / 2.0));
    double worst = 0.0;
    for (int k = 1; k <= 5000; ++k) {
      adm.step((Vec6() << f, 0, 0, 0, 0, 0).finished(), gains(L, D), T);
      worst = std::max(worst, std::abs(adm.twist()(0) - f / D * (1.0 - std::exp(-D * k * T / L))));
    }
    EXPECT_LE(worst, bound) << "L " << L << " D " << D;
    EXPECT_GT(worst, 0.2 * bound);  // the bound is tight, not vacuous
  }
}

TEST(Admittance, DiscretelyPassiveOnRandomForceSequences) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 30.0);
  const double T = 1e-3;
  for (int trial = 0; trial < 20; ++trial) {
    AdmittanceGains g;
    for (int i = 0; i < 6; ++i) {
      g.inertia(i) = 0.1 + std::abs(n(rng)) / 10;
      g.damping(i) = std::abs(n(rng));
    }
    Admittance adm(AdmittanceLimits{1e9, 1e9});
    adm.reset(Pose{});
    double supplied = 0.0;
    for (int k = 0; k < 2000; ++k) {
      Vec6 f;
      for (int i = 0; i < 6; ++i) f(i) = n(rng);
      adm.step(f, g, T);
      supplied += T * f.dot(adm.twist());
      const double energy = 0.5 * adm.twist().dot(g.inertia.cwiseProduct(adm.twist()));
      ASSERT_GE(supplied, energy - 1e-9) << "step " << k;
    }
  }
}

TEST(Admittance, PureMomentRotatesAboutThatAxisOnly) {
  Admittance adm(AdmittanceLimits{1.0, 10.0});
  Pose start;
  start.p = Vec3(0.3, -0.2, 1.0);
  start.q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  adm.reset(start);
  const Vec3 axis = Vec3(0.2, -1.0, 0.4).normalized();
  Vec6 f = Vec6::Zero();
  f.tail<3>() = 3.0 * axis;
  for (int k = 0; k < 2000; ++k) adm.step(f, gains(0.5, 7.0), 1e-3);
  EXPECT_LT((adm.pose().p - start.p).norm(), 1e-15);
  const Vec3 rot = quatLog(adm.pose().q * start.q.conjugate());
  EXPECT_GT(rot.norm(), 0.5);
  EXPECT_LT((rot.normalized() - axis).norm(), 1e-9);
}

TEST(Admittance, VelocityLimitsAndResetOnEnable) {
  Admittance adm(AdmittanceLimits{0.25, 0.5});
  adm.reset(Pose{});
  Vec6 f;
  f << 100, 100, 0, 0, 0, 50;
  for (int k = 0; k < 3000; ++k) adm.step(f, gains(5.0, 40.0), 1e-3);
  EXPECT_NEAR(adm.twist().head<3>().norm(), 0.25, 1e-12);
  EXPECT_NEAR(adm.twist().tail<3>().norm(), 0.5, 1e-12);
  Pose now;
  now.p = Vec3(1, 2, 3);
  adm.reset(now);
  EXPECT_EQ(adm.pose().p, now.p);
  EXPECT_EQ(adm.twist(), Vec6::Zero());
}

}  // namespace
}  // namespace mocaman
