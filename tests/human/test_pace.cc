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
