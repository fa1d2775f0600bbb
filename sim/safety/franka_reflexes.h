// FrankaReflexes: the Panda's own safety layer, as its firmware runs it below the user's torque
// loop (the robot's, not the controller's, so it lives on the simulation side). Each check is a
// libfranka error condition that aborts a torque control loop, named as `franka/errors.h` names
// it, with Franka's published numbers:
//   joint_position_limits_violation   q outside [q_min, q_max]
//   joint_velocity_violation          |dq| > dq_max (2.175 rad/s joints 1-4, 2.61 joints 5-7)
//   cartesian_velocity_violation      tcp speed > 1.7 m/s or 2.5 rad/s
//   controller_torque_discontinuity   |tau_d(k) - tau_d(k-1)| > 1000 Nm/s x 1 ms
//   tau_j_range_violation             |tau_d| > tau_max (87 / 12 Nm)
//   joint_reflex                      |tau_ext,i| > the upper joint collision threshold
//   cartesian_reflex                  |F_ext,k| > the upper Cartesian collision threshold
//   self_collision_avoidance_violation two robot bodies in contact
//   communication_constraints_violation 20 or more consecutive lost commands
// Collision thresholds are what `Robot::setCollisionBehavior` takes (upper torque per joint,
// upper force/moment per Cartesian axis); the defaults are libfranka's force-control examples'
// (100 Nm, 100 N/Nm): the worker's own push on the handle is an external force to the Panda, so
// the stricter 20 N of the motion examples would stop every guided walk. External torques and the
// external wrench at the tcp are those a perfect estimator would report: contacts on the robot
// (and on the held tool) plus the worker's wrench on the handle. Not modelled: the motion
// generators' errors, power_limit_violation, instability_detected, cartesian_position_limits.
#pragma once
#include <array>
#include <string>

#include "controller/eigen_types.h"

namespace mocaman {

enum class ReflexAction { kAbort, kLog };

struct SafetyConfig {
  ReflexAction on_reflex = ReflexAction::kAbort;
  std::array<double, kArmDof> q_min_rad = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  std::array<double, kArmDof> q_max_rad = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  std::array<double, kArmDof> dq_max_radps = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  std::array<double, kArmDof> tau_max_Nm = {87, 87, 87, 87, 12, 12, 12};
  double dtau_max_Nm_per_s = 1000.0;
  double cartesian_speed_max_mps = 1.7;
  double cartesian_angular_speed_max_radps = 2.5;
  std::array<double, kArmDof> joint_torque_upper_Nm = {100, 100, 100, 100, 100, 100, 100};
  std::array<double, 6> cartesian_force_upper = {100, 100, 100, 100, 100, 100};  // N (x3), Nm (x3)
  int max_lost_commands = 20;
  double brake_settle_s = 0.3;  // simulated after an aborting reflex: the arm held on its brakes
};

// What the firmware sees on one tick.
struct FirmwareInputs {
  Vec7 q, dq;
  // The commanded torques of this and the last tick. Gravity is included (MuJoCo does not add it as
  // Franka does), and the controller rate-limits exactly this total.
  Vec7 tau_d, tau_d_prev;
  Vec7 tau_ext;  // external joint torques
  Vec6 f_ext;    // external wrench at the tcp (world frame)
  Vec3 tcp_v, tcp_w;
  bool self_collision = false;
  int lost_commands = 0;  // consecutive
  double dt = 0.001;
};

struct Reflex {
  bool tripped = false;
  std::string name;    // libfranka's error name
  std::string detail;  // e.g. "joint 4", "fz"
  std::string text() const { return name + (detail.empty() ? "" : " (" + detail + ")"); }
};

// The first condition that trips, in the order above (none: tripped == false).
Reflex checkReflexes(const SafetyConfig& cfg, const FirmwareInputs& in);

}  // namespace mocaman
