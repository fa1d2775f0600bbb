// World: owns the MuJoCo model and data of one run and plays the robot's drivers. It reads
// RobotState (joint encoders every step; base odometry sampled at 50 Hz) and FtSample (the force
// sensor converted from MuJoCo's parent-on-child reading to a flange sensor's tool-on-sensor
// convention (docs/modelling.md), with seeded Gaussian noise, a bias and the sensor's range), and it
// applies Command: arm torques every step, the base twist through the platform's 50 Hz loop
// (zero-order hold, a delay of whole periods, then the velocity actuators' PI loop), and the
// gripper with its grasp (grasp.h). It knows no task. Names are resolved once here.
//
// Without a robot (WorldConfig::robot false, a scenario's `robot: none`): the scene holds no MOCA,
// and the worker (sim/human/worker.h) holds the carried tool (WorldConfig::carried_body, a body
// with a free joint) at its grip from the start: its mass is a payload at the worker's grip
// (sim/human/worker_scene.h), the tool itself is placed where the hand is after every step, at
// the orientation the worker's wrist holds it at (holdCarried), without contacts. The robot's
// quantities then read as the worker's: the base is the worker's trunk (x, y, yaw: walk steps
// walk the worker), the tcp and the handle's grip are the worker's grip, the arm's joints, the
// sensor and the command are zero (world_alone.cc).
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "controller/types.h"
#include "sim/noise/normal_stream.h"
#include "sim/world/grasp.h"
#include "sim/world/mj_handles.h"

namespace mocaman {

struct FtSensorModel {
  double noise_force_N = 0.1;  // standard deviation per axis
  double noise_torque_Nm = 0.005;
  Vec3 bias_force_N = Vec3::Zero();
  Vec3 bias_torque_Nm = Vec3::Zero();
  double range_force_N = 300.0;  // the reading clips here, per axis
  double range_torque_Nm = 30.0;
};

struct WorldConfig {
  std::string model_path;
  std::string keyframe = "start";
  uint64_t seed = 1;
  FtSensorModel ft;
  double odometry_rate_hz = 50.0;
  int base_delay_periods = 1;  // compute/communication delay of the base command
  // The platform's wheel drives are PI velocity loops: the velocity actuators (kv) are the P part,
  // this the integral time (0: P only). Without it a standing base creeps under a steady push.
  double base_integral_time_s = 0.2;
  GraspConfig grasp;
  bool robot = true;             // false: the worker alone (see above)
  std::string carried_body;      // without a robot: the tool the worker holds
  double carried_mass_kg = 0.0;  // its mass (the payload at the worker's grip), checked against the body's
};

// What happened in the world this step, for the event log.
using WorldEvents = GraspEvents;

class World {
 public:
  explicit World(const WorldConfig& config);
  // Starts from an already compiled model (sweeps compile once), copied for this run.
  World(const WorldConfig& config, const mjModel* compiled);

  const mjModel* model() const { return m_; }
  mjData* data() { return d_.get(); }
  const mjData* data() const { return d_.get(); }
  double time() const { return d_->time; }

  RobotState readState();
  FtSample readFt();
  WorldEvents applyCommand(const Command& cmd);
  // Human wrench on the handle: force [N] and moment [Nm] about the handle's grip point (world).
  void setHandleWrench(const Vec3& force, const Vec3& moment_about_grip);
  // One physics step. A MuJoCo error inside it (mujoco_guard.h) ends the step; physicsError()
  // then holds its message and the world must not be stepped again.
  void step();
  const std::string& physicsError() const { return physics_error_; }

  // Driver faults (sim/faults): odometry samples stop; the base command path gets longer.
  void setOdometryFrozen(bool frozen) { odometry_frozen_ = frozen; }
  void setExtraBaseDelay(int periods) { extra_delay_periods_ = periods; }
  // The Panda's brakes after a reflex: arm joints held up to the brakes' holding torque, arm
  // torques off, the base commanded to stand.
  void engageArmBrakes();
  bool armBraked() const { return braked_; }
  bool hasRobot() const { return cfg_.robot; }

