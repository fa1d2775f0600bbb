// The plain messages between the robot's drivers (or the simulator) and the controller, exactly
// what a hardware driver would deliver and accept. Units: SI, angles in rad.
#pragma once
#include <array>
#include <cstdint>

#include "controller/admittance_stabilizer.h"
#include "controller/eigen_types.h"

namespace mocaman {

// What the drivers report every 1 ms.
struct RobotState {
  double time_s = 0.0;
  // Base odometry (updated by the platform at 50 Hz): pose in the odometry frame, body-frame
  // twist, and the time of that sample.
  Vec3 base_pose = Vec3::Zero();        // x_m, y_m, yaw_rad
  Vec3 base_twist_body = Vec3::Zero();  // vx_mps, vy_mps, wz_radps
  double base_stamp_s = 0.0;
  // Panda joint encoders.
  Vec7 q_rad = Vec7::Zero();
  Vec7 qd_radps = Vec7::Zero();
  double gripper_opening_m = 0.0;
};

// One raw sample of the flange F/T sensor: the wrench the handle exerts on the sensor, in the
// sensor frame (force N; moment Nm about the sensor origin).
struct FtSample {
  Vec6 wrench = Vec6::Zero();
  double stamp_s = 0.0;
  bool valid = true;
};

// The button board's message: the paper's 4-element array, one state per button.
struct ButtonMsg {
  std::array<int32_t, 4> data{};
  uint32_t seq = 0;
  double stamp_s = 0.0;
};

// What the controller sends every 1 ms.
struct Command {
  Vec7 tau_Nm = Vec7::Zero();           // arm joint torques (gravity and Coriolis included)
  Vec3 base_twist_body = Vec3::Zero();  // vx_mps, vy_mps, wz_radps; a new value every 20 ms
  bool base_twist_new = false;          // true on the ticks where the 50 Hz loop produced it
  bool gripper_close = false;
};

enum class Priority : int { kManipulation = 0, kLocomotion = 1 };

enum FaultBits : uint32_t {
  kFaultNone = 0,
  kFaultNonFinite = 1u << 0,      // NaN/Inf in the F/T sample
  kFaultSaturated = 1u << 1,      // a channel at or beyond the sensor's range
  kFaultStale = 1u << 2,          // no new F/T sample within the timeout
  kFaultInvalid = 1u << 3,        // the driver flagged the sample invalid
  kFaultOdometryStale = 1u << 4,  // no base odometry sample within the timeout: the base is parked
};

// For logging: modes, the active profile and the controller's internals of this tick.
struct ControllerStatus {
  bool admittance_on = false;
  int behaviour = 1;  // 0 low, 1 medium, 2 high admittance
  Priority priority = Priority::kManipulation;
  bool gripper_closed = false;
  double eta_base = 5.0, eta_arm = 1.0;  // weights after ramping
  double payload_fraction = 0.0;
  uint32_t faults = kFaultNone;      // active now
  uint32_t fault_events = 0;         // onsets so far
  uint32_t ignored_messages = 0;     // duplicate or out-of-order button messages
  Vec6 wrench_world = Vec6::Zero();  // estimated human wrench about the tcp, world frame
  Pose x;                            // tcp pose
  Pose x_d;                          // admittance reference
  Vec6 xd_d = Vec6::Zero();
  Vec3 tau_base_vir = Vec3::Zero();
  StabilizerState stabilizer;  // added damping, observer energy or tank level, instability index
};

}  // namespace mocaman
