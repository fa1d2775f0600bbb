// Force pacing: the pace law is the minimiser of its cost (checked against a brute-force search),
// and the pacer's felt force follows the hand's with the reaction time's lag.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/human/pace.h"

namespace mocaman {
namespace {

TEST(Pace, TheLawMinimisesLatenessPlusExcessPower) {
  const double comfort = 20.0, max = 45.0;
  for (double f = 0.0; f <= 60.0; f += 0.7) {
    double best_r = 0.0, best_j = 1e9;
    for (int k = 0; k <= 100000; ++k) {
      const double r = k / 100000.0;
      const double j = 0.5 * (1 - r) * (1 - r) + r * std::max(0.0, f - comfort) / (max - comfort);
      if (j < best_j) best_j = j, best_r = r;
    }
    EXPECT_NEAR(paceRatio(f, comfort, max), best_r, 2e-5) << f << " N";
  }
  EXPECT_EQ(paceRatio(comfort, comfort, max), 1.0);  // the preferred pace up to the comfort force
  EXPECT_EQ(paceRatio(max, comfort, max), 0.0);      // and waiting at the most it will drag
}

// With a tolerance the worker keeps (the spray on the mark), the law is still the minimiser of its
// cost, now with the miss's excess term; without a miss it is the force law unchanged.
TEST(Pace, ASeenMissSlowsThePaceAsItsCostSays) {
  const double comfort = 20.0, max = 45.0;
  const MissTolerance tol{0.016, 0.08};
  for (double f : {0.0, 15.0, 30.0, 50.0})
    for (double e = 0.0; e <= 0.1; e += 0.0037) {
      double best_r = 0.0, best_j = 1e9;
      for (int k = 0; k <= 20000; ++k) {
        const double r = k / 20000.0;
        const double j = 0.5 * (1 - r) * (1 - r) + r * std::max(0.0, f - comfort) / (max - comfort) +
                         r * std::max(0.0, e - tol.ok_m) / (tol.max_m - tol.ok_m);
        if (j < best_j) best_j = j, best_r = r;
      }
      EXPECT_NEAR(paceRatio(f, comfort, max, e, tol), best_r, 1e-4) << f << " N, " << e << " m";
    }
  EXPECT_EQ(paceRatio(30.0, comfort, max, 0.0, tol), paceRatio(30.0, comfort, max));
  EXPECT_EQ(paceRatio(10.0, comfort, max, 0.016, tol), 1.0);  // on the mark: the preferred pace
  EXPECT_NEAR(paceRatio(10.0, comfort, max, 0.048, tol), 0.5, 1e-12);
  EXPECT_EQ(paceRatio(10.0, comfort, max, 0.08, tol), 0.0);             // it waits at the correction's reach
  EXPECT_EQ(paceRatio(10.0, comfort, max, 0.5, MissTolerance{}), 1.0);  // no tolerance kept: no slowing
}

TEST(Pace, TheFeltForceIsTheHandsLowPassedOverTheReactionTime) {
  ForcePacer p(20.0, 45.0, 0.15);
  const double dt = 0.001;
  for (int k = 0; k < 150; ++k) p.update(dt, 40.0);  // one time constant of a 40 N step
  EXPECT_NEAR(p.feltForce_N(), 40.0 * (1.0 - std::exp(-1.0)), 1e-9);
  EXPECT_NEAR(p.pace(), paceRatio(p.feltForce_N(), 20.0, 45.0), 1e-15);
  for (int k = 0; k < 3000; ++k) p.update(dt, 60.0);
  EXPECT_EQ(p.pace(), 0.0);
}

}  // namespace
}  // namespace mocaman
