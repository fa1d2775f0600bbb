#include "sim/experiment/solo_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "sim/human/gait.h"
#include "sim/human/min_jerk.h"
#include "sim/human/trace_passes.h"
#include "sim/human/worker.h"
#include "sim/human/worker_arm.h"
#include "sim/human/worker_scene.h"
#include "sim/io/atomic_file.h"
#include "sim/runner/run_report.h"
#include "sim/runner/trajectory_log.h"
#include "sim/tasks/painting/painter.h"
#include "sim/world/mj_handles.h"

namespace mocaman {
namespace {

using Vec2 = Eigen::Vector2d;
constexpr double kDt = 0.001;                    // s: the guided run's tick
constexpr double kLift_m = 0.08;                 // the sprayer lifted off its stand
const Vec4 kCarryPosture(0.25, 0.15, 0.0, 1.4);  // upper arm near the body, elbow bent ~80 deg

// One scripted step of the worker alone; `name` is what events.csv calls it.
enum class SoloKind { kLift, kMove, kWalk, kSettle, kTrace, kWait };
struct SoloStep {
  SoloKind kind;
  std::string name;
  double T = 0.0;
  const SoloTrace* trace = nullptr;
  int path = -1;
  double approach_T = 0.0, pass_T = 0.0;
};

}  // namespace

SoloResult runSolo(const SoloConfig& cfg, const std::string& out_dir) {
  const auto wall_start = std::chrono::steady_clock::now();
  // The task's scene: where the sprayer waits, the wall and its paths (scoring only).
  const MjModelPtr scene_model = loadMjModel(cfg.scene_path);
  const MjDataPtr scene_data(mj_makeData(scene_model.get()));
  struct {
    mjModel* m;
    mjData* d;
  } scene{scene_model.get(), scene_data.get()};
  const int key = mj_name2id(scene.m, mjOBJ_KEY, "start");
  if (key >= 0) mj_resetDataKeyframe(scene.m, scene.d, key);
  mj_forward(scene.m, scene.d);
  const int sprayer = mjIdOrThrow(scene.m, mjOBJ_BODY, "sprayer");
  const int nozzle_site = mjIdOrThrow(scene.m, mjOBJ_SITE, "nozzle");
  if (scene.m->site_bodyid[nozzle_site] != sprayer)
    throw std::runtime_error(cfg.scene_path + ": 'nozzle' must be on 'sprayer'");
  PaintConfig paint_cfg;
  Painter painter(scene.m, scene.d, paint_cfg, mjIdOrThrow(scene.m, mjOBJ_GEOM, "wall"));
  const Vec3 n = painter.wallNormal();
  const Vec3 stand_grip = Eigen::Map<const Vec3>(scene.d->xpos + 3 * sprayer);
  // Held aimed at the wall (no wrist): the sprayer's x axis along -n, z up.
  const Vec3 fwd = -n, up = Vec3::UnitZ(), left = up.cross(fwd);
  const Vec3 nozzle_local = Eigen::Map<const Vec3>(scene.m->site_pos + 3 * nozzle_site);
  const Vec3 nozzle_from_grip = nozzle_local.x() * fwd + nozzle_local.y() * left + nozzle_local.z() * up;
  const double yaw = std::atan2(fwd.y(), fwd.x());
  const Eigen::Rotation2Dd R(yaw);

  // The worker's arm alone, holding the sprayer.
  const ArmSegments arm_seg = winterArm(cfg.subject.height_m, cfg.subject.mass_kg);
  const double shoulder_z = kShoulderHeightFraction * cfg.subject.height_m;
  const MjModelPtr body_model = loadMjModelFromString(
      standaloneWorkerModel(arm_seg, Vec3(0, 0, shoulder_z), cfg.payload_kg), "the worker's model");
  const MjDataPtr body_data(mj_makeData(body_model.get()));
  struct {
    mjModel* m;
    mjData* d;
  } body{body_model.get(), body_data.get()};
  MuscleConfig mc;
  mc.endpoint_stiffness_N_per_m = cfg.subject.endpoint_stiffness_N_per_m;
  mc.motor_noise = cfg.subject.motor_noise;
  mc.seed = cfg.seed;
  WorkerArm arm(body.m, arm_seg, mc);
  const int trunk = body.m->body_mocapid[mjIdOrThrow(body.m, mjOBJ_BODY, "worker_trunk")];
  const int grip_site = mjIdOrThrow(body.m, mjOBJ_SITE, "worker_grip");
  Gait gait;

  // Where the trunk stands from the grip it wants: behind, the right shoulder a little right,
  // far enough that the grip is at three quarters of the arm's reach at the paths' height.
  const double reach = arm_seg.upper_arm.length_m + arm_seg.forearm.length_m + arm_seg.hand.com_m;
  const Vec3 carry_in_trunk = armGrip(arm_seg, kCarryPosture);  // the grip from the shoulder, trunk frame
  const Vec2 carry_xy = R * Vec2(carry_in_trunk.x(), carry_in_trunk.y());
  std::vector<SoloStep> plan;
  double paths_z = 0.0;
  for (const SoloTrace& tr : cfg.traces) {
    SoloStep s{SoloKind::kTrace, "trace"};
    s.trace = &tr;
    s.path = painter.pathIndex(tr.path);
    if (s.path < 0) throw std::runtime_error(cfg.scene_path + ": no path '" + tr.path + "'");
    paths_z +=
        painter.paths()[s.path].at(0.5 * painter.paths()[s.path].length).z() / static_cast<double>(cfg.traces.size());
    plan.push_back(s);
  }
  const double dz = paths_z - nozzle_from_grip.z() - shoulder_z;
  const double behind = std::sqrt(std::max(0.01, std::pow(0.75 * reach, 2) - dz * dz));
  const Vec2 shoulder_from_grip(-behind, -0.10);
  auto trunkGoal = [&](const Vec3& grip) { return Vec2(grip.head<2>() + R * shoulder_from_grip); };

  // The script: lift, carry pose, walk to the wall, the traces, wait.
  const Vec2 trunk_start = stand_grip.head<2>() + R * Vec2(-0.25, -0.25);
  const Vec3 first_nozzle = [&] {
    const PaintPath& p = painter.paths()[plan.empty() ? 0 : plan[0].path];
    return Vec3(p.points.front() + (plan.empty() ? 0.15 : plan[0].trace->standoff_m) * n);
  }();
  const Vec2 trunk_wall = trunkGoal(first_nozzle - nozzle_from_grip);
  const double walk_m = (trunk_wall - trunk_start).norm();
  std::vector<SoloStep> script = {{SoloKind::kLift, "lift", 1.0},
                                  {SoloKind::kMove, "move", 1.0},
                                  {SoloKind::kWalk, "walk", std::max(1.0, walk_m / cfg.walking_speed_mps)},
                                  {SoloKind::kSettle, "wait", 0.5}};
  for (SoloStep& s : plan) {
    const PaintPath& p = painter.paths()[s.path];
    s.pass_T = p.length / s.trace->speed_mps;
    s.approach_T = 1.0;  // from wherever the nozzle was: set when the step starts
    script.push_back(s);
  }
  script.push_back({SoloKind::kWait, "wait", 1.0});

  // State
  Vec2 trunk_xy = trunk_start;
  const Eigen::Quaterniond facing(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));  // the trunk faces the wall throughout
  body.d->mocap_quat[4 * trunk] = facing.w(), body.d->mocap_quat[4 * trunk + 1] = facing.x();
  body.d->mocap_quat[4 * trunk + 2] = facing.y(), body.d->mocap_quat[4 * trunk + 3] = facing.z();
  auto setTrunk = [&](const Vec2& xy) {
    body.d->mocap_pos[3 * trunk] = xy.x(), body.d->mocap_pos[3 * trunk + 1] = xy.y();
    body.d->mocap_pos[3 * trunk + 2] = shoulder_z;
  };
  setTrunk(trunk_xy);
  mj_forward(body.m, body.d);
  Vec4 q_target = kCarryPosture;
  for (int k = 0; k < 5; ++k) q_target = arm.inverseKinematics(body.d, stand_grip, q_target);
  for (int i = 0; i < 4; ++i) body.d->qpos[body.m->jnt_qposadr[i]] = q_target(i);  // its only joints, in order
  mj_forward(body.m, body.d);