  // Poses and quantities the human, the painter and the logger observe.
  Pose sitePose(int site) const;
  int site(const std::string& name) const { return mjIdOrThrow(m_, mjOBJ_SITE, name); }
  Pose handleGrip() const { return cfg_.robot ? sitePose(site_handle_grip_) : carriedPose(); }
  Pose tcp() const { return sitePose(site_tcp_); }
  Vec3 tcpPosition() const { return Eigen::Map<const Vec3>(d_->site_xpos + 3 * site_tcp_); }  // no rotation
  Vec6 handleGripVelocity() const;  // world-frame (v; w) of the grip point
  Vec3 tcpVelocity() const;         // world-frame linear velocity of the tcp
  Vec6 tcpTwist() const;            // world-frame (v; w) of the tcp
  Vec3 basePose() const;            // true x, y, yaw
  Vec7 armQ() const;
  Vec7 armQd() const;
  bool grasped() const { return grasp_ ? grasp_->holding() : true; }  // without a robot the worker holds it
  const Grasp& grasp() const { return *grasp_; }
  // Without a robot: the orientation the worker's wrist holds the carried tool at (from the next
  // step on; until the worker sets it, the keyframe's).
  void holdCarried(const Eigen::Quaterniond& q) { carried_q_ = q; }
  double fingerOpening() const { return cfg_.robot ? d_->qpos[qadr_finger_] : 0.0; }
  Vec6 trueSensorWrench() const;  // noise-free tool-on-sensor wrench, sensor frame

  // Joint position ranges of the arm [rad] (from the MJCF), for limit checks.
  const std::array<double, 7>& armLower() const { return arm_lo_; }
  const std::array<double, 7>& armUpper() const { return arm_hi_; }

 private:
  void resolve();
  void reset();
  // Without a robot (world_alone.cc): the worker's trunk and grip, the carried tool.
  void resolveAlone();
  Vec3 trunkPose() const;
  Pose carriedPose() const;
  void placeCarried();

  WorldConfig cfg_;
  std::string physics_error_;
  // A private model: the grasp toggles m->eq_active (MuJoCo 2.2.2 has no mjData::eq_active), so
  // runs sharing a compiled model each work on their own copy of it.
  MjModelPtr model_;
  mjModel* m_ = nullptr;
  MjDataPtr d_;
  NormalStream ft_noise_;  // unit normals for the F/T sensor's noise, drawn ahead

  int qadr_base_[3], vadr_base_[3], qadr_arm_[7], vadr_arm_[7], qadr_finger_;
  int act_base_[3], act_arm_[7], act_gripper_;
  int sensor_force_adr_, sensor_torque_adr_;
  int site_tcp_, site_ft_, site_handle_grip_;
  int body_handle_;
  int trunk_mocap_ = -1, carried_body_ = -1, carried_qpos_ = -1, carried_dof_ = -1;  // without a robot
  Eigen::Quaterniond carried_q_ = Eigen::Quaterniond::Identity();
  std::unique_ptr<Grasp> grasp_;
  std::array<double, 7> arm_lo_{}, arm_hi_{};

  // Odometry (50 Hz samples) and the platform's command path.
  int steps_per_period_ = 20;
  long step_count_ = 0;
  Vec3 odom_pose_ = Vec3::Zero(), odom_twist_ = Vec3::Zero();
  double odom_stamp_ = 0.0;
  static constexpr int kMaxDelayPeriods = 16;
  std::array<Vec3, kMaxDelayPeriods + 1> base_queue_{};  // body-frame twists waiting out the delay
  int base_queue_head_ = 0;
  Vec3 base_twist_active_ = Vec3::Zero();
  Vec3 base_twist_latest_ = Vec3::Zero();
  Vec3 base_integral_ = Vec3::Zero();        // integral of the world-frame velocity error [m, m, rad]
  Vec3 base_integral_limit_ = Vec3::Zero();  // its anti-windup bound per axis, from the drive's force range
  bool odometry_frozen_ = false, braked_ = false;
  int extra_delay_periods_ = 0;  // injected by a fault, on top of the configured delay
};

}  // namespace mocaman
