#include "sim/runner/run.h"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <stdexcept>

#include "sim/io/interrupt.h"
#include "sim/runner/exit_codes.h"
#include "sim/runner/validate.h"
#include "sim/tasks/task_factory.h"

namespace mocaman {

using Clock = std::chrono::steady_clock;

Run::~Run() = default;

Run::Run(const Scenario& scenario, const RunOptions& options) : sc_(scenario), opt_(options) {
  world_ = opt_.compiled ? std::make_unique<World>(sc_.world, opt_.compiled) : std::make_unique<World>(sc_.world);
  task_ = makeTask(sc_.task, *world_);
  const Vec3 target = resolveScenarioNames(sc_, *world_, *task_);
  const double dt = world_->model()->opt.timestep;
  controller_ = std::make_unique<MocaManController>(sc_.controller);
  board_ = std::make_unique<ButtonBoard>(sc_.controller.buttons);
  human_ = std::make_unique<VirtualHuman>(sc_.human, *task_, dt, world_->model());
  metrics_ = std::make_unique<RunMetrics>(sc_, target, *world_);
  trajectory_ = std::make_unique<TrajectoryLog>(*task_, human_->worker() != nullptr,
                                                sc_.controller.stabilizer.kind != StabilizerKind::kNone);
  Vec6 range;
  range << Vec3::Constant(sc_.world.ft.range_force_N), Vec3::Constant(sc_.world.ft.range_torque_Nm);
  faults_ = std::make_unique<FaultInjector>(sc_.faults, sc_.world.seed, range);
  if (world_->hasRobot()) firmware_ = std::make_unique<PandaFirmware>(*world_, sc_.safety);
  log_every_ticks_ = std::max(1L, std::lround(1.0 / (sc_.log_rate_hz * dt)));
}

void Run::tick(double t) {
  RunProfile* prof = opt_.profile;
  Clock::time_point mark = prof ? Clock::now() : Clock::time_point{};
  auto lap = [&](double RunProfile::*phase) {
    if (!prof) return;
    const Clock::time_point now = Clock::now();
    prof->*phase += std::chrono::duration<double>(now - mark).count();
    mark = now;
  };
  World& w = *world_;
  fault_events_.clear();
  faults_->beginTick(t, w, fault_events_);
  human_out_ = human_->update(t, w);
  w.setHandleWrench(human_out_.force_N, human_out_.moment_Nm);
  std::array<bool, 4> pins = human_out_.pins;  // what the board's inputs read
  faults_->pins(pins);
  have_msg_ = ticks_ % 5 == 0 && board_->sample(t, pins, &msg_);  // the board runs at 200 Hz
  faults_->boardMessage(have_msg_, duplicate_pending_);           // a duplicate re-delivers msg_
  lap(&RunProfile::human_s);
  state_ = w.readState();
  const RobotState& state = state_;
  ft_ = w.readFt();
  faults_->ftSample(t, ft_);
  lap(&RunProfile::world_io_s);
  if (w.hasRobot() && !w.armBraked()) {  // after a reflex the user's torque loop is gone
    cmd_ = controller_->update(t, state, ft_, have_msg_ ? &msg_ : nullptr);
    lost_commands_ = faults_->command(cmd_);
  }
  lap(&RunProfile::controller_s);
  const WorldEvents wev = w.applyCommand(cmd_);
  lap(&RunProfile::world_io_s);
  task_->update(t, w, human_out_.spray_on);
  lap(&RunProfile::task_s);
  const ControllerStatus& st = controller_->status();
  for (const FaultTransition& f : fault_events_)
    events_.line(t, f.started ? "fault_start" : "fault_end", faultName(f.fault->kind));
  events_.tick(t, sc_.human, human_out_, have_msg_ ? &msg_ : nullptr, controller_->lastEvents(), st, wev,
               w.hasRobot() ? w.grasp().toolName() : sc_.world.carried_body);
  if (human_out_.timing_error && script_error_.empty()) {
    const ScriptStep& s = sc_.human.script[static_cast<size_t>(human_out_.step)];
    script_error_ = sc_.file + ":" + std::to_string(s.line) + ": field 'human.script." +
                    std::to_string(human_out_.step) + ".at_s': step in the past (at " + std::to_string(s.at_s) +
                    " s, the previous step started later)";
  }
  if (trajectory_->isActive() && ticks_ % log_every_ticks_ == 0)
    trajectory_->write(RowSource{t, w, st, cmd_, ft_, human_out_, human_->mannequin().pose(), *task_,
                                 human_->worker() ? &human_->worker()->state() : nullptr});
  lap(&RunProfile::log_s);
  const WorkPhase phase = walking(st)           ? WorkPhase::kLocomotion
                          : human_out_.spray_on ? WorkPhase::kPainting
                                                : WorkPhase::kOther;
  // A push imposes its force outright (the hand's force is the script's, copied): an input.
  const ScriptStep* now = human_out_.step >= 0 && static_cast<size_t>(human_out_.step) < sc_.human.script.size()
                              ? &sc_.human.script[static_cast<size_t>(human_out_.step)]
                              : nullptr;
  const bool pushing = now && now->kind == StepKind::kPush && human_out_.force_N == now->force_N;
  metrics_->workerInput(human_out_.hand_target.p, pushing ? human_out_.force_N : Vec3::Zero(),
                        human_->worker() ? human_->worker()->state().shoulder_sway_m : Vec3::Zero());
  metrics_->tick(t, w, human_out_.force_N, state, cmd_, wev, human_->worker() ? &human_->worker()->state() : nullptr,
                 phase);
  ++ticks_;
  lap(&RunProfile::other_s);
}

// Locomotion: the robot walked in its locomotion priority, or, alone, the worker's walk step.
bool Run::walking(const ControllerStatus& st) const {
  if (world_->hasRobot()) return st.priority == Priority::kLocomotion;
  return human_out_.step >= 0 && sc_.human.script[static_cast<size_t>(human_out_.step)].kind == StepKind::kWalk &&
         !human_->finished();
}

void Run::step(long k) {
  if (opt_.profile) {
    const auto p0 = Clock::now();
    world_->step();
    opt_.profile->physics_s += std::chrono::duration<double>(Clock::now() - p0).count();
    ++opt_.profile->ticks;
  } else {
    world_->step();
  }
  metrics_->afterStep(k, *world_);
  if (opt_.observer) {
    snapshot();
    opt_.observer->onStep(snap_);
  }
}

void Run::snapshot() {
  const ControllerStatus& st = controller_->status();
  snap_.time_s = world_->time();
  snap_.model = world_->model();
  snap_.data = world_->data();
  snap_.admittance_on = st.admittance_on;
  snap_.behaviour = st.behaviour;
  snap_.priority = st.priority;
  snap_.gripper_closed = st.gripper_closed;
  snap_.holding_tool = world_->grasped();
  snap_.human_force_N = human_out_.force_N;
  snap_.grip_p = world_->handleGrip().p;
  snap_.pins = human_out_.pins;
  snap_.tool_on = human_out_.spray_on;
  snap_.body = &human_->mannequin().pose();
  snap_.spots = &task_->spots();
  snap_.spot_normal = task_->surfaceNormal();
}

bool Run::firmware(double t, RunResult& res) {
  if (!firmware_) return scriptOk(res);  // no robot: no firmware
  const auto t0 = opt_.profile ? Clock::now() : Clock::time_point{};
  contact_onsets_.clear();
  // After an aborting reflex the torque loop is gone: contacts are still watched, reflexes not.
  const bool checking = !world_->armBraked();
  const std::vector<Reflex> reflexes = firmware_->afterStep(*world_, cmd_, lost_commands_, checking, contact_onsets_);
  for (const ContactOnset& c : contact_onsets_) {
    char force[32];
    std::snprintf(force, sizeof force, " %.1f N", c.normal_force_N);
    events_.line(t, "contact", c.geom1 + " " + c.geom2 + force);
  }
  for (const Reflex& r : reflexes) {
    events_.line(t, "reflex", r.text());
    if (sc_.safety.on_reflex == ReflexAction::kLog || world_->armBraked()) continue;
    world_->engageArmBrakes();
    res.exit_code = kExitRunFailed;
    res.failure = "reflex: " + r.text();
    res.outcome = "reflex: " + r.name;
    stop_at_s_ = t + sc_.safety.brake_settle_s;
  }
  if (opt_.profile) opt_.profile->firmware_s += std::chrono::duration<double>(Clock::now() - t0).count();
  return scriptOk(res) && (stop_at_s_ < 0 || t < stop_at_s_ - 1e-9);
}

bool Run::scriptOk(RunResult& res) const {
  if (script_error_.empty()) return true;
  res.exit_code = kExitBadInput;
  res.failure = script_error_;
  res.outcome = "bad_input";
  return false;
}

// A MuJoCo error inside the step (sim/world/mujoco_guard.h) ends the run as a failed one, its
// partial output kept. MuJoCo's mj_checkAcc rejects a non-finite or huge (> mjMAXVAL) acceleration by resetting mjData
// and counting a warning: that count is the test, reported with the loop's own clock.
bool Run::diverged(double t, RunResult& res) const {
  if (!world_->physicsError().empty()) {
    char at[64];
    std::snprintf(at, sizeof at, "MuJoCo error at t = %.3f s: ", t);
    res.failure = at + world_->physicsError();
    res.exit_code = kExitRunFailed;
    res.outcome = "diverged";
    return true;
  }
  const mjData* d = world_->data();
  const bool bad = d->warning[mjWARN_BADQACC].number > 0;
  if (!bad && d->warning[mjWARN_CNSTRFULL].number == 0) return false;
  char buf[160];
  std::snprintf(buf, sizeof buf, "diverged at t = %.3f s: %s", t,
                bad ? "non-finite or rejected accelerations (qacc)" : "constraint buffer full");
  res.failure = buf;
  res.exit_code = kExitRunFailed;
  res.outcome = "diverged";
  return true;
}

void Run::setHandInput(const ExternalHandInput& input) {
  if (!human_->external()) throw std::logic_error("the hand is set from outside only with human.kind: external");
  if (!input.force_N.allFinite() || !input.moment_Nm.allFinite())
    throw std::invalid_argument("the hand's force and moment must be finite");
  human_->setExternalInput(input);
}

// SIGINT or SIGTERM (sim/io/interrupt.h): the run ends at this tick, its result "interrupted" and
// its exit code 128 + the signal; the command decides whether its partial output is kept.
bool Run::interrupted(double t, RunResult& res) const {
  const int sig = stopSignal();
  if (sig == 0) return false;
  char buf[96];
  std::snprintf(buf, sizeof buf, "interrupted by %s at t = %.3f s", signalName(sig), t);
  res.failure = buf;
  res.exit_code = kExitSignalBase + sig;
  res.outcome = "interrupted";
  return true;
}

RunResult Run::execute() {
  start();
  while (advance(total_ticks_)) {
  }
  return finish();
}

void Run::start() {
  if (!opt_.output_dir.empty()) {
    if (opt_.write_trajectory) trajectory_->open(opt_.output_dir + "/trajectory.csv");
    events_.open(opt_.output_dir + "/events.csv");
  }
  wall0_ = last_progress_ = Clock::now();
  total_ticks_ = std::lround(sc_.duration_s / world_->model()->opt.timestep);
  if (opt_.keep_in_memory) {
    trajectory_->keepRows(static_cast<size_t>(total_ticks_ / log_every_ticks_ + 1));
    events_.keepLines();
  }
}

bool Run::advance(long ticks) {
  const double dt = world_->model()->opt.timestep;
  for (long n = 0; n < ticks && !ended_ && ticks_ < total_ticks_; ++n) {
    const long k = ticks_;
    const double t = static_cast<double>(k) * dt;
    tick(t);
    step(k);
    if (diverged(t + dt, res_) || !firmware(t + dt, res_) || interrupted(t + dt, res_)) {
      ended_ = true;
      break;
    }
    // A worker that gave up ends the run as a finished script does (at once when the scenario
    // does not end after its script).
    if ((sc_.end_after_script_s >= 0.0 || human_->gaveUp()) && human_->finished()) {
      if (script_done_s_ < 0.0) script_done_s_ = t;
      if (t + dt - script_done_s_ >= std::max(0.0, sc_.end_after_script_s) - 1e-9) {
        ended_ = true;
        break;
      }
    }
    if (opt_.progress) {
      const auto now = Clock::now();
      if (now - last_progress_ > std::chrono::milliseconds(500) || k + 1 == total_ticks_) {
        last_progress_ = now;
        const double wall = std::chrono::duration<double>(now - wall0_).count();
        std::fprintf(stderr, "\r  sim %6.1f / %.1f s   real-time factor %5.2fx ", world_->time(), sc_.duration_s,
                     wall > 0 ? world_->time() / wall : 0.0);
        std::fflush(stderr);
      }
    }
  }
  if (ticks_ >= total_ticks_) ended_ = true;
  return !ended_;
}

RunResult Run::finish() {
  RunResult res = res_;
  if (opt_.progress) std::fprintf(stderr, "\n");
  res.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0_).count();
  res.sim_time_s = world_->time();
  res.metrics =
      metrics_->values(*world_, controller_->status(), firmware_ ? firmware_->summary() : SafetySummary{}, *task_);
  if (res.outcome.empty())
    res.outcome = human_->gaveUp()      ? std::string("gave_up: ") + human_->gaveUp()
                  : !human_->scripted() ? "ended"
                  : human_->finished()  ? "completed"
                                        : "timeout";
  checkExpectations(sc_.expect, res);
  if (!opt_.output_dir.empty()) {
    if (opt_.write_trajectory) trajectory_->commit();  // a failed run keeps its partial trajectory
    if (opt_.profile) opt_.profile->log_thread_s += trajectory_->writerCpuSeconds();
    events_.commit();
    writeRunReport(opt_.output_dir, sc_, res);
  }
  return res;
}

}  // namespace mocaman
