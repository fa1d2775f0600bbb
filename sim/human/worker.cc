#include "sim/human/worker.h"

#include <cmath>

#include "sim/human/worker_scene.h"
#include "sim/world/mj_handles.h"
#include "sim/world/world.h"

namespace mocaman {
namespace {
// Where the shoulder stands from the grip, in the robot's heading frame: behind and to the right.
const Eigen::Vector2d kShoulderFromGrip(-0.25, -0.30);

Eigen::Quaterniond handOrientation(const mjData* d, int hand_body) {
  const mjtNum* q = d->xquat + 4 * hand_body;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}
}  // namespace

const std::vector<std::string>& workerColumnNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"worker_shoulder_flex_rad",
                                  "worker_shoulder_abd_rad",
                                  "worker_shoulder_rot_rad",
                                  "worker_elbow_flex_rad",
                                  "worker_knee_flex_r_rad",
                                  "worker_knee_flex_l_rad",
                                  "worker_shoulder_flex_Nm",
                                  "worker_shoulder_abd_Nm",
                                  "worker_shoulder_rot_Nm",
                                  "worker_elbow_flex_Nm",
                                  "worker_grip_fx_N",
                                  "worker_grip_fy_N",
                                  "worker_grip_fz_N",
                                  "worker_hand_x_m",
                                  "worker_hand_y_m",
                                  "worker_hand_z_m",
                                  "worker_shoulder_flex_pct_mvc",
                                  "worker_elbow_flex_pct_mvc",
                                  "worker_shoulder_abd_pct_mvc",
                                  "worker_shoulder_rot_pct_mvc",
                                  "worker_wrist_dev_rad",
                                  "worker_wrist_flex_rad",
                                  "worker_wrist_pro_rad",
                                  "worker_sway_lat_m",
                                  "worker_sway_z_m"};
    for (const ArmMuscle& m : armMuscles()) n.push_back(std::string("worker_") + m.name + "_act");
    n.push_back("worker_muscle_shortfall_Nm");
    return n;
  }();
  return names;
}

void appendWorkerValues(const WorkerState& w, std::vector<double>& out) {
  for (int i = 0; i < 4; ++i) out.push_back(w.q(i));
  out.push_back(w.knee_flex_r_rad), out.push_back(w.knee_flex_l_rad);
  for (int i = 0; i < 4; ++i) out.push_back(w.tau(i));
  for (int i = 0; i < 3; ++i) out.push_back(w.grip_force_N(i));
  for (int i = 0; i < 3; ++i) out.push_back(w.hand_m(i));
  out.push_back(w.shoulder_flex_pct_mvc), out.push_back(w.elbow_flex_pct_mvc);
  out.push_back(w.shoulder_abd_pct_mvc), out.push_back(w.shoulder_rot_pct_mvc);
  for (int i = 0; i < 3; ++i) out.push_back(w.wrist_rad(i));
  out.push_back(w.sway_lateral_m), out.push_back(w.sway_vertical_m);
  for (double a : w.muscle_act) out.push_back(a);
  out.push_back(w.muscle_shortfall_Nm);
}

void WorkerLoads::metrics(std::vector<std::pair<std::string, double>>& out) const {
  const char* phases[3] = {"", "locomotion.", "painting."};
  for (int p = 0; p < 3; ++p)
    for (auto [name, load] : {std::pair<const char*, const LoadStat*>{"shoulder_flex", &shoulder[p]},
                              {"elbow_flex", &elbow[p]},
                              {"shoulder_abd", &abduction[p]},
                              {"shoulder_rot", &rotation[p]}}) {
      const std::string key = std::string("worker.") + name + "_pct_mvc." + phases[p];
      out.emplace_back(key + "mean", load->mean());  // null for a phase never reached
      out.emplace_back(key + "max", load->maximum());
    }
  // The pace ratio of a phase: the progress made (in the plan's seconds) over the time spent; null
  // for a phase never reached. A pass painted again counts once, a re-planned walk by its distance.
  const double none = std::numeric_limits<double>::quiet_NaN();
  auto ratio = [&](int p) { return progress_time_s[p] > 0.0 ? progress_plan_s[p] / progress_time_s[p] : none; };
  out.emplace_back("worker.pace_ratio.locomotion", ratio(1));
  out.emplace_back("worker.pace_ratio.painting", ratio(2));
  out.emplace_back("worker.guidance_force_N.mean", guidance_force_N.mean());
  out.emplace_back("worker.guidance_force_N.max", guidance_force_N.maximum());
  out.emplace_back("worker.replans", replans);
  out.emplace_back("worker.aim_error_deg.mean", aim_error_deg.mean());
  out.emplace_back("worker.aim_error_deg.max", aim_error_deg.maximum());
  for (int i = 0; i < kArmMuscles; ++i) {
    const std::string key = std::string("worker.muscle.") + armMuscles()[static_cast<size_t>(i)].name;
    out.emplace_back(key + ".mean", muscle[i].mean());
    out.emplace_back(key + ".max", muscle[i].maximum());
  }
  out.emplace_back("worker.muscle.AD.mean", muscle_ad.mean());
  out.emplace_back("worker.muscle.AD.max", muscle_ad.maximum());
  out.emplace_back("worker.muscle.BC.mean", muscle_bc.mean());
  out.emplace_back("worker.muscle.BC.max", muscle_bc.maximum());
  out.emplace_back("worker.muscle.torque_shortfall_Nm.mean", muscle_shortfall_Nm.mean());
  out.emplace_back("worker.muscle.torque_shortfall_Nm.max", muscle_shortfall_Nm.maximum());
  out.emplace_back("worker.muscle.infeasible_fraction",
                   muscle_shortfall_Nm.n
                       ? static_cast<double>(muscle_infeasible) / static_cast<double>(muscle_shortfall_Nm.n)
                       : 0.0);
  appendGaitMetrics(gait, out);
}

