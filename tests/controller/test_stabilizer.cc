// The admittance stabilisers on the 1-DoF model of the coupled loop (docs/stability.md): worker's
// hand (mass, stiffness, damping about a still target) on the handle, the tcp as a mass on the
// impedance spring toward the admittance reference, the admittance driven by the hand's force.
// With the paper's medium behaviour and a co-contracted hand (2000 N/m) the loop oscillates at
// ~1.5 Hz; every stabiliser must end the oscillation, the tank must never run dry, and switching
// behaviours (ramped damping) with the tank in place must stay passive on random forces.
#include <gtest/gtest.h>

#include <random>

#include "controller/admittance.h"
#include "controller/admittance_stabilizer.h"
#include "controller/band_power.h"

namespace mocaman {
namespace {

constexpr double kT = 0.001;

struct LoopResult {
  double late_band_rms_N = 0.0;  // 0.5-5 Hz hand force over the last 5 s
  double min_energy_J = 1e9, max_extra = 0.0;
  double min_port_energy_J = 0.0;  // the worker's net work on the robot, at its lowest
};

// The linear model of docs/stability.md: the hand a spring-damper (k_h, 0.3 of critical on 1.5 kg)
// on the handle, the tcp a 3 kg mass on the impedance (K 1000 N/m, D 80 N s/m on the absolute
// velocity: the paper's form) toward the admittance reference, the admittance (5 kg, D_d) driven
// by the hand's force. Its eigenvalues: unstable at 1.5-1.8 Hz for D_d below ~15 N s/m.
LoopResult coupledLoop(StabilizerKind kind, double k_h, double D_d, double seconds = 30.0,
                       std::mt19937* noise = nullptr) {
  const double m_r = 3.0, K = 1000.0, Dimp = 80.0, d_h = 2.0 * 0.3 * std::sqrt(k_h * 1.5);
  AdmittanceGains g;
  g.inertia << 5, 5, 5, 0.5, 0.5, 0.5;
  g.damping << D_d, D_d, D_d, 0.1 * D_d, 0.1 * D_d, 0.1 * D_d;
  StabilizerConfig cfg;
  cfg.kind = kind;
  AdmittanceStabilizer stab(cfg, kT);
  Admittance adm;
  adm.reset(Pose{});
  double x = 0, v = 0, port = 0;
  BandForceRms late(kT);
  LoopResult r;
  std::normal_distribution<double> n01(0.0, 1.0);
  for (long k = 0; k < static_cast<long>(seconds / kT); ++k) {
    const double t = static_cast<double>(k) * kT;
    const double target = t < 1.0 ? 0.0 : 0.02;  // the worker moves the hand 2 cm: the step excites the mode
    const double f_h = k_h * (target - x) - d_h * v + (noise ? 5.0 * n01(*noise) : 0.0);
    Vec6 f = Vec6::Zero(), tw = Vec6::Zero();
    f(0) = f_h, tw(0) = v;
    AdmittanceGains gk = g;
    gk.damping += stab.update(f, tw, adm.twist(), g);
    adm.step(f, gk, kT);
    const double F = K * (adm.pose().p.x() - x) - Dimp * v + f_h;
    v += kT * F / m_r, x += kT * v;
    if (!std::isfinite(x) || std::abs(x) > 10.0) return {1e9, r.min_energy_J, r.max_extra, -1e9};
    if (t > seconds - 5.0) late.add(Vec3(f_h, 0, 0));
    port += f_h * v * kT;
    r.min_port_energy_J = std::min(r.min_port_energy_J, port);
    r.min_energy_J = std::min(r.min_energy_J, stab.state().energy_J);
    r.max_extra = std::max(r.max_extra, stab.state().extra_damping_Ns_per_m);
  }
  r.late_band_rms_N = late.rms();
  return r;
}

TEST(Stabilizer, TheLinearModelsBoundaryWithoutAStabilizer) {
  // A light admittance (5 N s/m) with a co-contracted hand grows (eigenvalue +1.14/s at 1.83 Hz);
  // with 40 N s/m it is stable (-2.35/s), as the eigenvalues of docs/stability.md say.
  EXPECT_GT(coupledLoop(StabilizerKind::kNone, 2000.0, 5.0).late_band_rms_N, 10.0);
  EXPECT_LT(coupledLoop(StabilizerKind::kNone, 2000.0, 40.0).late_band_rms_N, 0.01);
  // Unstable, the robot gives the worker back far more energy than it received.
  EXPECT_LT(coupledLoop(StabilizerKind::kNone, 2000.0, 5.0, 10.0).min_port_energy_J, -5.0);
}

TEST(Stabilizer, EachStabilizerEndsTheOscillation) {
  for (StabilizerKind k :
       {StabilizerKind::kPassivityObserver, StabilizerKind::kEnergyTank, StabilizerKind::kVariableDamping}) {
    SCOPED_TRACE(stabilizerName(k));
    const LoopResult r = coupledLoop(k, 2000.0, 5.0);
    EXPECT_LT(r.late_band_rms_N, 0.5);
    EXPECT_GT(r.max_extra, 0.0);  // it acted
  }
}

TEST(Stabilizer, ARelaxedHandIsLeftAlone) {
  // No mode, no action: the worker keeps the paper's transparency.
  EXPECT_EQ(coupledLoop(StabilizerKind::kVariableDamping, 300.0, 40.0).max_extra, 0.0);
  EXPECT_EQ(coupledLoop(StabilizerKind::kPassivityObserver, 300.0, 40.0).max_extra, 0.0);
}

TEST(Stabilizer, TheTankNeverRunsDryAndTheObserverBoundsWhatTheRobotGivesBack) {
  std::mt19937 rng(3);
  for (double k_h : {300.0, 1000.0, 3000.0}) {
    SCOPED_TRACE(k_h);
    for (double D_d : {5.0, 40.0}) {
      EXPECT_GE(coupledLoop(StabilizerKind::kEnergyTank, k_h, D_d, 30.0, &rng).min_energy_J, 0.0) << D_d;
      // The controller acts on the admittance, not on the port itself, so the observer can dip
      // below zero by the energy of the ticks it takes to bite: a fraction of a joule.
      const LoopResult po = coupledLoop(StabilizerKind::kPassivityObserver, k_h, D_d, 30.0, &rng);
      EXPECT_GE(po.min_energy_J, -0.5) << D_d;
      EXPECT_GE(po.min_port_energy_J, -0.5) << D_d;
    }
  }
}

TEST(Stabilizer, BehaviourSwitchesWithTheTankArePassiveOnRandomInputs) {
  // The admittance alone (its port: force in, reference velocity out) through random behaviour
  // switches, each ramping the damping over 0.3 s, with the tank's damping added: the energy the
  // worker put in always covers the kinetic energy it holds (discrete: backward Euler dissipates).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  std::uniform_int_distribution<int> pick(0, 2);
  const double D[3] = {120.0, 70.0, 40.0};
  StabilizerConfig cfg;
  cfg.kind = StabilizerKind::kEnergyTank;
  AdmittanceStabilizer stab(cfg, kT);
  Admittance adm(AdmittanceLimits{100.0, 100.0});
  adm.reset(Pose{});
  double d_from = D[1], d_to = D[1], ramp_t0 = 0.0, energy_in = 0.0;
  Vec6 f = Vec6::Zero();
  for (long k = 0; k < 60000; ++k) {
    const double t = static_cast<double>(k) * kT;
    if (k % 700 == 0)
      d_from = d_from + std::min(1.0, (t - ramp_t0) / 0.3) * (d_to - d_from), d_to = D[pick(rng)], ramp_t0 = t;
    if (k % 50 == 0) f << u(rng), u(rng), u(rng), 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng);
    AdmittanceGains g;
    g.inertia << 5, 5, 5, 0.5, 0.5, 0.5;
    const double d = d_from + std::min(1.0, (t - ramp_t0) / 0.3) * (d_to - d_from);
    g.damping << d, d, d, 0.1 * d, 0.1 * d, 0.1 * d;
    g.damping += stab.update(f, adm.twist(), adm.twist(), g);
    adm.step(f, g, kT);
    energy_in += f.dot(adm.twist()) * kT;
    const double kinetic = 0.5 * (g.inertia.array() * adm.twist().array().square()).sum();
    ASSERT_GE(energy_in - kinetic, -1e-9) << "t = " << t;
    ASSERT_GE(stab.state().energy_J, 0.0) << "t = " << t;
  }
}

}  // namespace
}  // namespace mocaman
