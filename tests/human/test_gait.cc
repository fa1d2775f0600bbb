// The worker's gait: over a stride the knee follows the stored normative curve (normalised
// cross-correlation >= 0.9, by the experiment's own xcorr), its stride time follows the walk
// ratio's speed-cadence relation, the legs are half a stride apart, and standing still the knee
// does not oscillate.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/analysis/xcorr.h"
#include "sim/human/gait.h"
#include "sim/human/gait_normative.h"

namespace mocaman {
namespace {

constexpr double kDt = 0.001;

// Walks at `speed` until steady, then records one whole stride of the right knee, from one
// right heel strike (the stride fraction wraps) to the next.
struct Stride {
  std::vector<double> t, knee_r, knee_l;
};
Stride recordStride(double speed) {
  Gait g;
  for (int i = 0; i < 5000; ++i) g.update(kDt, speed);
  Stride s;
  double last = g.strideFraction();
  bool recording = false;
  for (int i = 0; i < 20000; ++i) {
    g.update(kDt, speed);
    const bool wrapped = g.strideFraction() < last;
    last = g.strideFraction();
    if (wrapped && recording) break;
    if (wrapped) recording = true;
    if (recording) s.t.push_back(i * kDt), s.knee_r.push_back(g.kneeRight_rad()), s.knee_l.push_back(g.kneeLeft_rad());
  }
  return s;
}

std::vector<double> normativeCurve101() {
  std::vector<double> t, y;
  for (size_t i = 0; i < kNormativeKneeFlexion_deg.size(); ++i)
    t.push_back(static_cast<double>(i) / 50.0), y.push_back(kNormativeKneeFlexion_deg[i] * M_PI / 180.0);
  return timeNormalise(t, y);
}

TEST(Gait, KneeOverAStrideMatchesTheNormativeCurve) {
  for (double speed : {0.3, 0.6, 1.2}) {
    SCOPED_TRACE(speed);
    const Stride s = recordStride(speed);
    ASSERT_GT(s.t.size(), 100u);
    const XcorrResult r = crossCorrelate(normativeCurve101(), timeNormalise(s.t, s.knee_r));
    EXPECT_GE(r.r_star, 0.9);
    EXPECT_LE(std::abs(r.tau_norm), 0.02);  // it starts at heel strike, as the curve does
    // The left knee is the same curve half a stride later.
    const XcorrResult lr = crossCorrelate(timeNormalise(s.t, s.knee_r), timeNormalise(s.t, s.knee_l));
    EXPECT_NEAR(std::abs(lr.tau_norm), 0.5, 0.03);
    // Peak swing flexion as the curve has it (~60 deg).
    EXPECT_NEAR(*std::max_element(s.knee_r.begin(), s.knee_r.end()) * 180.0 / M_PI, 60.5, 0.5);
  }
}

TEST(Gait, StrideTimeFollowsTheWalkRatio) {
  // v = L C / 60 with L = WR C: C = sqrt(60 v / WR); a stride is two steps.
  for (double speed : {0.3, 0.6, 1.2}) {
    const Stride s = recordStride(speed);
    const double stride_s = s.t.back() - s.t.front() + kDt;
    const double expected = 120.0 / std::sqrt(60.0 * speed / 0.006);
    EXPECT_NEAR(stride_s, expected, 2.5 * kDt) << speed;
    EXPECT_NEAR(cadenceAt(speed), 120.0 / expected, 1e-9);
  }
  // Faster walking: longer steps and a higher cadence.
  EXPECT_GT(cadenceAt(1.2), cadenceAt(0.3));
  EXPECT_GT(1.2 / cadenceAt(1.2), 0.3 / cadenceAt(0.3));
}

TEST(Gait, StandingStillTheKneeDoesNotOscillate) {
  Gait g;
  for (int i = 0; i < 3000; ++i) g.update(kDt, 0.4);  // walk, then stop mid-stride
  for (int i = 0; i < 3000; ++i) g.update(kDt, 0.0);  // settle
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < 10000; ++i) {
    g.update(kDt, i % 2 ? 0.03 : 0.0);  // standing, swaying below the walking threshold
    lo = std::min(lo, g.kneeRight_rad()), hi = std::max(hi, g.kneeRight_rad());
  }
  EXPECT_LT(hi - lo, 1e-4);  // rad, after settling from the last stride
  EXPECT_NEAR(g.kneeRight_rad(), kNormativeKneeFlexion_deg[0] * M_PI / 180.0, 1e-3);
  EXPECT_EQ(cadenceAt(0.0), 0.0);
}

}  // namespace
}  // namespace mocaman
