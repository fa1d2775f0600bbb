// MocaManController as a whole, open loop: button semantics end to end, bumpless switches under
// the torque-rate limit, and the safe hold on F/T faults.
#include <gtest/gtest.h>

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
    rig.run(10);                   // heading taken at start: 0
    rig.state.base_pose(2) = 0.2;  // odometry: the base has turned
    rig.run(1);
    return rig.ctrl->status().tau_base_vir(2);
  };
  const double free = yawTorque(0.0), held = yawTorque(50.0);
  EXPECT_LT(held, free - 1.0);  // a restoring virtual torque on the base yaw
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
