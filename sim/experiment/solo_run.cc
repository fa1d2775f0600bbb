#include "sim/experiment/solo_run.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "sim/human/gait.h"
#include "sim/human/min_jerk.h"
#include "sim/human/worker.h"
#include "sim/human/worker_arm.h"
#include "sim/human/worker_scene.h"
#include "sim/io/atomic_file.h"
#include "sim/tasks/painting/painter.h"
#include "sim/world/mj_handles.h"

namespace mocaman {
namespace {

using Vec2 = Eigen::Vector2d;
constexpr double kDt = 0.001;                    // s: the guided run's tick
constexpr double kFollow_s = 0.3;                // the trunk's walking lag (as the guided worker's)
constexpr double kLift_m = 0.08;                 // the sprayer lifted off its stand
const Vec4 kCarryPosture(0.25, 0.15, 0.0, 1.4);  // upper arm near the body, elbow bent ~80 deg

struct Owned {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  ~Owned() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

void loadXml(Owned& o, const std::string& path) {
  char err[1000] = "";
  o.m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
  if (!o.m) throw std::runtime_error(path + ": " + err);
  o.d = mj_makeData(o.m);
}

void loadXmlText(Owned& o, const std::string& xml) {
  char err[1000] = "";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "worker.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs.filedata[vfs.nfile - 1], xml.data(), xml.size());
  o.m = mj_loadXML("worker.xml", &vfs, err, sizeof(err));
  mj_deleteVFS(&vfs);
  if (!o.m) throw std::runtime_error(std::string("the worker's model: ") + err);
  o.d = mj_makeData(o.m);
}

// One scripted step of the worker alone; `name` is what events.csv calls it.
struct SoloStep {
  std::string name;
  double t0 = 0.0, T = 0.0;
  const SoloTrace* trace = nullptr;
  bool carry = false;  // the hand in its carry pose
  int path = -1;
  double approach_T = 0.0, pass_T = 0.0;
};

}  // namespace

SoloResult runSolo(const SoloConfig& cfg, const std::string& out_dir) {
  const auto wall_start = std::chrono::steady_clock::now();
  // The task's scene: where the sprayer waits, the wall and its paths (scoring only).
  Owned scene;
  loadXml(scene, cfg.scene_path);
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
  Owned body;
  loadXmlText(body, standaloneWorkerModel(arm_seg, Vec3(0, 0, shoulder_z), cfg.payload_kg));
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
  const Vec2 carry = [&] {
    const Vec3 g = armGrip(arm_seg, kCarryPosture);
    return Vec2(g.x(), g.y());
  }();
  std::vector<SoloStep> plan;
  double paths_z = 0.0;
  for (const SoloTrace& tr : cfg.traces) {
    SoloStep s;
    s.name = "trace";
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
  std::vector<SoloStep> script = {
      {"lift", 0, 1.0}, {"move", 0, 1.0}, {"walk", 0, std::max(1.0, walk_m / cfg.walking_speed_mps)}, {"wait", 0, 0.5}};
  script[3].carry = true;
  for (SoloStep& s : plan) {
    const PaintPath& p = painter.paths()[s.path];
    s.pass_T = p.length / s.trace->speed_mps;
    s.approach_T = 1.0;  // from wherever the nozzle was: set when the step starts
    script.push_back(s);
  }
  script.push_back({"wait", 0, 1.0});

  // State
  Vec2 trunk_xy = trunk_start;
  auto setTrunk = [&](const Vec2& xy) {
    body.d->mocap_pos[3 * trunk] = xy.x(), body.d->mocap_pos[3 * trunk + 1] = xy.y();
    body.d->mocap_pos[3 * trunk + 2] = shoulder_z;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
    body.d->mocap_quat[4 * trunk] = q.w(), body.d->mocap_quat[4 * trunk + 1] = q.x();
    body.d->mocap_quat[4 * trunk + 2] = q.y(), body.d->mocap_quat[4 * trunk + 3] = q.z();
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
  const long log_every = std::max(1L, std::lround(1.0 / (cfg.log_rate_hz * kDt)));

  Vec3 grip_goal = stand_grip, move_from = stand_grip, nozzle_from = Vec3::Zero();
  size_t si = 0;
  double t = 0.0, seg_t0 = 0.0;
  WorkerState st;
  std::vector<double> row;
  double shoulder_sum[3] = {0, 0, 0}, elbow_sum[3] = {0, 0, 0}, shoulder_max[3] = {0, 0, 0}, elbow_max[3] = {0, 0, 0};
  long count[3] = {0, 0, 0};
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
    const Vec3 carry_grip = Vec3(trunk_xy.x(), trunk_xy.y(), shoulder_z) +
                            Vec3((R * carry).x(), (R * carry).y(), armGrip(arm_seg, kCarryPosture).z());
    Vec2 trunk_goal = trunk_xy;
    if (s.name == "lift") {
      grip_goal = stand_grip + minJerk(tau, s.T).s * kLift_m * up;
    } else if (s.name == "move") {
      grip_goal = move_from + minJerk(tau, s.T).s * (carry_grip - move_from);
    } else if (s.name == "walk") {
      trunk_goal = trunk_start + minJerk(tau, s.T).s * (trunk_wall - trunk_start);
      grip_goal = carry_grip;
    } else if (s.trace) {
      const PaintPath& p = painter.paths()[s.path];
      Vec3 nozzle_target;
      if (tau < s.approach_T) {
        const Vec3 first = p.points.front() + s.trace->standoff_m * n;
        nozzle_target = nozzle_from + minJerk(tau, s.approach_T).s * (first - nozzle_from);
      } else {
        const double tp = tau - s.approach_T;
        const int pass = std::min(static_cast<int>(tp / s.pass_T), s.trace->passes - 1);
        const double u = minJerk(tp - pass * s.pass_T, s.pass_T).s;
        const Vec3 on_wall = p.at((pass % 2 == 0 ? u : 1.0 - u) * p.length);
        const ToolHit& hit = seen[(head + 1) % seen.size()];  // the oldest: reaction_time_s ago
        if (hit.valid) {
          Vec3 e = on_wall - hit.p;
          e -= e.dot(n) * n;
          correction += cfg.feedback_gain_per_s * kDt * e;
          if (correction.norm() > 0.08) correction *= 0.08 / correction.norm();
        }
        nozzle_target = on_wall + s.trace->standoff_m * n + correction;
        spray = true;
      }
      grip_goal = nozzle_target - nozzle_from_grip;
      trunk_goal = trunkGoal(grip_goal);
    } else if (s.carry) {
      grip_goal = carry_grip;  // settling after the walk
    }
    // Trunk (kinematic, lagging its goal) and legs.
    const Vec2 step = (1.0 - std::exp(-kDt / kFollow_s)) * (trunk_goal - trunk_xy);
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
    const int phase = s.name == "walk" ? 1 : spray ? 2 : 0;
    for (int p : {0, phase}) {  // the whole run, and the phase when there is one
      shoulder_sum[p] += st.shoulder_flex_pct_mvc, elbow_sum[p] += st.elbow_flex_pct_mvc, ++count[p];
      shoulder_max[p] = std::max(shoulder_max[p], st.shoulder_flex_pct_mvc);
      elbow_max[p] = std::max(elbow_max[p], st.elbow_flex_pct_mvc);
      if (phase == 0) break;
    }
    if (k % log_every == 0) {
      row.clear();
      appendWorkerValues(st, row);
      std::snprintf(buf, sizeof(buf), "%.3f", t);
      traj.stream() << buf;
      for (double v : row) traj.stream() << "," << v;
      traj.stream() << "," << (spray ? 1 : 0);
      for (int i = 0; i < 3; ++i) traj.stream() << "," << nozzle(i);
      for (int i = 0; i < 3; ++i) traj.stream() << "," << grip_goal(i);
      traj.stream() << "\n";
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
  const char* phases[3] = {"", "locomotion.", "painting."};
  for (int p = 0; p < 3; ++p) {
    const double c = static_cast<double>(std::max(1L, count[p]));
    m.emplace_back(std::string("worker.shoulder_flex_pct_mvc.") + phases[p] + "mean", shoulder_sum[p] / c);
    m.emplace_back(std::string("worker.shoulder_flex_pct_mvc.") + phases[p] + "max", shoulder_max[p]);
    m.emplace_back(std::string("worker.elbow_flex_pct_mvc.") + phases[p] + "mean", elbow_sum[p] / c);
    m.emplace_back(std::string("worker.elbow_flex_pct_mvc.") + phases[p] + "max", elbow_max[p]);
  }
  m.emplace_back("worker.walk_distance_m", walk_m);
  m.emplace_back("worker.walking_speed_mps", cfg.walking_speed_mps);
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::ostringstream json;
  json << "{\n  \"condition\": \"without\",\n  \"subject\": \"" << cfg.subject.name << "\",\n  \"metrics\": {\n";
  for (size_t i = 0; i < m.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%.9g", m[i].second);
    json << "    \"" << m[i].first << "\": " << buf << (i + 1 < m.size() ? ",\n" : "\n");
  }
  json << "  }\n}\n";
  traj.commit();
  writeFileAtomically(out_dir + "/events.csv", events.str());
  writeFileAtomically(out_dir + "/metrics.json", json.str());
  return res;
}

}  // namespace mocaman
