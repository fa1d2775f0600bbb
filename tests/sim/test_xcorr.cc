// The experiment's cross-correlation on analytic signals: a shifted copy correlates fully at its
// known lag, a different pattern does not, and an offset changes nothing (the means are removed).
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
  // Without the mean removal the offset would dominate: the raw product correlation is high.
  double ab = 0, aa = 0, bb = 0;
  for (int i = 0; i < kXcorrSamples; ++i)
    ab += (a[i] + 40) * b_off[i], aa += std::pow(a[i] + 40, 2), bb += b_off[i] * b_off[i];
  EXPECT_GT(ab / std::sqrt(aa * bb), 0.9);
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
  EXPECT_THROW(timeNormalise({1.0}, {2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace mocaman