void setLoadProxies(WorkerState& w, const Subject& s) {
  // The arm caps each tension at its ceiling (WorkerArm); the min only absorbs the last bit of
  // rounding in |tau| + (MVT - |tau|).
  auto pct = [](double tension, double mvc) { return std::min(100.0, 100.0 * tension / mvc); };
  const Vec4& c = w.cocontraction_Nm;
  w.shoulder_flex_pct_mvc = pct(std::max(0.0, w.tau(0)) + c(0), shoulderFlexionMvc_Nm(s.sex, w.q(0)));
  w.elbow_flex_pct_mvc = pct(std::max(0.0, w.tau(3)) + c(3), elbowFlexionMvc_Nm(s.sex));
  // Abduction and rotation: whichever muscles produce the torque's direction.
  for (int j : {1, 2}) {
    const double mvc = maxVoluntaryTorque_Nm(s.sex, j, w.q(0), w.tau(j) >= 0.0 ? 1.0 : -1.0);
    (j == 1 ? w.shoulder_abd_pct_mvc : w.shoulder_rot_pct_mvc) = pct(std::abs(w.tau(j)) + c(j), mvc);
  }
}

Worker::Worker(const mjModel* m, const Subject& s, uint64_t seed, const GripCoupling& grip)
    : subject_(s),
      grip_(grip),
      // The subject's own legs; its strides vary by its plan's CV (the stride-time CV it stands for).
      gait_(GaitConfig{legLength_m(s.height_m), s.plan_cv, gaitSeed(seed, s.name), s.lateral_sway_scale}),
      wrist_lag_(s.reaction_time_s) {
  MuscleConfig mc;
  mc.endpoint_stiffness_N_per_m = s.endpoint_stiffness_N_per_m;
  mc.motor_noise = s.motor_noise;
  mc.seed = seed;
  mc.strength_ceiling = true;
  mc.cocontraction_beta_per_rad = s.cocontraction_beta_per_rad;
  mc.sex = s.sex;
  arm_ = std::make_unique<WorkerArm>(m, winterArm(s.height_m, s.mass_kg), mc);
  const double hand_kg = arm_->segments().hand.mass_kg;
  grip_damping_Ns_per_m_ = 2.0 * grip_.damping_ratio * std::sqrt(grip_.stiffness_N_per_m * hand_kg);
  trunk_mocap_ = m->body_mocapid[mjIdOrThrow(m, mjOBJ_BODY, "worker_trunk")];
  hand_body_ = mjIdOrThrow(m, mjOBJ_BODY, "worker_hand");
  grip_site_ = mjIdOrThrow(m, mjOBJ_SITE, "worker_grip");
}

void Worker::start(World& w, const Pose& handle_grip) {
  started_ = true;
  const Vec3& grip = handle_grip.p;
  const double yaw = w.basePose().z();
  trunk_xy_ = grip.head<2>() + Eigen::Rotation2Dd(yaw) * kShoulderFromGrip;
  mjData* d = w.data();
  d->mocap_pos[3 * trunk_mocap_] = trunk_xy_.x();
  d->mocap_pos[3 * trunk_mocap_ + 1] = trunk_xy_.y();
  d->mocap_pos[3 * trunk_mocap_ + 2] = kShoulderHeightFraction * subject_.height_m;
  mj_forward(w.model(), d);
  // Start holding the handle: the arm posed where its grip meets the handle's, at rest.
  for (int k = 0; k < 3; ++k) q_target_ = arm_->inverseKinematics(d, grip, q_target_);
  q_target_prev_ = q_target_;  // at rest
  const mjModel* m = w.model();
  const char* joints[4] = {"worker_shoulder_flex", "worker_shoulder_abd", "worker_shoulder_rot", "worker_elbow_flex"};
  for (int i = 0; i < 4; ++i) d->qpos[m->jnt_qposadr[mjIdOrThrow(m, mjOBJ_JOINT, joints[i])]] = q_target_(i);
  mj_forward(m, d);
  // Alone the handle is the carried tool: the grasp is its orientation in the hand, now.
  wrist_neutral_ = (handOrientation(d, hand_body_).conjugate() * handle_grip.q).normalized();
}

