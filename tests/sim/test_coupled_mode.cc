// The verdict's split on signals whose answer is known: a force made of a filtered copy of the
// worker's input (forced) plus a sinusoid the input does not carry (a coupled mode). The split
// must give each its own RMS, whatever the input's spectrum; a force that is all forced reads no
// coupled mode; an oscillation that goes on while the input is still reads all coupled; the
// shoulder's sway explains the force at its own frequency, not a line beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/analysis/coupled_mode.h"

namespace mocaman {
namespace {

constexpr double kDt = 0.001;

// The band-pass's gain at f (two second-order Butterworth sections, 0.5 and 5 Hz).
double bandGain(double f) {
  const double hp = f * f / std::sqrt(std::pow(f, 4) + std::pow(0.5, 4));
  const double lp = 1.0 / std::sqrt(1.0 + std::pow(f / 5.0, 4));
  return hp * lp;
}

struct Signals {
  double mode_amp_N = 0.0, mode_hz = 1.5;  // the coupled line
  double input_gain_N_per_m = 0.0;         // forced: a first-order lag (0.1 s) of the input, times this
  bool input_moves = true;
};

CoupledModeResult split(const Signals& s, double seconds, double* forced_rms_true) {
  CoupledModeSplit cms(kDt, seconds);
  std::mt19937 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  double u = 0.0, lag = 0.0;
  double sq = 0.0;
  long n = 0;
  // The true forced part through the same band-pass, to compare the split's estimate with.
  Biquad hp(kDt, 0.5, true), lp(kDt, 5.0, false);
  for (long k = 0; k < static_cast<long>(seconds / kDt); ++k) {
    const double t = static_cast<double>(k) * kDt;
    if (s.input_moves) u += kDt * (-u / 0.3 + 0.05 * n01(rng) / std::sqrt(kDt));  // the hand wanders (2-3 cm)
    lag += kDt / 0.1 * (u - lag);
    const double forced = s.input_gain_N_per_m * lag;
    const double f = forced + s.mode_amp_N * std::sin(2.0 * M_PI * s.mode_hz * t);
    WorkerInput in = WorkerInput::Zero();
    in(1) = u;
    cms.add(Vec3(0.0, f, 0.0), in);
    const double fb = lp.step(hp.step(forced));
    if (t > 2.0) sq += fb * fb, ++n;
  }
  if (forced_rms_true) *forced_rms_true = std::sqrt(sq / static_cast<double>(std::max(1L, n)));
  return cms.result();
}

TEST(CoupledModeSplit, AForcedResponseAndALineTheInputLacksAreTold) {
  double forced_true = 0.0;
  const CoupledModeResult r = split({8.0, 1.5, 1000.0, true}, 120.0, &forced_true);
  const double coupled_true = 8.0 / std::sqrt(2.0) * bandGain(1.5);
  // Window maxima over a stationary signal sit a little above its RMS: within 25 %.
  EXPECT_NEAR(r.coupled_rms_N, coupled_true, 0.25 * coupled_true);
  EXPECT_GT(r.forced_rms_N, 0.7 * forced_true);
  EXPECT_LT(r.forced_rms_N, 2.0 * forced_true);
  EXPECT_GT(forced_true, 1.0);  // the forced part is not negligible
}

TEST(CoupledModeSplit, AllForcedReadsNoCoupledMode) {
  double forced_true = 0.0;
  const CoupledModeResult r = split({0.0, 1.5, 1000.0, true}, 120.0, &forced_true);
  EXPECT_GT(r.forced_rms_N, 0.7 * forced_true);
  EXPECT_LT(r.coupled_rms_N, 0.05 * r.forced_rms_N);
}

TEST(CoupledModeSplit, AnOscillationWhileTheInputIsStillIsAllCoupled) {
  const CoupledModeResult r = split({8.0, 0.67, 0.0, false}, 30.0, nullptr);
  EXPECT_NEAR(r.coupled_rms_N, 8.0 / std::sqrt(2.0) * bandGain(0.67), 0.25 * 8.0 / std::sqrt(2.0));
  EXPECT_LT(r.forced_rms_N, 1e-6);
  EXPECT_NEAR(r.band_rms_N, r.coupled_rms_N, 1e-6);
}

// The gait's sway (the last three inputs): a 3.5 cm sideways sinusoid at a 0.43 Hz stride, its
// force through a first-order lag (0.1 s) at 150 N/m, plus a 0.67 Hz line (the stiff walker's
// mode) the sway does not carry. The sway's response reads forced, the line coupled, each near
// its true band RMS; with the line alone the sway explains next to nothing of it.
TEST(CoupledModeSplit, TheSwayExplainsTheForceAtItsFrequencyNotALineBesideIt) {
  auto run = [](double sway_gain_N_per_m, double* forced_true) {
    CoupledModeSplit cms(kDt, 60.0);
    Biquad hp(kDt, 0.5, true), lp(kDt, 5.0, false);
    double lag = 0.0, sq = 0.0;
    long n = 0;
    for (long k = 0; k < 60000; ++k) {
      const double t = static_cast<double>(k) * kDt;
      const double sway = 0.035 * std::sin(2.0 * M_PI * 0.43 * t);
      lag += kDt / 0.1 * (sway - lag);
      const double forced = sway_gain_N_per_m * lag;
      WorkerInput in = WorkerInput::Zero();
      in(kPlanInputs + 1) = sway;
      cms.add(Vec3(0.0, forced + 4.0 * std::sin(2.0 * M_PI * 0.67 * t), 0.0), in);
      const double fb = lp.step(hp.step(forced));
      if (t > 2.0) sq += fb * fb, ++n;
    }
    *forced_true = std::sqrt(sq / static_cast<double>(n));
    return cms.result();
  };
  const double line_true = 4.0 / std::sqrt(2.0) * bandGain(0.67);
  double forced_true = 0.0;
  const CoupledModeResult both = run(150.0, &forced_true);
  EXPECT_GT(forced_true, 1.0);
  EXPECT_NEAR(both.forced_rms_N, forced_true, 0.25 * forced_true);
  EXPECT_NEAR(both.coupled_rms_N, line_true, 0.25 * line_true);
  const CoupledModeResult line = run(0.0, &forced_true);
  EXPECT_NEAR(line.coupled_rms_N, line_true, 0.25 * line_true);
  EXPECT_LT(line.forced_rms_N, 0.1 * line_true);
}

}  // namespace
}  // namespace mocaman