  // Perception: the paint point as seen reaction_time_s ago.
  const int delay_steps = static_cast<int>(std::lround(cfg.subject.reaction_time_s / kDt));
  std::vector<ToolHit> seen(static_cast<size_t>(delay_steps + 1));
  size_t head = 0;
  Vec3 correction = Vec3::Zero();

  std::ostringstream events;
  events << "time_s,kind,detail\n";
  std::vector<std::string> cols = {"time_s"};
  for (const std::string& c : workerColumnNames()) cols.push_back(c);
  for (const char* c :
       {"spray_on", "nozzle_x_m", "nozzle_y_m", "nozzle_z_m", "hand_target_x_m", "hand_target_y_m", "hand_target_z_m"})
    cols.push_back(c);
  AtomicFile traj(out_dir + "/trajectory.csv");
  for (size_t i = 0; i < cols.size(); ++i) traj.stream() << (i ? "," : "") << cols[i];
  traj.stream() << "\n";
  std::string line;  // one row, formatted as the guided run's rows are
  const long log_every = std::max(1L, std::lround(1.0 / (cfg.log_rate_hz * kDt)));

  Vec3 grip_goal = stand_grip, move_from = stand_grip, nozzle_from = Vec3::Zero();
  size_t si = 0;
  double t = 0.0, seg_t0 = 0.0;
  WorkerState st;
  std::vector<double> row;
  WorkerLoads loads;
  LagGain trunk_lag(kTrunkFollow_s);
  char buf[64];
  auto event = [&](const std::string& detail) {
    std::snprintf(buf, sizeof(buf), "%.3f", t);
    events << buf << ",step," << detail << "\n";
  };
  event("0 " + script[0].name);
  for (long k = 0;; ++k) {
    t = static_cast<double>(k) * kDt;
    // Advance the script.
    while (si < script.size() && t - seg_t0 >= script[si].T) {
      seg_t0 += script[si].T;
      move_from = grip_goal;
      if (++si < script.size()) {
        SoloStep& s = script[si];
        if (s.trace) {
          const PaintPath& p = painter.paths()[s.path];
          nozzle_from = grip_goal + nozzle_from_grip;
          const Vec3 first = p.points.front() + s.trace->standoff_m * n;
          s.approach_T = std::max(0.5, (first - nozzle_from).norm() / s.trace->approach_speed_mps);
          s.T = s.approach_T + s.trace->passes * s.pass_T;
          correction.setZero();
        }
        event(std::to_string(si) + " " + s.name);
      }
    }
    if (si >= script.size()) break;
    const SoloStep& s = script[si];
    const double tau = t - seg_t0;
    bool spray = false;
    const Vec3 carry_grip(trunk_xy.x() + carry_xy.x(), trunk_xy.y() + carry_xy.y(), shoulder_z + carry_in_trunk.z());
    Vec2 trunk_goal = trunk_xy;
    if (s.kind == SoloKind::kLift) {
      grip_goal = stand_grip + minJerk(tau, s.T).s * kLift_m * up;
    } else if (s.kind == SoloKind::kMove) {
      grip_goal = move_from + minJerk(tau, s.T).s * (carry_grip - move_from);
    } else if (s.kind == SoloKind::kWalk) {
      trunk_goal = trunk_start + minJerk(tau, s.T).s * (trunk_wall - trunk_start);
      grip_goal = carry_grip;
    } else if (s.kind == SoloKind::kTrace) {
      const PaintPath& p = painter.paths()[s.path];
      Vec3 nozzle_target;
      if (tau < s.approach_T) {
        const Vec3 first = p.points.front() + s.trace->standoff_m * n;
        nozzle_target = nozzle_from + minJerk(tau, s.approach_T).s * (first - nozzle_from);
      } else {
        const Vec3 on_wall = passPoint(p, tau - s.approach_T, s.pass_T, s.trace->passes).on_wall;
        const ToolHit& seen_hit = seen[(head + 1) % seen.size()];  // the oldest: reaction_time_s ago
        correctPaintPoint(on_wall, seen_hit, n, cfg.feedback_gain_per_s, kDt, correction);
        nozzle_target = on_wall + s.trace->standoff_m * n + correction;
        spray = true;
      }
      grip_goal = nozzle_target - nozzle_from_grip;
      trunk_goal = trunkGoal(grip_goal);
    } else if (s.kind == SoloKind::kSettle) {
      grip_goal = carry_grip;  // settling after the walk
    }
    // Trunk (kinematic, lagging its goal) and legs.
    const Vec2 step = trunkStep(trunk_lag, kDt, trunk_xy, trunk_goal);
    trunk_xy += step;
    gait.update(kDt, step.norm() / kDt);
    setTrunk(trunk_xy);
    // Arm: the same motor control as beside the robot.
    q_target = arm.inverseKinematics(body.d, grip_goal, q_target);
    arm.apply(body.d, q_target);
    // Paint: the nozzle where the hand holds it.
    const Vec3 hand = Eigen::Map<const Vec3>(body.d->site_xpos + 3 * grip_site);
    const Vec3 nozzle = hand + nozzle_from_grip;
    painter.update(t, scene.m, scene.d, nozzle, fwd, spray);
    head = (head + 1) % seen.size();
    seen[head] = painter.lastHit();
    // State, load proxies and their per-phase sums (phase 1: the walk; 2: spraying).
    st.q = arm.q(body.d);
    st.tau = arm.torques();
    st.hand_m = hand;
    st.grip_force_N.setZero();
    st.knee_flex_r_rad = gait.kneeRight_rad(), st.knee_flex_l_rad = gait.kneeLeft_rad();
    setLoadProxies(st, cfg.subject);
    loads.add(st, s.kind == SoloKind::kWalk ? 1 : spray ? 2 : 0);
    if (k % log_every == 0) {
      row.clear();
      appendWorkerValues(st, row);
      line.clear();
      CsvRow r(line);
      r.add(t);
      for (double v : row) r.add(v);
      r.add(spray ? 1.0 : 0.0);
      r.add3(nozzle), r.add3(grip_goal);
      traj.stream() << line << "\n";
    }
    mj_step(body.m, body.d);
    for (int i = 0; i < body.m->nv; ++i)
      if (!std::isfinite(body.d->qacc[i]))
        throw std::runtime_error("the worker's arm diverged at t = " + std::to_string(t));
  }
  SoloResult res;
  res.sim_time_s = t;
  auto& m = res.metrics;
  for (size_t p = 0; p < painter.paths().size(); ++p) {
    const PathMetrics pm = painter.metrics(static_cast<int>(p));
    m.emplace_back("paint." + painter.paths()[p].name + ".coverage", pm.coverage);
    m.emplace_back("paint." + painter.paths()[p].name + ".mean_deviation_m", pm.mean_deviation_m);
  }
  loads.metrics(m);
  m.emplace_back("worker.walk_distance_m", walk_m);
  m.emplace_back("worker.walking_speed_mps", cfg.walking_speed_mps);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  traj.commit();
  writeFileAtomically(out_dir + "/events.csv", events.str());
  RunResult report;
  report.metrics = m;
  report.sim_time_s = res.sim_time_s, report.wall_time_s = res.wall_time_s;
  writeFileAtomically(out_dir + "/metrics.json", metricsJson("without_" + cfg.subject.name, report));
  return res;
}

}  // namespace mocaman
