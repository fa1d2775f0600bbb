// The wrist: within its range the tool reaches the aim exactly from any hand orientation; beyond
// it the wrist stops at its limit and the aim misses by the excess.
#include <gtest/gtest.h>

#include "sim/human/wrist.h"

namespace mocaman {
namespace {

const Eigen::Quaterniond kHand = quatExp(Vec3(0.4, -1.1, 0.7)), kNeutral = quatExp(Vec3(-0.2, 0.3, 1.9));

TEST(Wrist, WithinItsRangeTheToolReachesTheAim) {
  const Vec3 wrist(0.25, -0.9, 1.2);  // deviation 14, extension 52, pronation 69 deg
  const Eigen::Quaterniond target = kHand * quatExp(wrist) * kNeutral;
  const Vec3 w = wristToward(kHand, target, kNeutral);
  EXPECT_NEAR((w - wrist).norm(), 0.0, 1e-12);
  EXPECT_NEAR(quatLog(toolHeld(kHand, w, kNeutral) * target.conjugate()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(wristToward(kHand, kHand * kNeutral, kNeutral).norm(), 0.0, 1e-12);  // the grasp as taken
}

TEST(Wrist, BeyondItsRangeTheWristStopsAndTheAimMissesByTheExcess) {
  const WristRange r;
  for (int axis = 0; axis < 3; ++axis) {
    const double limit = axis == 0 ? r.deviation_rad : axis == 1 ? r.flexion_rad : r.pronation_rad;
    for (double sign : {1.0, -1.0}) {
      Vec3 ask = Vec3::Zero();
      ask(axis) = sign * (limit + 0.2);
      const Eigen::Quaterniond target = kHand * quatExp(ask) * kNeutral;
      const Vec3 w = wristToward(kHand, target, kNeutral);
      EXPECT_NEAR(w(axis), sign * limit, 1e-12) << axis;
      EXPECT_NEAR(w.norm(), limit, 1e-12) << axis;
      // about one axis the rotations commute: the miss is the 0.2 rad beyond the limit
      EXPECT_NEAR(quatLog(toolHeld(kHand, w, kNeutral) * target.conjugate()).norm(), 0.2, 1e-9) << axis;
    }
  }
}

}  // namespace
}  // namespace mocaman
