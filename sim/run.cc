#include "sim/run.h"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <sstream>

#include "sim/atomic_file.h"

namespace mocaman {
namespace {

constexpr double kJointLimitMargin_rad = 0.01;  // MuJoCo's limits are soft: count real excursions
const double kPandaMaxVelocity_radps[7] = {2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};  // facts §1.2

const char* behaviourName(int b) { return b == 0 ? "low" : b == 1 ? "medium" : "high"; }

const char* stepName(StepKind k) {
  switch (k) {
    case StepKind::kPress: return "press";
    case StepKind::kMove: return "move";
    case StepKind::kWalk: return "walk";
    case StepKind::kTrace: return "trace";
    case StepKind::kPush: return "push";
    default: return "wait";
  }
}

// Appends numbers to a text buffer without locale effects; %.9g keeps bit-level repeatability.
struct CsvLine {
  std::string& s;  // appended to; the caller keeps its capacity from row to row
  void add(double v) {  // std::to_chars with precision 9 is printf's %.9g, several times faster
    char buf[32];
    char* p = buf;
    if (!s.empty()) *p++ = ',';
    p = std::to_chars(p, buf + sizeof buf, v, std::chars_format::general, 9).ptr;
    s.append(buf, static_cast<size_t>(p - buf));
  }
  void add3(const Vec3& v) { add(v.x()), add(v.y()), add(v.z()); }
  void addQuat(const Eigen::Quaterniond& q) { add(q.w()), add(q.x()), add(q.y()), add(q.z()); }
};

std::string trajectoryHeader() {
  std::vector<std::string> c = {"time_s", "base_x_m", "base_y_m", "base_yaw_rad"};
  for (int i = 1; i <= 7; ++i) c.push_back("q" + std::to_string(i) + "_rad");
  for (const char* a : {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"}) c.push_back(std::string("tcp_") + a);
  for (const char* a : {"vx_mps", "vy_mps", "vz_mps"}) c.push_back(std::string("tcp_") + a);
  for (const char* a : {"x_m", "y_m", "z_m", "qw", "qx", "qy", "qz"}) c.push_back(std::string("xd_") + a);
  for (const char* a : {"vx_mps", "vy_mps", "vz_mps"}) c.push_back(std::string("xd_") + a);
  for (const char* p : {"human_", "sensor_", "est_"})
    for (const char* a : {"fx_N", "fy_N", "fz_N", "mx_Nm", "my_Nm", "mz_Nm"}) c.push_back(std::string(p) + a);
  for (int i = 1; i <= 7; ++i) c.push_back("tau" + std::to_string(i) + "_Nm");
  for (const char* a : {"base_cmd_vx_mps", "base_cmd_vy_mps", "base_cmd_wz_radps"}) c.push_back(a);
  for (const char* a : {"admittance_on", "behaviour", "priority", "gripper_closed", "grasped", "eta_base", "eta_arm",
                        "faults"})
    c.push_back(a);
  for (int i = 1; i <= 4; ++i) c.push_back("button" + std::to_string(i));
  for (const char* a : {"spray_on", "paint_valid", "paint_x_m", "paint_y_m", "paint_z_m"}) c.push_back(a);
  for (const char* a : {"hand_target_x_m", "hand_target_y_m", "hand_target_z_m"}) c.push_back(a);
  for (const char* a : {"mannequin_shoulder_flex_rad", "mannequin_elbow_flex_rad", "mannequin_knee_flex_rad"})
    c.push_back(a);
  std::string h;
  for (size_t i = 0; i < c.size(); ++i) h += (i ? "," : "") + c[i];
  return h + "\n";
}

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

double RunResult::metric(const std::string& name) const {
  for (const auto& [k, v] : metrics)
    if (k == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::string> metricNames(const Painter& painter) {
  std::vector<std::string> n = {"duration_s", "base.travel_m", "base.time_to_target_s", "base.final_distance_to_target_m",
                                "human.max_force_N", "human.mean_force_N", "tcp.max_speed_mps",
                                "limits.joint_violations", "limits.torque_violations", "limits.velocity_violations",
                                "stability.oscillation_index", "stability.late_force_std_N", "controller.fault_events",
                                "controller.ignored_messages", "grasp.count", "paint.overspray_fraction",
                                "paint.hits"};
  for (const PaintPath& p : painter.paths())
    for (const char* m : {"coverage", "mean_deviation_m", "max_deviation_m", "passes"})
      n.push_back("paint." + p.name + "." + m);
  return n;
}

struct Run::Log {
  std::unique_ptr<AtomicFile> trajectory, events;
  std::string buffer;  // trajectory rows waiting to be flushed
  std::string row;     // the row being formatted (capacity reused: no allocation per row)
  long every_ticks = 10;
};

Run::~Run() = default;

Run::Run(const Scenario& scenario, const RunOptions& options) : sc_(scenario), opt_(options) {
  world_ = opt_.compiled ? std::make_unique<World>(sc_.world, opt_.compiled) : std::make_unique<World>(sc_.world);
  const mjModel* m = world_->model();
  painter_ = std::make_unique<Painter>(m, world_->data(), sc_.paint, world_->wallGeom());
  // Names the scenario uses must exist in this model.
  for (size_t i = 0; i < sc_.human.script.size(); ++i) {
    ScriptStep& s = sc_.human.script[i];
    const std::string where = sc_.file + ":" + std::to_string(s.line) + ": field 'human.script." + std::to_string(i);
    if (s.kind == StepKind::kTrace && painter_->pathIndex(s.path) < 0)
      throw ConfigError(where + ".trace.path': unknown path '" + s.path + "'");
    if (s.kind == StepKind::kWalk && !s.target_site.empty()) {
      const int site = mj_name2id(m, mjOBJ_SITE, s.target_site.c_str());
      if (site < 0) throw ConfigError(where + ".walk.target': unknown site '" + s.target_site + "'");
      s.target = Eigen::Map<const Vec3>(world_->data()->site_xpos + 3 * site);
    }
  }
  const int target = mj_name2id(m, mjOBJ_SITE, sc_.metrics.target_site.c_str());
  if (target < 0) throw ConfigError(sc_.file + ": field 'metrics.target_site': unknown site '" + sc_.metrics.target_site + "'");
  target_xy_ = Eigen::Map<const Vec3>(world_->data()->site_xpos + 3 * target);
  const std::vector<std::string> known = metricNames(*painter_);
  for (const ExpectRule& r : sc_.expect)
    if (std::find(known.begin(), known.end(), r.metric) == known.end())
      throw ConfigError(sc_.file + ":" + std::to_string(r.line) + ": field 'expect." + r.metric + "': unknown metric");
  if (std::abs(m->opt.timestep - sc_.controller.period_s) > 1e-12)
    throw ConfigError(sc_.world.model_path + ": timestep must equal the 1 kHz control period");

  controller_ = std::make_unique<MocaManController>(sc_.controller);
  board_ = std::make_unique<ButtonBoard>(sc_.controller.buttons);
  human_ = std::make_unique<VirtualHuman>(sc_.human, *painter_, m->opt.timestep);
  log_ = std::make_unique<Log>();
  log_->every_ticks = std::max(1L, std::lround(1.0 / (sc_.log_rate_hz * m->opt.timestep)));
  prev_base_ = world_->basePose();
}

void Run::logEvents(double t, const ModeEvents& ev, const WorldEvents& wev) {
  if (!log_->events) return;
  auto line = [&](const char* kind, const std::string& detail) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", t);
    log_->events->stream() << buf << "," << kind << "," << detail << "\n";
  };
  const ControllerStatus& st = controller_->status();
  if (human_out_.step_started && human_out_.step >= 0 && human_out_.step < static_cast<int>(sc_.human.script.size()))
    line("step", std::to_string(human_out_.step) + " " + stepName(sc_.human.script[human_out_.step].kind));
  if (human_out_.late_start) line("late_start", std::to_string(human_out_.step));
  for (int i = 0; i < 4; ++i)
    if (human_out_.pins[i] && !pins_prev_[i]) line("button_down", std::to_string(i + 1));
  if (have_msg_) {
    std::ostringstream d;
    d << msg_.seq << " [" << msg_.data[0] << " " << msg_.data[1] << " " << msg_.data[2] << " " << msg_.data[3] << "]";
    line("message", d.str());
  }
  if (ev.admittance_enabled) line("mode", "admittance_on");
  if (ev.admittance_disabled) line("mode", "admittance_off");
  if (ev.behaviour_changed) line("mode", std::string("behaviour_") + behaviourName(st.behaviour));
  if (ev.priority_changed) line("mode", st.priority == Priority::kLocomotion ? "locomotion" : "manipulation");
  if (ev.gripper_changed) line("mode", st.gripper_closed ? "gripper_close" : "gripper_open");
  if (ev.tare) line("mode", "tare");
  if (ev.ignored) line("ignored_message", std::to_string(msg_.seq));
  if (wev.grasped) line("grasp", "sprayer");
  if (wev.released) line("release", "sprayer");
  if (st.fault_events != fault_events_seen_) {
    fault_events_seen_ = st.fault_events;
    line("fault", std::to_string(st.faults));
  }
}

void Run::writeTrajectoryRow(double t) {
  const World& w = *world_;
  const ControllerStatus& st = controller_->status();
  log_->row.clear();
  CsvLine r{log_->row};
  r.add(t);
  r.add3(w.basePose());
  const Vec7 q = w.armQ();
  for (int i = 0; i < 7; ++i) r.add(q(i));
  const Pose tcp = w.tcp();
  r.add3(tcp.p);
  r.addQuat(tcp.q);
  r.add3(w.tcpVelocity());
  r.add3(st.x_d.p);
  r.addQuat(st.x_d.q);
  r.add3(st.xd_d.head<3>());
  r.add3(human_out_.force_N);
  r.add3(human_out_.moment_Nm);
  for (int i = 0; i < 6; ++i) r.add(ft_.wrench(i));
  for (int i = 0; i < 6; ++i) r.add(st.wrench_world(i));
  for (int i = 0; i < 7; ++i) r.add(cmd_.tau_Nm(i));
  r.add3(cmd_.base_twist_body);
  r.add(st.admittance_on), r.add(st.behaviour), r.add(static_cast<int>(st.priority)), r.add(st.gripper_closed);
  r.add(w.grasped()), r.add(st.eta_base), r.add(st.eta_arm), r.add(st.faults);
  for (int i = 0; i < 4; ++i) r.add(human_out_.pins[i]);
  const PaintHit& hit = painter_->lastHit();
  r.add(human_out_.spray_on), r.add(hit.valid);
  r.add3(hit.valid ? hit.p : Vec3::Zero());
  r.add3(human_out_.hand_target.p);
  const MannequinPose& mp = human_->mannequin().pose();
  r.add(mp.shoulder_flex_rad), r.add(mp.elbow_flex_rad), r.add(mp.knee_flex_rad);
  log_->buffer += log_->row;
  log_->buffer += '\n';
  if (log_->buffer.size() > (1 << 16)) {
    log_->trajectory->stream() << log_->buffer;
    log_->buffer.clear();
  }
}

void Run::tick(double t) {
  using Clock = std::chrono::steady_clock;
  RunProfile* prof = opt_.profile;
  Clock::time_point mark = prof ? Clock::now() : Clock::time_point{};
  auto lap = [&](double RunProfile::*phase) {
    if (!prof) return;
    const Clock::time_point now = Clock::now();
    prof->*phase += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  World& w = *world_;
  human_out_ = human_->update(t, w);
  w.setHandleWrench(human_out_.force_N, human_out_.moment_Nm);
  have_msg_ = ticks_ % 5 == 0 && board_->sample(t, human_out_.pins, &msg_);  // the board runs at 200 Hz
  lap(&RunProfile::human_s);
  const RobotState state = w.readState();
  ft_ = w.readFt();
  lap(&RunProfile::world_io_s);
  cmd_ = controller_->update(t, state, ft_, have_msg_ ? &msg_ : nullptr);
  lap(&RunProfile::controller_s);
  const WorldEvents wev = w.applyCommand(cmd_);
  grasps_ += wev.grasped;
  lap(&RunProfile::world_io_s);
  const Pose nozzle = w.nozzle();
  painter_->update(t, w.model(), w.data(), nozzle.p, nozzle.q * Vec3::UnitZ(), human_out_.spray_on);
  lap(&RunProfile::painter_s);
  logEvents(t, controller_->lastEvents(), wev);
  pins_prev_ = human_out_.pins;
  if (log_->trajectory && ticks_ % log_->every_ticks == 0) writeTrajectoryRow(t);
  lap(&RunProfile::log_s);

  // Metrics of this tick.
  const Vec3 base = w.basePose();
  base_travel_m_ += (base.head<2>() - prev_base_.head<2>()).norm();
  prev_base_ = base;
  if (time_to_target_s_ < 0 && (base.head<2>() - target_xy_.head<2>()).norm() < sc_.metrics.target_radius_m)
    time_to_target_s_ = t;
  const double f = human_out_.force_N.norm();
  max_force_N_ = std::max(max_force_N_, f);
  sum_force_N_ += f;
  // Stability: judged on the late part of the run, after what the script excited has had time
  // to decay. High-pass power fraction over the second half, force spread over the last quarter.
  const double alpha = 1.0 - std::exp(-2.0 * M_PI * sc_.metrics.oscillation_cutoff_hz * w.model()->opt.timestep);
  force_lp_ += alpha * (human_out_.force_N - force_lp_);
  if (t >= 0.5 * sc_.duration_s) {
    force_hp_sq_sum_ += (human_out_.force_N - force_lp_).squaredNorm();
    force_sum_ += human_out_.force_N;
    force_sq_sum_ += human_out_.force_N.squaredNorm();
    ++late_ticks_;
  }
  if (t >= 0.75 * sc_.duration_s) {
    last_sum_ += human_out_.force_N;
    last_sq_sum_ += human_out_.force_N.squaredNorm();
    ++last_ticks_;
  }
  const Vec7 q = w.armQ();
  bool joint_bad = false, vel_bad = false, tau_bad = false;
  for (int i = 0; i < 7; ++i) {
    joint_bad |= q(i) < w.armLower()[i] - kJointLimitMargin_rad || q(i) > w.armUpper()[i] + kJointLimitMargin_rad;
    vel_bad |= std::abs(state.qd_radps(i)) > kPandaMaxVelocity_radps[i];
    tau_bad |= std::abs(cmd_.tau_Nm(i)) > sc_.controller.torque.max_Nm(i) + 1e-9;
  }
  joint_violations_ += joint_bad;
  velocity_violations_ += vel_bad;
  torque_violations_ += tau_bad;
  ++ticks_;
  lap(&RunProfile::other_s);
}

std::vector<std::pair<std::string, double>> Run::computeMetrics() const {
  std::vector<std::pair<std::string, double>> m;
  const double n = static_cast<double>(std::max(1L, ticks_));
  const double nl = static_cast<double>(std::max(1L, late_ticks_));
  const double total_power = force_sq_sum_ / nl - (force_sum_ / nl).squaredNorm();
  const double nq = static_cast<double>(std::max(1L, last_ticks_));
  const double last_var = std::max(0.0, last_sq_sum_ / nq - (last_sum_ / nq).squaredNorm());
  const Vec3 base = world_->basePose();
  m.emplace_back("duration_s", world_->time());
  m.emplace_back("base.travel_m", base_travel_m_);
  m.emplace_back("base.time_to_target_s", time_to_target_s_);
  m.emplace_back("base.final_distance_to_target_m", (base.head<2>() - target_xy_.head<2>()).norm());
  m.emplace_back("human.max_force_N", max_force_N_);
  m.emplace_back("human.mean_force_N", sum_force_N_ / n);
  m.emplace_back("tcp.max_speed_mps", max_tcp_speed_);
  m.emplace_back("limits.joint_violations", static_cast<double>(joint_violations_));
  m.emplace_back("limits.torque_violations", static_cast<double>(torque_violations_));
  m.emplace_back("limits.velocity_violations", static_cast<double>(velocity_violations_));
  m.emplace_back("stability.oscillation_index", total_power > 1e-12 ? force_hp_sq_sum_ / nl / total_power : 0.0);
  m.emplace_back("stability.late_force_std_N", std::sqrt(last_var));
  m.emplace_back("controller.fault_events", controller_->status().fault_events);
  m.emplace_back("controller.ignored_messages", controller_->status().ignored_messages);
  m.emplace_back("grasp.count", static_cast<double>(grasps_));
  m.emplace_back("paint.overspray_fraction", painter_->oversprayFraction());
  m.emplace_back("paint.hits", static_cast<double>(painter_->totalHits()));
  for (size_t i = 0; i < painter_->paths().size(); ++i) {
    const PathMetrics pm = painter_->metrics(static_cast<int>(i));
    const std::string p = "paint." + painter_->paths()[i].name + ".";
    m.emplace_back(p + "coverage", pm.coverage);
    m.emplace_back(p + "mean_deviation_m", pm.mean_deviation_m);
    m.emplace_back(p + "max_deviation_m", pm.max_deviation_m);
    m.emplace_back(p + "passes", pm.passes);
  }
  return m;
}

RunResult Run::execute() {
  RunResult res;
  const bool files = !opt_.output_dir.empty();
  if (files) {
    if (opt_.write_trajectory) {
      log_->trajectory = std::make_unique<AtomicFile>(opt_.output_dir + "/trajectory.csv");
      log_->trajectory->stream() << trajectoryHeader();
    }
    log_->events = std::make_unique<AtomicFile>(opt_.output_dir + "/events.csv");
    log_->events->stream() << "time_s,kind,detail\n";
  }
  const auto wall0 = std::chrono::steady_clock::now();
  auto last_progress = wall0;
  const double dt = world_->model()->opt.timestep;
  const long total_ticks = std::lround(sc_.duration_s / dt);
  const int nv = world_->model()->nv;
  for (long k = 0; k < total_ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    tick(t);
    if (opt_.profile) {
      const auto p0 = std::chrono::steady_clock::now();
      world_->step();
      opt_.profile->physics_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
      ++opt_.profile->ticks;
    } else {
      world_->step();
    }
    if (k % 10 == 0) max_tcp_speed_ = std::max(max_tcp_speed_, world_->tcpVelocity().norm());
    if (opt_.observer) opt_.observer->onStep(*this, world_->time());
    const mjData* d = world_->data();
    bool bad = d->warning[mjWARN_BADQACC].number > 0;
    for (int i = 0; i < nv && !bad; ++i) bad = !std::isfinite(d->qacc[i]);
    if (bad || d->warning[mjWARN_CNSTRFULL].number > 0) {
      char buf[160];
      // (MuJoCo resets mjData when it rejects an acceleration: report the loop's own clock)
      std::snprintf(buf, sizeof buf, "diverged at t = %.3f s: %s", t + dt,
                    bad ? "non-finite or rejected accelerations (qacc)" : "constraint buffer full");
      res.failure = buf;
      res.exit_code = 3;
      break;
    }
    if (opt_.progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress > std::chrono::milliseconds(500) || k + 1 == total_ticks) {
        last_progress = now;
        const double wall = std::chrono::duration<double>(now - wall0).count();
        std::fprintf(stderr, "\r  sim %6.1f / %.1f s   real-time factor %5.2fx ", d->time, sc_.duration_s,
                     wall > 0 ? d->time / wall : 0.0);
        std::fflush(stderr);
      }
    }
  }
  if (opt_.progress) std::fprintf(stderr, "\n");
  res.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  res.sim_time_s = world_->time();
  res.metrics = computeMetrics();

  if (res.exit_code == 0) {
    for (const ExpectRule& r : sc_.expect) {
      const double v = res.metric(r.metric);
      char buf[200];
      if (r.has_min && !(v >= r.min)) {
        std::snprintf(buf, sizeof buf, "%s = %.6g < min %.6g", r.metric.c_str(), v, r.min);
        res.failed_expectations.push_back(buf);
      }
      if (r.has_max && !(v <= r.max)) {
        std::snprintf(buf, sizeof buf, "%s = %.6g > max %.6g", r.metric.c_str(), v, r.max);
        res.failed_expectations.push_back(buf);
      }
    }
    if (!res.failed_expectations.empty()) res.exit_code = 1;
  }

  if (files) {
    if (log_->trajectory) {
      log_->trajectory->stream() << log_->buffer;
      log_->buffer.clear();
      log_->trajectory->commit();  // a failed run keeps its partial trajectory
    }
    log_->events->commit();
    std::ostringstream js;
    js << "{\n  \"scenario\": \"" << sc_.name << "\",\n  \"status\": \""
       << (res.exit_code == 0 ? "ok" : res.exit_code == 1 ? "expectation_failed" : "failed") << "\",\n";
    js << "  \"failure\": \"" << res.failure << "\",\n  \"failed_expectations\": [";
    for (size_t i = 0; i < res.failed_expectations.size(); ++i)
      js << (i ? ", " : "") << "\"" << res.failed_expectations[i] << "\"";
    js << "],\n  \"metrics\": {\n";
    for (size_t i = 0; i < res.metrics.size(); ++i)
      js << "    \"" << res.metrics[i].first << "\": " << jsonNumber(res.metrics[i].second)
         << (i + 1 < res.metrics.size() ? ",\n" : "\n");
    js << "  }\n}\n";
    writeFileAtomically(opt_.output_dir + "/metrics.json", js.str());
    YAML::Emitter e;
    e << sc_.resolved;
    writeFileAtomically(opt_.output_dir + "/scenario.resolved.yaml", std::string(e.c_str()) + "\n");
  }
  return res;
}

}  // namespace mocaman
