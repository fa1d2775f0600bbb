// The experiment's cross-correlation on analytic signals: a shifted copy correlates fully at its
// known lag, a different pattern does not, an offset changes the centred r* not at all and the
// un-centred one a lot, and series of different durations differ in their own time but not
// time-normalised.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/analysis/xcorr.h"

namespace mocaman {
namespace {

std::vector<double> pulse(double centre, double width, int n = kXcorrSamples) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = std::exp(-0.5 * std::pow((i - centre) / width, 2));
  return v;
}

TEST(Xcorr, ShiftedCopyPeaksAtOneAtItsLag) {
  // b is a delayed by 12 samples: b(i + 12) = a(i) exactly. With the means removed, the 12 samples
  // shifted out of the window each carry the mean m (the pulse is ~0 there), so the analytic peak
  // is r* = 1 - 12 m^2 / sum (a - m)^2, just under 1.
  const std::vector<double> a = pulse(40, 6);
  double m = 0.0, var = 0.0;
  for (double x : a) m += x / kXcorrSamples;
  for (double x : a) var += (x - m) * (x - m);
  const XcorrResult r = crossCorrelate(a, pulse(52, 6));
  EXPECT_NEAR(r.r_star, 1.0 - 12.0 * m * m / var, 1e-9);
  EXPECT_GT(r.r_star, 0.95);
  EXPECT_NEAR(r.tau_norm, 12.0 / 101.0, 1e-12);  // positive: b's pattern comes later
  EXPECT_LT(r.r0, 0.5);
  EXPECT_EQ(r.R.size(), 201u);
  const XcorrResult back = crossCorrelate(pulse(52, 6), pulse(40, 6));
  EXPECT_NEAR(back.tau_norm, -12.0 / 101.0, 1e-12);
}

TEST(Xcorr, IdenticalSeriesGiveOneAtZeroLag) {
  std::vector<double> a(kXcorrSamples);
  for (int i = 0; i < kXcorrSamples; ++i) a[i] = std::sin(0.13 * i) + 0.3 * std::cos(0.41 * i);
  const XcorrResult r = crossCorrelate(a, a);
  EXPECT_NEAR(r.r_star, 1.0, 1e-12);
  EXPECT_EQ(r.tau_norm, 0.0);
  EXPECT_NEAR(r.r0, 1.0, 1e-12);
}

TEST(Xcorr, DifferentPatternCorrelatesLow) {
  // A single slow ramp against a fast oscillation (orthogonal patterns).
  std::vector<double> a(kXcorrSamples), b(kXcorrSamples);
  for (int i = 0; i < kXcorrSamples; ++i) a[i] = i, b[i] = std::sin(2.0 * M_PI * 10.0 * i / 100.0);
  EXPECT_LT(crossCorrelate(a, b).r_star, 0.35);
}

TEST(Xcorr, ConstantOffsetDoesNotRaiseRStar) {
  std::vector<double> a(kXcorrSamples), b(kXcorrSamples), b_off(kXcorrSamples);
  for (int i = 0; i < kXcorrSamples; ++i) {
    a[i] = std::sin(2.0 * M_PI * i / 100.0);
    b[i] = std::sin(2.0 * M_PI * 3.0 * i / 100.0);
    b_off[i] = b[i] + 40.0;  // e.g. a joint held 40 deg higher
  }
  const XcorrResult plain = crossCorrelate(a, b), offset = crossCorrelate(a, b_off);
  EXPECT_NEAR(offset.r_star, plain.r_star, 1e-9);
  EXPECT_LT(plain.r_star, 0.5);
  // Un-centred, the offset dominates: R(0) is the raw product correlation, computed here directly.
  std::vector<double> a_off(a);
  for (double& x : a_off) x += 40.0;
  double ab = 0, aa = 0, bb = 0;
  for (int i = 0; i < kXcorrSamples; ++i)
    ab += a_off[i] * b_off[i], aa += a_off[i] * a_off[i], bb += b_off[i] * b_off[i];
  const XcorrResult raw = crossCorrelate(a_off, b_off, false);
  EXPECT_NEAR(raw.r0, ab / std::sqrt(aa * bb), 1e-12);
  EXPECT_GT(raw.r_star, 0.9);
  EXPECT_NEAR(crossCorrelate(a_off, b_off, true).r_star, plain.r_star, 1e-9);  // centred: as without offset
  const XcorrResult raw_plain = crossCorrelate(a, b, false);
  EXPECT_GT(raw.r_star - raw_plain.r_star, 0.4);  // the offset alone raised the un-centred r*
}

// A sine bump (sin^2 over a window, exactly 0 outside it) and the same bump 12 samples later:
// un-centred, nothing is lost at the edges, so r* is exactly 1 at the lag 12 / 101; all R >= 0.
TEST(Xcorr, UncentredShiftedSineBumpIsOneAtItsLag) {
  auto bump = [](int start) {
    std::vector<double> v(kXcorrSamples, 0.0);
    for (int i = start; i <= start + 30; ++i) v[i] = std::pow(std::sin(M_PI * (i - start) / 30.0), 2);
    return v;
  };
  const XcorrResult r = crossCorrelate(bump(20), bump(32), false);
  EXPECT_NEAR(r.r_star, 1.0, 1e-12);
  EXPECT_NEAR(r.tau_norm, 12.0 / 101.0, 1e-12);
  EXPECT_EQ(r.R.size(), 201u);
  EXPECT_NEAR(r.tau.front(), -100.0 / 101.0, 1e-12);
  for (double R : r.R) EXPECT_GE(R, 0.0);  // series of one sign: "a scalar between 0 and 1"
  // centred, the shifted-out samples carry the mean: just under 1, at the same lag
  const XcorrResult c = crossCorrelate(bump(20), bump(32), true);
  EXPECT_LT(c.r_star, 1.0 - 1e-6);
  EXPECT_NEAR(c.tau_norm, 12.0 / 101.0, 1e-12);
}

// A half sine over 10 s against the same half sine over 12 s (a slower worker), at 100 Hz.
// Time-normalised they are one shape (r* = 1 at lag 0); in their own time they are not, and R(0)
// is the analytic correlation of sin(pi t / 10) and sin(pi t / 12) over the shorter window:
//   int_0^10 sin(a t) sin(b t) dt / sqrt(5 * 6).
TEST(Xcorr, RawTimeAndResampledDifferWhenDurationsDiffer) {
  auto half_sine = [](double duration) {
    SeriesWindow w;
    for (int i = 0; i <= static_cast<int>(std::lround(duration * 100.0)); ++i)
      w.t.push_back(i * 0.01), w.y.push_back(std::sin(M_PI * i * 0.01 / duration));
    return w;
  };
  const SeriesWindow a = half_sine(10.0), b = half_sine(12.0);
  const XcorrResult resampled = crossCorrelate(a, b, XcorrOptions{false, true});
  EXPECT_NEAR(resampled.r_star, 1.0, 1e-9);
  EXPECT_EQ(resampled.tau_norm, 0.0);
  const XcorrResult raw = crossCorrelate(a, b, XcorrOptions{false, false});
  EXPECT_EQ(raw.R.size(), 1001u + 1201u - 1u);  // both at the common 0.01 s step
  const double al = M_PI / 10.0, be = M_PI / 12.0, T = 10.0;
  const double cross = std::sin((al - be) * T) / (2 * (al - be)) - std::sin((al + be) * T) / (2 * (al + be));
  EXPECT_NEAR(raw.r0, cross / std::sqrt(5.0 * 6.0), 2e-3);
  EXPECT_LT(raw.r_star, 0.995);  // the longer one's shape no longer fits at any lag
  EXPECT_GT(raw.tau_norm, 0.0);  // b's peak (6 s) is later than a's (5 s)
  // equal durations and steps: raw time is the samples themselves
  const XcorrResult same = crossCorrelate(a, a, XcorrOptions{false, false});
  EXPECT_NEAR(same.r_star, 1.0, 1e-12);
  EXPECT_EQ(same.tau_norm, 0.0);
}

TEST(Xcorr, CurveOnCommonLagsInterpolatesInTau) {
  XcorrResult r;
  r.tau = {-0.5, 0.0, 0.5};
  r.R = {0.2, 1.0, 0.4};
  const std::vector<double> c = curveOnCommonLags(r, 9);  // tau = -1, -0.75, ..., 1
  const std::vector<double> want = {0.0, 0.0, 0.2, 0.6, 1.0, 0.7, 0.4, 0.0, 0.0};
  ASSERT_EQ(c.size(), want.size());
  for (size_t i = 0; i < c.size(); ++i) EXPECT_NEAR(c[i], want[i], 1e-12) << i;
}

TEST(Xcorr, TimeNormalisationInterpolatesOverTheSeriesOwnSpan) {
  // A ramp sampled unevenly over 2..7 s becomes 101 evenly spaced samples of the same ramp.
  const std::vector<double> t = {2.0, 2.5, 4.0, 6.9, 7.0}, y = {0.0, 1.0, 4.0, 9.8, 10.0};
  const std::vector<double> u = timeNormalise(t, y);
  ASSERT_EQ(u.size(), 101u);
  for (int i = 0; i <= 100; ++i) EXPECT_NEAR(u[i], 10.0 * i / 100.0, 1e-12);
}

TEST(Xcorr, FlatSeriesIsRefused) {
  const std::vector<double> flat(kXcorrSamples, 3.0);
  EXPECT_THROW(crossCorrelate(flat, pulse(50, 5)), std::invalid_argument);
  EXPECT_NO_THROW(crossCorrelate(flat, pulse(50, 5), false));  // un-centred, a constant is a shape
  EXPECT_THROW(crossCorrelate(std::vector<double>(5, 0.0), pulse(50, 5), false), std::invalid_argument);
  EXPECT_THROW(timeNormalise({1.0}, {2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace mocaman
