// Each reflex of the Panda's firmware model trips on exactly its condition, with libfranka's name
// and Franka's published limit (a value just inside passes, just outside trips).
#include <gtest/gtest.h>

#include "sim/safety/franka_reflexes.h"

namespace mocaman {
namespace {

FirmwareInputs quiet() {
  FirmwareInputs in;
  in.q << 0, 0, 0, -1.5, 0, 1.5, 0;
  in.dq.setZero();
  in.tau_d.setConstant(1.0);
  in.tau_d_prev.setConstant(1.0);
  in.tau_ext.setZero();
  in.f_ext.setZero();
  in.tcp_v.setZero();
  in.tcp_w.setZero();
  return in;
}

std::string trips(const FirmwareInputs& in, const SafetyConfig& c = {}) {
  const Reflex r = checkReflexes(c, in);
  return r.tripped ? r.text() : "none";
}

TEST(FrankaReflexes, QuietRobotTripsNothing) { EXPECT_EQ(trips(quiet()), "none"); }

TEST(FrankaReflexes, JointPositionLimitsAreFrankasPublishedOnes) {
  FirmwareInputs in = quiet();
  in.q(3) = -0.0698 + 1e-6;  // joint 4's upper limit, just beyond
  EXPECT_EQ(trips(in), "joint_position_limits_violation (joint 4)");
  in.q(3) = -0.0698 - 1e-6;  // just inside
  EXPECT_EQ(trips(in), "none");
  in = quiet();
  in.q(5) = -0.0175 - 1e-6;  // joint 6 lower limit
  EXPECT_EQ(trips(in), "joint_position_limits_violation (joint 6)");
}

TEST(FrankaReflexes, JointVelocityLimits) {
  FirmwareInputs in = quiet();
  in.dq(1) = 2.175 - 1e-6;
  EXPECT_EQ(trips(in), "none");
  in.dq(1) = -(2.175 + 1e-6);
  EXPECT_EQ(trips(in), "joint_velocity_violation (joint 2)");
  in = quiet();
  in.dq(6) = 2.6;  // joints 5-7 allow 2.61
  EXPECT_EQ(trips(in), "none");
}

TEST(FrankaReflexes, CartesianSpeedTorqueRateAndRange) {
  FirmwareInputs in = quiet();
  in.tcp_v = Vec3(1.0, 1.0, 1.0);  // 1.73 m/s > 1.7
  EXPECT_EQ(trips(in), "cartesian_velocity_violation (translation)");
  in = quiet();
  in.tau_d(2) = in.tau_d_prev(2) + 1.0 + 1e-6;  // 1000 Nm/s at 1 kHz
  EXPECT_EQ(trips(in), "controller_torque_discontinuity (joint 3)");
  in.tau_d(2) = in.tau_d_prev(2) + 1.0;
  EXPECT_EQ(trips(in), "none");
  in = quiet();
  in.tau_d(4) = in.tau_d_prev(4) = 12.5;
  EXPECT_EQ(trips(in), "tau_j_range_violation (joint 5)");
}

TEST(FrankaReflexes, CollisionThresholdsAsSetCollisionBehaviourTakesThem) {
  SafetyConfig c;
  FirmwareInputs in = quiet();
  in.f_ext(2) = -99.0;
  EXPECT_EQ(trips(in, c), "none");
  in.f_ext(2) = -101.0;
  EXPECT_EQ(trips(in, c), "cartesian_reflex (fz)");
  c.cartesian_force_upper[2] = 150.0;
  EXPECT_EQ(trips(in, c), "none");
  in = quiet();
  in.tau_ext(0) = 100.5;
  EXPECT_EQ(trips(in, c), "joint_reflex (joint 1)");
}

TEST(FrankaReflexes, SelfCollisionAndCommunication) {
  FirmwareInputs in = quiet();
  in.self_collision = true;
  EXPECT_EQ(trips(in), "self_collision_avoidance_violation");
  in = quiet();
  in.lost_commands = 19;
  EXPECT_EQ(trips(in), "none");
  in.lost_commands = 20;
  EXPECT_EQ(trips(in), "communication_constraints_violation (20 lost commands)");
}

}  // namespace
}  // namespace mocaman
