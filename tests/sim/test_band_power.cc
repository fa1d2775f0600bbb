// The instability detector's filter: a 1.5 Hz force (the coupled mode) passes at its full RMS,
// the worker's slow passes (0.1 Hz) and sensor-rate chatter (50 Hz) are rejected; the Butterworth
// sections have their analytic -3 dB points.
#include <gtest/gtest.h>

#include <cmath>

#include "controller/band_power.h"

namespace mocaman {
namespace {

constexpr double kDt = 0.001;

double bandRms(double freq_hz, double amplitude, double seconds = 20.0) {
  BandForceRms b(kDt);
  for (long k = 0; k < static_cast<long>(seconds / kDt); ++k)
    b.add(Vec3(amplitude * std::sin(2.0 * M_PI * freq_hz * static_cast<double>(k) * kDt), 0, 0));
  return b.max();
}

double sectionGain(double freq_hz, double cutoff_hz, bool high_pass) {
  Biquad q(kDt, cutoff_hz, high_pass);
  double peak = 0.0;
  for (long k = 0; k < 40000; ++k) {
    const double y = q.step(std::sin(2.0 * M_PI * freq_hz * static_cast<double>(k) * kDt));
    if (k > 30000) peak = std::max(peak, std::abs(y));
  }
  return peak;
}

TEST(BandForceRms, TheCoupledModePassesAtItsRms) {
  // 1.5 Hz, 10 N amplitude: RMS 7.07 N, within the windowed average's ripple.
  EXPECT_NEAR(bandRms(1.5, 10.0), 10.0 / std::sqrt(2.0), 0.6);
  EXPECT_NEAR(bandRms(3.0, 10.0), 10.0 / std::sqrt(2.0), 0.6);
}

TEST(BandForceRms, SlowPassesAndChatterAreRejected) {
  EXPECT_LT(bandRms(0.1, 10.0, 60.0), 0.5);  // a 10 s back-and-forth pass of the worker
  EXPECT_LT(bandRms(50.0, 10.0), 0.3);       // contact chatter, sensor noise
  EXPECT_LT(bandRms(0.0, 30.0), 1e-3);       // a steady push
}

TEST(BandForceRms, ButterworthSectionsHaveTheirCutoffs) {
  EXPECT_NEAR(sectionGain(5.0, 5.0, false), 1.0 / std::sqrt(2.0), 0.01);
  EXPECT_NEAR(sectionGain(0.5, 0.5, true), 1.0 / std::sqrt(2.0), 0.01);
  EXPECT_NEAR(sectionGain(50.0, 5.0, false), 0.01, 0.003);  // -40 dB/decade: (5/50)^2
  EXPECT_NEAR(sectionGain(0.05, 0.5, true), 0.01, 0.003);
}

}  // namespace
}  // namespace mocaman
