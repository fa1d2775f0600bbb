// WrenchEstimator (docs/control-law.md §3): handle compensation at any orientation, the sensor -> world
// transform about the tcp, the continuous deadband, tare without a jump, and fault detection.
#include <gtest/gtest.h>

#include <random>

#include "controller/so3.h"
#include "controller/wrench_estimator.h"

namespace mocaman {
namespace {

WrenchEstimatorConfig noFilterConfig() {
  WrenchEstimatorConfig c;
  c.lowpass_cutoff_hz = 1e9;  // alpha = 1: no filtering, to check the algebra exactly
  c.deadband_force_N = 0.0;
  c.deadband_torque_Nm = 0.0;
  return c;
}

FtSample sampleAt(double t, const Vec6& w) {
  FtSample s;
  s.wrench = w;
  s.stamp_s = t;
  return s;
}

TEST(WrenchEstimator, KnownHandleReadsZeroAtRandomOrientations) {
  WrenchEstimatorConfig cfg;
  cfg.handle_mass_kg = 0.2;
  cfg.handle_com_m = Vec3(0.01, -0.005, 0.07);
  WrenchEstimator est(cfg);
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    Pose sensor;
    sensor.q = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    sensor.p = Vec3(n(rng), n(rng), 1.0);
    // What a real sensor reads from a hanging handle: its weight and the moment about the origin.
    const Vec3 g_s = sensor.q.conjugate() * Vec3(0, 0, -9.81);
    Vec6 raw;
    raw << 0.2 * g_s, cfg.handle_com_m.cross(0.2 * g_s);
    const Vec6 out = est.update(k * 1e-3, sampleAt(k * 1e-3, raw), sensor, sensor.p + Vec3(0, 0, 0.1), 1e-3);
    EXPECT_LT(out.norm(), 1e-9);
  }
}

TEST(WrenchEstimator, SensorToWorldAboutTheTcpHandComputedCase) {
  WrenchEstimatorConfig cfg = noFilterConfig();
  cfg.handle_mass_kg = 0.0;
  WrenchEstimator est(cfg);
  // Sensor rotated +90 deg about world z, 0.1 m in +x from the tcp; 10 N along sensor x.
  Pose sensor;
  sensor.q = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()));
  sensor.p = Vec3(1.1, 0.0, 1.0);
  const Vec3 tcp(1.0, 0.0, 1.0);
  Vec6 raw;
  raw << 10, 0, 0, 0, 0, 0.5;
  const Vec6 out = est.update(0.0, sampleAt(0.0, raw), sensor, tcp, 1e-3);
  // f_0 = Rz(90) (10, 0, 0) = (0, 10, 0); m_0 = Rz(90)(0,0,0.5) + (0.1,0,0) x (0,10,0) = (0,0,1.5)
  Vec6 expected;
  expected << 0, 10, 0, 0, 0, 1.5;
  EXPECT_LT((out - expected).norm(), 1e-12);
}

TEST(WrenchEstimator, DeadbandIsContinuousAtTheThreshold) {
  const double delta = 1.5;
  double prev = 0.0;
  for (double f = 0.0; f < 3.0; f += 1e-4) {
    const double out = normDeadband(Vec3(f, 0, 0), delta).norm();
    EXPECT_LE(std::abs(out - prev), 1e-4 + 1e-12);
    EXPECT_NEAR(out, f <= delta ? 0.0 : f - delta, 1e-12);
    prev = out;
  }
  // isotropic: the same norm in any direction gives the same output norm
  EXPECT_NEAR(normDeadband(Vec3(2, 2, 1), delta).norm(), 3.0 - delta, 1e-12);
}

TEST(WrenchEstimator, TareRemovesAnOffsetWithoutAJump) {
  WrenchEstimatorConfig cfg = noFilterConfig();
  cfg.handle_mass_kg = 0.0;
  cfg.tare_ramp_s = 0.5;
  WrenchEstimator est(cfg);
  Pose sensor;
  Vec6 raw;
  raw << 4.0, -2.0, 1.0, 0.1, 0.0, -0.2;  // a drifted offset
  double prev = 0.0;
  Vec6 out;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * 1e-3;
    if (k == 100) est.tare(t);
    out = est.update(t, sampleAt(t, raw), sensor, sensor.p, 1e-3);
    if (k > 0) {
      EXPECT_LE(std::abs(out(0) - prev), 4.0 / 500 + 1e-12) << k;  // ramped over 500 ticks
    }
    prev = out(0);
  }
  EXPECT_LT(out.norm(), 1e-12);
}

TEST(WrenchEstimator, FaultsOnNonFiniteSaturatedStaleAndInvalidSamples) {
  WrenchEstimator est(WrenchEstimatorConfig{});
  Pose sensor;
  Vec6 ok = Vec6::Zero();
  ok(2) = -0.2 * 9.81;
  EXPECT_EQ((est.update(0.0, sampleAt(0.0, ok), sensor, sensor.p, 1e-3), est.faults()), kFaultNone);
  Vec6 nan = ok;
  nan(1) = std::nan("");
  EXPECT_TRUE(est.update(0.001, sampleAt(0.001, nan), sensor, sensor.p, 1e-3).isZero());
  EXPECT_EQ(est.faults(), kFaultNonFinite);
  Vec6 sat = ok;
  sat(0) = 300.0;
  est.update(0.002, sampleAt(0.002, sat), sensor, sensor.p, 1e-3);
  EXPECT_EQ(est.faults(), kFaultSaturated);
  Vec6 sat_torque = ok;
  sat_torque(4) = -31.0;
  est.update(0.003, sampleAt(0.003, sat_torque), sensor, sensor.p, 1e-3);
  EXPECT_EQ(est.faults(), kFaultSaturated);
  // stale: the same stamp for longer than the 10 ms timeout
  est.update(0.004, sampleAt(0.004, ok), sensor, sensor.p, 1e-3);
  EXPECT_EQ(est.faults(), kFaultNone);
  est.update(0.010, sampleAt(0.004, ok), sensor, sensor.p, 1e-3);
  EXPECT_EQ(est.faults(), kFaultNone);
  est.update(0.0145, sampleAt(0.004, ok), sensor, sensor.p, 1e-3);
  EXPECT_EQ(est.faults(), kFaultStale);
  FtSample invalid = sampleAt(0.015, ok);
  invalid.valid = false;
  est.update(0.015, invalid, sensor, sensor.p, 1e-3);
  EXPECT_EQ(est.faults(), kFaultInvalid);
}

}  // namespace
}  // namespace mocaman
