// Worker: the biomechanical worker in the closed loop. Its trunk (kinematic) stands behind and to
// the right of the intended grip, facing the robot's heading, and follows it with a walking lag;
// its right arm (worker_arm.h) tracks the intended grip with its muscles; its hand holds the
// handle through a grip coupling (a spring-damper between the hand's grip point and the handle's,
// of documented stiffness). The force the coupling transmits is the human force on the handle.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/human/gait.h"
#include "sim/human/lag_gain.h"
#include "sim/human/subject.h"
#include "sim/human/worker_arm.h"
#include "sim/human/wrist.h"

namespace mocaman {

class World;

struct GripCoupling {
  double stiffness_N_per_m = 3000.0;  // a firm power grip [estimate]
  double damping_ratio = 0.7;         // on the hand's mass
};

struct WorkerState {
  Vec4 q = Vec4::Zero();    // shoulder flexion, abduction, rotation; elbow flexion [rad]
  Vec4 tau = Vec4::Zero();  // the muscles' torques [Nm]
  Vec3 grip_force_N = Vec3::Zero();
  Vec3 hand_m = Vec3::Zero();                           // the right hand's grip point, world
  double knee_flex_r_rad = 0.0, knee_flex_l_rad = 0.0;  // the gait model's
  double sway_lateral_m = 0.0, sway_vertical_m = 0.0;   // its trunk's sway (gait.h), heading frame
  Vec3 shoulder_sway_m = Vec3::Zero();                  // the same, carried by the shoulder, world
  GaitSummary gait;                                     // the strides so far
  // The agonists' load (net torque plus co-contraction, docs/modelling.md) over the maximum
  // voluntary torque in that direction, %: the AD and BC proxies, abductors, rotators.
  double shoulder_flex_pct_mvc = 0.0, elbow_flex_pct_mvc = 0.0;
  double shoulder_abd_pct_mvc = 0.0, shoulder_rot_pct_mvc = 0.0;
  Vec4 cocontraction_Nm = Vec4::Zero();  // each joint's antagonist pair's shared tension
  // Alone: the wrist's rotation (wrist.h: deviation, flexion, pronation) and how far the tool's
  // orientation is from the one intended. Beside the robot the hand holds the handle: both 0.
  Vec3 wrist_rad = Vec3::Zero();
  double aim_error_rad = 0.0;
  // What the script is doing (0 other, 1 a walk step, 2 a trace step) and at what pace (pace.h).
  int guiding = 0;
  double pace = 1.0;
  int replans = 0;  // segments re-planned so far (human.h)
  // The muscle arm (worker_arm.h): each muscle's activation (0..1, armMuscles() order) and the
  // torque the muscles could not make this tick [Nm] (0 wherever the asked torque is feasible).
  Activations muscle_act{};
  double muscle_shortfall_Nm = 0.0;
  bool muscle_infeasible = false;
  // Progress made in walk [1] and trace [2] steps [plan s] and the time spent in them (human.h).
  std::array<double, 3> progress_plan_s{}, progress_time_s{};
};

// The worker's trajectory columns (both the robot-guided run and the worker alone log them).
const std::vector<std::string>& workerColumnNames();
void appendWorkerValues(const WorkerState& w, std::vector<double>& out);

// The trunk follows where it wants to stand with a walking lag (first order, 0.3 s): the step it
// takes this tick toward `goal`, with `lag` a LagGain(kTrunkFollow_s).
constexpr double kTrunkFollow_s = 0.3;
inline Eigen::Vector2d trunkStep(LagGain& lag, double dt, const Eigen::Vector2d& from, const Eigen::Vector2d& goal) {
  return lag(dt) * (goal - from);
}

// Mean and maximum of a load proxy over ticks; both NaN (null in metrics.json) over no tick.
struct LoadStat {
  double sum = 0.0, max = 0.0;
  long n = 0;
  void add(double v) { sum += v, max = std::max(max, v), ++n; }
  double mean() const { return n ? sum / static_cast<double>(n) : std::numeric_limits<double>::quiet_NaN(); }
  double maximum() const { return n ? max : std::numeric_limits<double>::quiet_NaN(); }
};
// Shoulder and elbow load over the whole run [0], locomotion [1] and painting [2], as the metrics
// worker.<joint>_flex_pct_mvc.[<phase>.]{mean,max}.
struct WorkerLoads {
  LoadStat shoulder[3], elbow[3], abduction[3], rotation[3];
  // The force on the handle while walking or tracing; the progress made in walk [1] and trace [2]
  // steps over the time spent in them (the pace ratios).
  LoadStat guidance_force_N, aim_error_deg;
  std::array<double, 3> progress_plan_s{}, progress_time_s{};
  // The muscles' activations in % of the maximum (the paper's sEMG reading, %MVC): each muscle,
  // AD (the anterior deltoid) and BC (the mean of the biceps' two heads), and the torque shortfall.
  LoadStat muscle[kArmMuscles], muscle_ad, muscle_bc, muscle_shortfall_Nm;
  long muscle_infeasible = 0;
  int replans = 0;
  GaitSummary gait;
  void add(const WorkerState& w, int phase) {
    replans = w.replans, gait = w.gait;
    progress_plan_s = w.progress_plan_s, progress_time_s = w.progress_time_s;
    for (int i = 0; i < kArmMuscles; ++i) muscle[i].add(100.0 * w.muscle_act[static_cast<size_t>(i)]);
    muscle_ad.add(100.0 * w.muscle_act[kMuscleAD]);
    muscle_bc.add(50.0 * (w.muscle_act[kMuscleBicepsLong] + w.muscle_act[kMuscleBicepsShort]));
    muscle_shortfall_Nm.add(w.muscle_shortfall_Nm);
    muscle_infeasible += w.muscle_infeasible;
    aim_error_deg.add(w.aim_error_rad * 180.0 / M_PI);
    for (int p : {0, phase}) {
      shoulder[p].add(w.shoulder_flex_pct_mvc), elbow[p].add(w.elbow_flex_pct_mvc);
      abduction[p].add(w.shoulder_abd_pct_mvc), rotation[p].add(w.shoulder_rot_pct_mvc);
      if (phase == 0) break;
    }
    if (w.guiding == 0) return;
    guidance_force_N.add(w.grip_force_N.norm());
  }
  void metrics(std::vector<std::pair<std::string, double>>& out) const;
};

// The load proxies: each joint's agonist tension (its net torque in the agonist's direction plus
// its co-contraction) over the subject's maximum voluntary torque in that direction (angle
// dependent at the shoulder), in %; flexion for AD and BC. At most 100 because the arm's
// tensions cannot exceed their ceiling (WorkerArm::apply caps them).
void setLoadProxies(WorkerState& w, const Subject& subject);

class Worker {
 public:
  Worker(const mjModel* m, const Subject& subject, uint64_t seed, const GripCoupling& grip = {});
  // Every tick: trunk, arm and grip, with the handle's grip pose and twist (v; w) this tick.
  // `intended` is where the worker means its grip to be; alone, its orientation is the one it
  // means the tool to have (the wrist turns the tool toward it).
  // Returns the force on the handle at its grip point (world).
  // The trunk stands beside the robot's handle (clear of the base), so it side-steps with the hand
  // along the wall's paths; its legs stride whenever it moves faster than the gait's threshold.
  // It faces the robot's heading as the worker sees it (`seen_base_yaw`: a reaction time late).
  Vec3 step(double dt, World& world, const Pose& intended, const Pose& handle_grip, const Vec6& handle_twist,
            double seen_base_yaw);
  const WorkerState& state() const { return state_; }
  void setPace(int guiding, double pace, int replans, const std::array<double, 3>& progress_plan_s,
               const std::array<double, 3>& progress_time_s) {
    state_.guiding = guiding, state_.pace = pace, state_.replans = replans;
    state_.progress_plan_s = progress_plan_s, state_.progress_time_s = progress_time_s;
  }
  const Subject& subject() const { return subject_; }

 private:
  void start(World& world, const Pose& handle_grip);
  void turnWrist(double dt, World& world, const Eigen::Quaterniond& tool_target);
  Subject subject_;
  GripCoupling grip_;
  std::unique_ptr<WorkerArm> arm_;
  double grip_damping_Ns_per_m_ = 0.0;  // the coupling's damping ratio on the hand's mass
  Gait gait_;
  int trunk_mocap_, hand_body_, grip_site_;
  bool started_ = false;
  Eigen::Vector2d trunk_xy_ = Eigen::Vector2d::Zero();
  LagGain trunk_lag_{kTrunkFollow_s};
  Vec4 q_target_ = Vec4(0.3, 0.2, 0.0, 0.6), q_target_prev_ = q_target_;
  WorkerState state_;
  Eigen::Quaterniond wrist_neutral_ = Eigen::Quaterniond::Identity();  // the grasp taken at the start
  LagGain wrist_lag_;  // the aim corrected over the subject's reaction time
};

}  // namespace mocaman