// Alone: the wrist turns the tool from where the hand's posture points it toward the intended
// orientation, within its range (wrist.h), over the reaction time; the world holds the tool so.
void Worker::turnWrist(double dt, World& w, const Eigen::Quaterniond& tool_target) {
  const Eigen::Quaterniond hand = handOrientation(w.data(), hand_body_);
  state_.wrist_rad += wrist_lag_(dt) * (wristToward(hand, tool_target, wrist_neutral_) - state_.wrist_rad);
  const Eigen::Quaterniond tool = toolHeld(hand, state_.wrist_rad, wrist_neutral_);
  w.holdCarried(tool);
  state_.aim_error_rad = quatLog(tool * tool_target.conjugate()).norm();
}

Vec3 Worker::step(double dt, World& w, const Pose& intended, const Pose& handle_grip, const Vec6& handle_twist,
                  double seen_base_yaw) {
  if (!started_) start(w, handle_grip);
  const Vec3& intended_grip = intended.p;
  mjData* d = w.data();
  const mjModel* m = w.model();
  // Trunk: behind the intended grip, facing the robot's heading as seen (late), with a lag.
  const double yaw = seen_base_yaw;
  const Eigen::Vector2d goal = intended_grip.head<2>() + Eigen::Rotation2Dd(yaw) * kShoulderFromGrip;
  // Alone (no robot) the worker walks itself: its trunk is where its plan puts it, the hand
  // carried along; the lag is that of a trunk following the robot's handle.
  const Eigen::Vector2d step =
      w.hasRobot() ? trunkStep(trunk_lag_, dt, trunk_xy_, goal) : Eigen::Vector2d(goal - trunk_xy_);
  trunk_xy_ += step;
  gait_.update(dt, step.norm() / dt, state_.guiding == 1);
  // The trunk carries the gait's sway (sideways in its own frame, and up), the shoulder with it.
  const Eigen::Vector2d sway = Eigen::Rotation2Dd(yaw) * Eigen::Vector2d(0.0, gait_.lateral_m());
  d->mocap_pos[3 * trunk_mocap_] = trunk_xy_.x() + sway.x();
  d->mocap_pos[3 * trunk_mocap_ + 1] = trunk_xy_.y() + sway.y();
  d->mocap_pos[3 * trunk_mocap_ + 2] = kShoulderHeightFraction * subject_.height_m + gait_.vertical_m();
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  d->mocap_quat[4 * trunk_mocap_] = q.w(), d->mocap_quat[4 * trunk_mocap_ + 1] = q.x();
  d->mocap_quat[4 * trunk_mocap_ + 2] = q.y(), d->mocap_quat[4 * trunk_mocap_ + 3] = q.z();
  // Arm: muscles toward the joint targets of the intended grip.
  // Started where the last two solutions point: while the grip moves smoothly the first Newton
  // step is already below the tolerance (one iteration a tick instead of 2.4 from the last one).
  const Vec4 predicted = 2.0 * q_target_ - q_target_prev_;
  q_target_prev_ = q_target_;
  q_target_ = arm_->inverseKinematics(d, intended_grip, predicted);
  arm_->apply(d, q_target_);
  // Grip coupling between the hand's grip point and the handle's.
  const Vec3 hand = Eigen::Map<const Vec3>(d->site_xpos + 3 * grip_site_);
  mjtNum v[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, grip_site_, v, 0);
  const Vec3 hand_v(v[3], v[4], v[5]);
  const Vec3 handle_v = handle_twist.head<3>();
  // Alone the tool is part of the hand (its mass a payload at the grip): no coupling.
  const Vec3 f =
      !w.hasRobot()
          ? Vec3::Zero()
          : Vec3(grip_.stiffness_N_per_m * (hand - handle_grip.p) + grip_damping_Ns_per_m_ * (hand_v - handle_v));
  // The reaction on the hand, at its grip point.
  const Vec3 com = Eigen::Map<const Vec3>(d->xipos + 3 * hand_body_);
  const Vec3 moment = (hand - com).cross(Vec3(-f));
  for (int i = 0; i < 3; ++i) {
    d->xfrc_applied[6 * hand_body_ + i] = -f(i);
    d->xfrc_applied[6 * hand_body_ + 3 + i] = moment(i);
  }
  state_.q = arm_->q(d);
  state_.tau = arm_->torques();
  state_.grip_force_N = f;
  state_.hand_m = hand;
  state_.knee_flex_r_rad = gait_.kneeRight_rad();
  state_.knee_flex_l_rad = gait_.kneeLeft_rad();
  state_.sway_lateral_m = gait_.lateral_m(), state_.sway_vertical_m = gait_.vertical_m();
  state_.shoulder_sway_m << sway, gait_.vertical_m();
  state_.gait = gait_.summary();
  state_.cocontraction_Nm = arm_->cocontraction();
  if (arm_->hasMuscles()) {
    state_.muscle_act = arm_->muscles().a;
    state_.muscle_shortfall_Nm = arm_->muscles().torque_shortfall_Nm;
    state_.muscle_infeasible = arm_->saturated();
  }
  if (!w.hasRobot()) turnWrist(dt, w, intended.q);
  setLoadProxies(state_, subject_);
  return f;
}

}  // namespace mocaman
