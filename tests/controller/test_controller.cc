// MocaManController as a whole, open loop: button semantics end to end, bumpless switches under
// the torque-rate limit, and the safe hold on F/T faults.
#include <gtest/gtest.h>

#include "controller/so3.h"
#include "tests/support/controller_rig.h"

namespace mocaman {
namespace {

TEST(Controller, AtRestItHoldsTheArmWithGravityTorquesAndNoBaseMotion) {
  test::ControllerRig rig;
  rig.run(200);
  Vec7 g;
  rig.ctrl->model().armGravity(rig.state.q_rad, 0.0, g);
  EXPECT_LT((rig.cmd.tau_Nm - g).norm(), 1e-6);
  EXPECT_LT(rig.cmd.base_twist_body.norm(), 1e-9);
  EXPECT_FALSE(rig.ctrl->status().admittance_on);
}

TEST(Controller, PushWithAdmittanceOnMovesTheReferenceAlongThePush) {
  test::ControllerRig rig;
  rig.press(1);
  EXPECT_TRUE(rig.ctrl->status().admittance_on);
  const Vec3 start = rig.ctrl->status().x_d.p;
  rig.human_force_world = Vec3(0, 10, 0);
  rig.run(1000);
  const Vec3 moved = rig.ctrl->status().x_d.p - start;
  EXPECT_GT(moved.y(), 0.05);  // medium behaviour: 10 N / 70 Ns/m ~ 0.14 m/s
  EXPECT_LT(std::abs(moved.x()) + std::abs(moved.z()), 1e-3 * moved.y());
  EXPECT_GT(rig.ctrl->status().wrench_world.y(), 8.0);
}

TEST(Controller, ModeSwitchesNeverStepTheTorqueBeyondTheRateLimit) {
  test::ControllerRig rig;
  rig.press(1);
  rig.human_force_world = Vec3(15, -5, 3);  // keeps the impedance error, so H matters
  rig.run(500);
  Vec7 prev = rig.cmd.tau_Nm;
  double max_step = 0.0;
  for (int button : {4, 2, 3, 4, 2, 1}) {
    rig.pins[button - 1] = true;
    for (int k = 0; k < 300; ++k) {
      if (k == 100) rig.pins[button - 1] = false;
      rig.step();
      max_step = std::max(max_step, (rig.cmd.tau_Nm - prev).cwiseAbs().maxCoeff());
      prev = rig.cmd.tau_Nm;
    }
  }
  EXPECT_LE(max_step, 1.0 + 1e-9);
  EXPECT_GT(max_step, 1e-3);  // the torques did change
}

// Largest per-tick torque change around a priority switch, without the rate limit.
double maxTorqueStepAroundPrioritySwitch(double ramp_s) {
  test::ControllerRig rig;
  rig.cfg.torque.rate_limit_Nm_per_s = 1e9;  // measure what the ramps alone do
  rig.cfg.modes.ramp_s = ramp_s;
  rig.init();
  rig.press(1);
  rig.human_force_world = Vec3(15, -5, 3);
  rig.run(500);
  Vec7 prev = rig.cmd.tau_Nm;
  double max_step = 0.0;
  rig.pins[3] = true;
  for (int k = 0; k < 800; ++k) {
    if (k == 100) rig.pins[3] = false;
    rig.step();
    max_step = std::max(max_step, (rig.cmd.tau_Nm - prev).cwiseAbs().maxCoeff());
    prev = rig.cmd.tau_Nm;
  }
  EXPECT_DOUBLE_EQ(rig.ctrl->status().eta_base, 1.0);
  return max_step;
}

TEST(Controller, RampedPrioritySwitchIsSmoothEvenBeforeTheRateLimit) {
  const double stepped = maxTorqueStepAroundPrioritySwitch(0.0);
  const double ramped = maxTorqueStepAroundPrioritySwitch(0.5);
  std::printf("max torque step at a priority switch: %.3f Nm stepped, %.3f Nm ramped over 0.5 s\n", stepped, ramped);
  EXPECT_GT(stepped, 2.0);  // H enters tau as H^-2: a bare switch is a torque step
  EXPECT_LT(ramped, 0.1 * stepped);
}

TEST(Controller, OptionalHeadingHoldTurnsTheBaseBackWithoutAnEndEffectorForce) {
  auto yawTorque = [](double k_yaw) {
    test::ControllerRig rig;
    rig.cfg.nullspace.base_yaw_stiffness_Nm_per_rad = k_yaw;
    rig.init();
    rig.press(1);                  // heading taken at admittance-on: 0 (a parked base takes no torque)
    rig.state.base_pose(2) = 0.2;  // odometry: the base has turned
    rig.run(1);
    return rig.ctrl->status().tau_base_vir(2);
  };
  const double free = yawTorque(0.0), held = yawTorque(50.0);
  EXPECT_LT(held, free - 1.0);  // a restoring virtual torque on the base yaw
}

// tau_m^ext = J_b^T f_m: with the same inputs, the base's torque differs by exactly
// (f_x, f_y, m_z + ((p_tcp - p_base) x f)_z) between the law with and without the term.
TEST(Controller, BaseExternalTorqueIsTheHumanWrenchThroughTheBaseJacobian) {
  auto baseTorque = [](bool with_ext, Vec6* f_m, Vec3* tcp) {
    test::ControllerRig rig;
    rig.cfg.law.base_external_torque = with_ext;
    rig.state.base_pose << 0.3, -0.2, 0.4;
    rig.init();
    rig.press(1);
    rig.run(600);  // past the base's un-parking ramp
    rig.human_force_world = Vec3(12, -7, 4);
    rig.force_at_grip = true;
    rig.run(50);
    *f_m = rig.ctrl->status().wrench_world;
    *tcp = rig.ctrl->status().x.p;
    return rig.ctrl->status().tau_base_vir;
  };
  Vec6 f;
  Vec3 tcp;
  const Vec3 without = baseTorque(false, &f, &tcp);
  const Vec3 with = baseTorque(true, &f, &tcp);
  const Vec3 r = tcp - Vec3(0.3, -0.2, 0);
  const Vec3 expected(f(0), f(1), f(5) + r.x() * f(1) - r.y() * f(0));
  EXPECT_GT(f.head<3>().norm(), 10.0);
  EXPECT_LT((with - without - expected).norm(), 1e-9 * (1 + expected.norm()));
}

TEST(Controller, AdmittanceOffParksTheBase) {
  test::ControllerRig rig;
  rig.human_force_world = Vec3(0, 10, 0);
  rig.run(500);
  EXPECT_EQ(rig.ctrl->status().tau_base_vir.norm(), 0.0);
  EXPECT_EQ(rig.cmd.base_twist_body.norm(), 0.0);
}

// Grip reference: a pure force at the grip moves the admittance's reference without turning it,
// and the tcp setpoint moves rigidly with it; the paper's tcp reference turns it (r x f).
TEST(Controller, GripReferenceTurnsAPureForceAtTheGripIntoPureTranslation) {
  auto turn = [](AdmittanceReference ref, Vec3* moved) {
    test::ControllerRig rig;
    rig.cfg.law.admittance_reference = ref;
    rig.init();
    rig.press(1);
    const Pose x0 = rig.ctrl->status().x_d;
    rig.human_force_world = Vec3(20, 0, 0);
    rig.force_at_grip = true;
    rig.run(500);
    const Pose& x = rig.ctrl->status().x_d;
    *moved = x.p - x0.p;
    return quatLog(x.q * x0.q.conjugate()).norm();
  };
  Vec3 moved_grip, moved_tcp;
  const double grip = turn(AdmittanceReference::kGrip, &moved_grip);
  const double tcp = turn(AdmittanceReference::kTcp, &moved_tcp);
  EXPECT_GT(tcp, 0.05);
  EXPECT_LT(grip, 1e-3 * tcp);  // what remains is the deadband-filtered moment of sensor noise: none here
  EXPECT_GT(moved_grip.x(), 0.05);
  EXPECT_LT(moved_grip.tail<2>().norm(), 1e-3 * moved_grip.x());
}

TEST(Controller, NanSampleSwitchesAdmittanceOffAndHoldsThePose) {
  test::ControllerRig rig;
  rig.press(1);
  rig.human_force_world = Vec3(0, 10, 0);
  rig.run(500);
  ASSERT_GT((rig.ctrl->status().x_d.p - rig.ctrl->status().x.p).norm(), 0.01);
  // one NaN sample
  rig.state.time_s = rig.time();
  rig.ft.wrench = rig.sensorReading();
  rig.ft.wrench(0) = std::nan("");
  rig.ft.stamp_s = rig.time();
  rig.ctrl->update(rig.time(), rig.state, rig.ft, nullptr);
  ++rig.tick;
  const ControllerStatus& st = rig.ctrl->status();
  EXPECT_EQ(st.faults, kFaultNonFinite);
  EXPECT_EQ(st.fault_events, 1u);
  EXPECT_FALSE(st.admittance_on);
  EXPECT_LT((st.x_d.p - st.x.p).norm(), 1e-12);  // hold the current pose
  // good samples again: still off, the reference stays put while the human keeps pushing
  rig.run(500);
  EXPECT_EQ(rig.ctrl->status().faults, kFaultNone);
  EXPECT_FALSE(rig.ctrl->status().admittance_on);
  EXPECT_LT((rig.ctrl->status().x_d.p - st.x.p).norm(), 1e-12);
}

TEST(Controller, SaturatedAndStaleSamplesAreFaultsToo) {
  test::ControllerRig rig;
  rig.press(1);
  rig.human_force_world = Vec3(600, 0, 0);  // beyond the 300 N range on some axis
  rig.run(10);
  EXPECT_EQ(rig.ctrl->status().faults, kFaultSaturated);
  EXPECT_FALSE(rig.ctrl->status().admittance_on);

  test::ControllerRig stale;
  stale.run(10);
  const FtSample frozen = stale.ft;
  for (int k = 0; k < 30; ++k) stale.ctrl->update(stale.time() + k * 1e-3, stale.state, frozen, nullptr);
  EXPECT_EQ(stale.ctrl->status().faults, kFaultStale);
}

}  // namespace
}  // namespace mocaman
