// The worker's gait, against the relations it is built from (gait_scaling.h): at the
// self-selected speed the knee follows the stored normative curve (normalised cross-correlation
// >= 0.9, by the experiment's own xcorr); a stride lasts two of Grieve's steps for the leg at that
// speed, so taller workers stride longer and slower; slower walking flexes the knee less, by
// Mannering et al.'s ratios at 2 km/h; the centre of mass sways by Orendurff et al.'s excursions
// at the stride's and the step's period; stride times vary by the configured CV, differently per
// seed and identically for one seed; the legs are half a stride apart; standing still the knee
// and the trunk do not oscillate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "sim/analysis/xcorr.h"
#include "sim/human/gait.h"
#include "sim/human/gait_normative.h"

namespace mocaman {
namespace {

constexpr double kDt = 0.001;
constexpr double kDeg = 180.0 / M_PI;

// Walks at `speed` until steady, then records one whole stride, from one right heel strike (the
// stride fraction wraps) to the next.
struct Stride {
  std::vector<double> t, knee_r, knee_l, lateral, vertical;
};
Stride recordStride(double speed, const GaitConfig& cfg = {}) {
  Gait g(cfg);
  for (int i = 0; i < 8000; ++i) g.update(kDt, speed);
  Stride s;
  double last = g.strideFraction();
  bool recording = false;
  for (int i = 0; i < 40000; ++i) {
    g.update(kDt, speed);
    const bool wrapped = g.strideFraction() < last;
    last = g.strideFraction();
    if (wrapped && recording) break;
    if (wrapped) recording = true;
    if (recording) {
      s.t.push_back(i * kDt), s.knee_r.push_back(g.kneeRight_rad()), s.knee_l.push_back(g.kneeLeft_rad());
      s.lateral.push_back(g.lateral_m()), s.vertical.push_back(g.vertical_m());
    }
  }
  return s;
}

double maxOf(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double minOf(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
// The stance peak: the knee's largest flexion over the first 30 % of the stride.
double stancePeak(const Stride& s) {
  return *std::max_element(s.knee_r.begin(),
                           s.knee_r.begin() + static_cast<long>(0.3 * static_cast<double>(s.knee_r.size())));
}

std::vector<double> normativeCurve101() {
  std::vector<double> t, y;
  for (size_t i = 0; i < kNormativeKneeFlexion_deg.size(); ++i)
    t.push_back(static_cast<double>(i) / 50.0), y.push_back(kNormativeKneeFlexion_deg[i] / kDeg);
  return timeNormalise(t, y);
}

TEST(Gait, KneeOverAStrideMatchesTheNormativeCurve) {
  for (double speed : {0.3, 0.6, 1.3}) {
    SCOPED_TRACE(speed);
    const Stride s = recordStride(speed);
    ASSERT_GT(s.t.size(), 100u);
    const XcorrResult r = crossCorrelate(normativeCurve101(), timeNormalise(s.t, s.knee_r));
    EXPECT_GE(r.r_star, 0.9);
    EXPECT_LE(std::abs(r.tau_norm), 0.02);  // it starts at heel strike, as the curve does
    // The left knee is the same curve half a stride later.
    const XcorrResult lr = crossCorrelate(timeNormalise(s.t, s.knee_r), timeNormalise(s.t, s.knee_l));
    EXPECT_NEAR(std::abs(lr.tau_norm), 0.5, 0.03);
  }
  // At the self-selected speed the curve itself: peak swing flexion ~60 deg, stance 19.7.
  const Stride free = recordStride(kSelfSelectedSpeed_mps);
  EXPECT_NEAR(maxOf(free.knee_r) * kDeg, 60.5, 0.5);
  EXPECT_NEAR(stancePeak(free) * kDeg, 19.7, 0.2);
}

// Mannering et al. (2017): at 2 km/h the stance flexion is 10.6/13.7 and the range 53.1/57.3 of
// the self-selected speed's; slower still, less again; faster than self-selected, unchanged.
TEST(Gait, SlowerWalkingFlexesTheKneeLessAsMeasured) {
  const Stride free = recordStride(kSelfSelectedSpeed_mps), slow = recordStride(kSlowSpeed_mps);
  const Stride slower = recordStride(0.3), fast = recordStride(1.6);
  auto range = [](const Stride& s) { return maxOf(s.knee_r) - minOf(s.knee_r); };
  EXPECT_NEAR(stancePeak(slow) / stancePeak(free), 10.6 / 13.7, 0.01);
  EXPECT_NEAR(range(slow) / range(free), 53.1 / 57.3, 0.01);
  EXPECT_LT(stancePeak(slower), stancePeak(slow) - 0.5 / kDeg);
  EXPECT_LT(range(slower), range(slow) - 0.5 / kDeg);
  EXPECT_NEAR(range(fast), range(free), 0.2 / kDeg);
}

// A stride is two steps of s = L (v / sqrt(g L))^0.42: at 1.3 m/s a 1.75 m walker (L = 0.93 m)
// takes 0.65 m steps at ~120 steps/min, normal adult figures; a taller walker strides longer at
// a lower cadence; faster walking lengthens the step and raises the cadence.
TEST(Gait, StrideTimeFollowsGrievesRelationForTheLeg) {
  for (double height : {1.55, 1.75, 1.95})
    for (double speed : {0.3, 0.6, 1.3}) {
      SCOPED_TRACE(std::to_string(height) + " m at " + std::to_string(speed));
      GaitConfig cfg;
      cfg.leg_length_m = legLength_m(height);
      const Stride s = recordStride(speed, cfg);
      const double stride_s = s.t.back() - s.t.front() + kDt;
      const double L = 0.530 * height, step = L * std::pow(speed / std::sqrt(9.81 * L), 0.42);
      EXPECT_NEAR(stride_s, 2.0 * step / speed, 2.5 * kDt);
    }
  const double leg = legLength_m(1.75);
  EXPECT_NEAR(stepLength_m(1.3, leg), 0.653, 0.005);
  EXPECT_NEAR(cadenceAt(1.3, leg), 119.5, 1.0);
  EXPECT_GT(cadenceAt(1.3, leg), cadenceAt(0.3, leg));
  EXPECT_GT(stepLength_m(1.3, leg), stepLength_m(0.3, leg));
  EXPECT_GT(stepLength_m(0.3, legLength_m(1.95)), stepLength_m(0.3, legLength_m(1.55)));
  EXPECT_LT(cadenceAt(0.3, legLength_m(1.95)), cadenceAt(0.3, legLength_m(1.55)));
  EXPECT_EQ(cadenceAt(0.0, leg), 0.0);
}

// Dynamic similarity: a 1.55 m and a 1.95 m walker at the speeds the rule gives them for 1.3 m/s
// at 1.72 m share the Froude number, so Grieve's law (dimensionless in Kuo's form) gives them
// the same step in leg lengths and the same stride time in units of sqrt(L / g).
TEST(Gait, DynamicallySimilarWalkersTakeGeometricallySimilarStrides) {
  const double ref = legLength_m(1.72);
  EXPECT_DOUBLE_EQ(dynamicallySimilarSpeed_mps(1.3, ref, ref), 1.3);
  for (double height : {1.55, 1.95}) {
    const double L = legLength_m(height), v = dynamicallySimilarSpeed_mps(1.3, L, ref);
    EXPECT_NEAR(v * v / (9.81 * L), 1.3 * 1.3 / (9.81 * ref), 1e-12);
    EXPECT_NEAR(stepLength_m(v, L) / L, stepLength_m(1.3, ref) / ref, 1e-12);
    EXPECT_NEAR(60.0 / cadenceAt(v, L) / std::sqrt(L / 9.81), 60.0 / cadenceAt(1.3, ref) / std::sqrt(ref / 9.81), 1e-9);
  }
  EXPECT_GT(dynamicallySimilarSpeed_mps(1.3, legLength_m(1.95), ref), 1.3);
  EXPECT_LT(dynamicallySimilarSpeed_mps(1.3, legLength_m(1.55), ref), 1.3);
}

// Orendurff et al. (2004): vertical 2.7 -> 4.8 cm and mediolateral 7.0 -> 3.8 cm peak to peak
// from 0.7 to 1.6 m/s. The trunk rises twice a stride, highest in mid single support, and moves
// over the stance foot once (right, then left).
TEST(Gait, TheTrunkSwaysByTheMeasuredExcursions) {
  using Row = std::tuple<double, double, double>;  // speed, vertical and lateral excursion
  for (auto [speed, vertical, lateral] : {Row{0.7, 0.027, 0.070}, Row{1.15, 0.0375, 0.054}, Row{1.6, 0.048, 0.038}}) {
    SCOPED_TRACE(speed);
    const Stride s = recordStride(speed);
    EXPECT_NEAR(maxOf(s.vertical) - minOf(s.vertical), vertical, 1e-4);
    EXPECT_NEAR(maxOf(s.lateral) - minOf(s.lateral), lateral, 1e-4);
    const double n = static_cast<double>(s.t.size());
    auto at = [&](const std::vector<double>& v, double f) { return v[static_cast<size_t>(f * n)]; };
    EXPECT_NEAR(at(s.vertical, 0.3), maxOf(s.vertical), 1e-4);
    EXPECT_NEAR(at(s.vertical, 0.8), maxOf(s.vertical), 1e-4);
    EXPECT_NEAR(at(s.lateral, 0.3), minOf(s.lateral), 1e-4);  // right of the heading
    EXPECT_NEAR(at(s.lateral, 0.8), maxOf(s.lateral), 1e-4);
  }
  // Slower than measured: sideways held at the slowest measured figure; vertically an inverted
  // pendulum's rise over the shorter step, scaled to 2.7 cm at 0.7 m/s: at 0.3 m/s a 1.75 m
  // walker's 0.35 m step against 0.50 m, L (1 - cos asin(s / 2L)) with L = 0.93 m.
  const Stride slow = recordStride(0.3);
  EXPECT_NEAR(maxOf(slow.lateral) - minOf(slow.lateral), 0.070, 1e-4);
  const double L = 0.530 * 1.75;
  auto rise = [&](double v) {
    const double half = 0.5 * L * std::pow(v / std::sqrt(9.81 * L), 0.42) / L;
    return L * (1.0 - std::cos(std::asin(half)));
  };
  EXPECT_NEAR(maxOf(slow.vertical) - minOf(slow.vertical), 0.027 * rise(0.3) / rise(0.7), 1e-4);
  EXPECT_LT(maxOf(slow.vertical) - minOf(slow.vertical), 0.015);
}

// Steady walking over many strides: the summary's stride time CV reads the configured CV (Hausdorff
// et al.'s 1.3 % of young adults, here 2 %) within its sampling error, its cadence and stride
// length are the model's; two seeds walk different strides, one seed the same ones.
TEST(Gait, StrideTimesVaryByTheirCvPerSeed) {
  auto walk = [](uint64_t seed, std::vector<double>* knee) {
    GaitConfig cfg;
    cfg.stride_time_cv = 0.02, cfg.seed = seed;
    Gait g(cfg);
    for (int i = 0; i < 300000; ++i) {
      g.update(kDt, 1.0);
      if (knee && i % 10 == 0) knee->push_back(g.kneeRight_rad());
    }
    return g.summary();
  };
  std::vector<double> ka, kb, kc;
  const GaitSummary a = walk(1, &ka), b = walk(2, &kb), c = walk(1, &kc);
  EXPECT_EQ(a.rel_sum, c.rel_sum);
  std::vector<std::pair<std::string, double>> m;
  appendGaitMetrics(a, m);
  auto metric = [&](const std::string& name) {
    for (const auto& [k, v] : m)
      if (k == name) return v;
    return -1.0;
  };
  ASSERT_GT(a.strides, 200);
  // 260-odd strides: the CV's standard error is about 0.02 / sqrt(2 n) ~ 0.001.
  EXPECT_NEAR(metric("worker.gait.stride_time_cv"), 0.02, 0.004);
  const double leg = legLength_m(1.75);
  EXPECT_NEAR(metric("worker.gait.cadence_steps_per_min"), cadenceAt(1.0, leg), 1.0);
  EXPECT_NEAR(metric("worker.gait.stride_length_m"), 2.0 * stepLength_m(1.0, leg), 0.02);
  EXPECT_EQ(ka, kc);
  const XcorrResult r = crossCorrelate(ka, kb, true);
  EXPECT_LT(r.r0, 0.995);  // the same stride pattern, drifting apart in time
  EXPECT_NE(a.rel_sum, b.rel_sum);
}

TEST(Gait, StandingStillTheKneeAndTrunkDoNotOscillateNorSideStepsSway) {
  Gait g;
  for (int i = 0; i < 3000; ++i) g.update(kDt, 0.4);  // walk, then stop mid-stride
  for (int i = 0; i < 3000; ++i) g.update(kDt, 0.0);  // settle
  double lo = 1e9, hi = -1e9, sway = 0.0;
  for (int i = 0; i < 10000; ++i) {
    g.update(kDt, i % 2 ? 0.03 : 0.0);  // standing, swaying below the walking threshold
    lo = std::min(lo, g.kneeRight_rad()), hi = std::max(hi, g.kneeRight_rad());
    sway = std::max({sway, std::abs(g.lateral_m()), std::abs(g.vertical_m())});
  }
  EXPECT_LT(hi - lo, 1e-4);  // rad, after settling from the last stride
  EXPECT_NEAR(g.kneeRight_rad(), kNormativeKneeFlexion_deg[0] / kDeg, 1e-3);
  EXPECT_LT(sway, 1e-4);
  // Side-stepping along the work (not a walk step) strides without swaying the trunk.
  Gait side;
  double side_sway = 0.0, side_knee_lo = 1e9, side_knee_hi = -1e9;
  for (int i = 0; i < 20000; ++i) {
    side.update(kDt, 0.1, false);
    side_sway = std::max({side_sway, std::abs(side.lateral_m()), std::abs(side.vertical_m())});
    side_knee_lo = std::min(side_knee_lo, side.kneeRight_rad()),
    side_knee_hi = std::max(side_knee_hi, side.kneeRight_rad());
  }
  EXPECT_LT(side_sway, 1e-9);
  EXPECT_GT(side_knee_hi - side_knee_lo, 30.0 / kDeg);
  EXPECT_EQ(side.summary().strides, 0);
  std::vector<std::pair<std::string, double>> m;
  appendGaitMetrics(Gait().summary(), m);  // a gait that never walked says nothing of its strides
  for (const auto& [k, v] : m) {
    if (k == "worker.gait.stride_time_cv" || k == "worker.gait.cadence_steps_per_min") {
      EXPECT_TRUE(std::isnan(v)) << k;
    }
  }
}

// The stride-time CV of a run pools the strides of all its walks: like painting.yaml's, each walk
// here (0.3 m/s, 8 s, from a stride left half done by a side-step before it) holds two complete
// strides between its first and last heel strikes, too few for a CV alone; two such walks give
// it, over the four, and it is the CV the test computes from the heel strikes it sees itself (each
// stride's time over the model's at that stride's mean speed). A walk short of three reads null.
TEST(Gait, TheStrideTimeCvPoolsTheRunsWalksAndIsNullUnderThreeStrides) {
  GaitConfig cfg;
  cfg.stride_time_cv = 0.03, cfg.seed = 5;
  Gait g(cfg);
  std::vector<double> rel;  // the test's own complete strides
  double last = g.strideFraction(), time_s = 0.0, dist_m = 0.0;
  bool whole = false;  // the stride under way began at a heel strike and has walked throughout
  auto tick = [&](double v, bool walk_step) {
    g.update(kDt, v, walk_step);
    const bool moving = v > cfg.standing_speed_mps;
    if (moving) time_s += kDt, dist_m += v * kDt;
    if (!moving || !walk_step) whole = false;
    if (g.strideFraction() < last) {  // a right heel strike
      if (whole) rel.push_back(time_s / (120.0 / cadenceAt(dist_m / time_s, cfg.leg_length_m)));
      time_s = dist_m = 0.0;
      whole = moving && walk_step;
    }
    last = g.strideFraction();
  };
  auto walk = [&] {
    for (int i = 0; i < 8000; ++i) {  // 1 s up, 6 s at 0.3 m/s, 1 s down (raised cosines)
      const double t = i * kDt;
      const double ramp = t < 1.0   ? 0.5 - 0.5 * std::cos(M_PI * t)
                          : t > 7.0 ? 0.5 + 0.5 * std::cos(M_PI * (t - 7.0))
                                    : 1.0;
      tick(0.3 * ramp, true);
    }
    for (int i = 0; i < 2000; ++i) tick(0.0, false);  // stands
  };
  auto cv = [&] {
    std::vector<std::pair<std::string, double>> m;
    appendGaitMetrics(g.summary(), m);
    for (const auto& [k, v] : m)
      if (k == "worker.gait.stride_time_cv") return v;
    return -1.0;
  };
  for (int i = 0; i < 1200; ++i) tick(0.1, false);  // side-steps along the work: half a stride
  ASSERT_GT(g.strideFraction(), 0.2);
  walk();
  ASSERT_EQ(rel.size(), 2u);
  EXPECT_EQ(g.summary().strides, 2);
  EXPECT_TRUE(std::isnan(cv()));
  walk();
  ASSERT_EQ(rel.size(), 4u);
  EXPECT_EQ(g.summary().strides, 4);
  const double n = static_cast<double>(rel.size());
  double mean = 0.0, sq = 0.0;
  for (double r : rel) mean += r / n;
  for (double r : rel) sq += (r - mean) * (r - mean);
  const double expected = std::sqrt(sq / (n - 1.0)) / mean;
  EXPECT_GT(expected, 0.003);  // the strides do differ
  EXPECT_NEAR(cv(), expected, 1e-9);
}

}  // namespace
}  // namespace mocaman
