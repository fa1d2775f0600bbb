#include "sim/runner/run.h"

#include <chrono>
#include <cmath>
#include <cstdio>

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
  human_ = std::make_unique<VirtualHuman>(sc_.human, *task_, dt);
  metrics_ = std::make_unique<RunMetrics>(sc_, target, *world_);
  trajectory_ = std::make_unique<TrajectoryLog>(*task_);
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
  lap(&RunProfile::world_io_s);
  task_->update(t, w, human_out_.spray_on);
  lap(&RunProfile::task_s);
  const ControllerStatus& st = controller_->status();
  events_.tick(t, sc_.human, human_out_, have_msg_ ? &msg_ : nullptr, controller_->lastEvents(), st, wev,
               w.grasp().toolName());
  if (trajectory_->isOpen() && ticks_ % log_every_ticks_ == 0)
    trajectory_->write(RowSource{t, w, st, cmd_, ft_, human_out_, human_->mannequin().pose(), *task_});
  lap(&RunProfile::log_s);
  metrics_->tick(t, w, human_out_.force_N, state, cmd_, wev);
  ++ticks_;
  lap(&RunProfile::other_s);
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

// MuJoCo rejects a non-finite acceleration by resetting mjData: report the loop's own clock.
bool Run::diverged(double t, RunResult& res) const {
  const mjData* d = world_->data();
  bool bad = d->warning[mjWARN_BADQACC].number > 0;
  for (int i = 0; i < world_->model()->nv && !bad; ++i) bad = !std::isfinite(d->qacc[i]);
  if (!bad && d->warning[mjWARN_CNSTRFULL].number == 0) return false;
  char buf[160];
  std::snprintf(buf, sizeof buf, "diverged at t = %.3f s: %s", t,
                bad ? "non-finite or rejected accelerations (qacc)" : "constraint buffer full");
  res.failure = buf;
  res.exit_code = kExitRunFailed;
  return true;
}

RunResult Run::execute() {
  RunResult res;
  const bool files = !opt_.output_dir.empty();
  if (files) {
    if (opt_.write_trajectory) trajectory_->open(opt_.output_dir + "/trajectory.csv");
    events_.open(opt_.output_dir + "/events.csv");
  }
  const auto wall0 = Clock::now();
  auto last_progress = wall0;
  const double dt = world_->model()->opt.timestep;
  const long total_ticks = std::lround(sc_.duration_s / dt);
  for (long k = 0; k < total_ticks; ++k) {
    const double t = static_cast<double>(k) * dt;
    tick(t);
    step(k);
    if (diverged(t + dt, res)) break;
    if (opt_.progress) {
      const auto now = Clock::now();
      if (now - last_progress > std::chrono::milliseconds(500) || k + 1 == total_ticks) {
        last_progress = now;
        const double wall = std::chrono::duration<double>(now - wall0).count();
        std::fprintf(stderr, "\r  sim %6.1f / %.1f s   real-time factor %5.2fx ", world_->time(), sc_.duration_s,
                     wall > 0 ? world_->time() / wall : 0.0);
        std::fflush(stderr);
      }
    }
  }
  if (opt_.progress) std::fprintf(stderr, "\n");
  res.wall_time_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  res.sim_time_s = world_->time();
  res.metrics = metrics_->values(*world_, controller_->status(), *task_);
  checkExpectations(sc_.expect, res);
  if (files) {
    if (opt_.write_trajectory) trajectory_->commit();  // a failed run keeps its partial trajectory
    events_.commit();
    writeRunReport(opt_.output_dir, sc_, res);
  }
  return res;
}

}  // namespace mocaman
