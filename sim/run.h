// Run: one closed-loop run of a scenario, stepped in lock-step from simulated time (1 ms):
//   human (script, hand impedance) -> handle wrench and button pins
//   button board at 200 Hz -> messages; drivers -> RobotState, FtSample
//   MocaManController::update -> Command -> world (arm torques, base loop, gripper, grasp)
//   painter (nozzle ray) ; log at the log rate ; mj_step
// It writes trajectory.csv, events.csv, metrics.json and scenario.resolved.yaml (each written
// atomically) and reports the exit code of design.md §5. Observers (video) see every tick and
// cannot change the physics.
#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "controller/button_board.h"
#include "controller/moca_man_controller.h"
#include "sim/human.h"
#include "sim/painting.h"
#include "sim/scenario.h"
#include "sim/world.h"

namespace mocaman {

class Run;

// Called after every physics step; `t` is simulated time.
struct RunObserver {
  virtual ~RunObserver() = default;
  virtual void onStep(const Run& run, double t) = 0;
};

// Where the time of a run goes (RunOptions::profile): seconds per phase, summed over ticks.
struct RunProfile {
  double human_s = 0, controller_s = 0, world_io_s = 0, painter_s = 0, log_s = 0, physics_s = 0, other_s = 0;
  long ticks = 0;
};

struct RunOptions {
  std::string output_dir;          // empty: write no files
  bool write_trajectory = true;
  bool progress = false;           // sim time / total and real-time factor on stderr
  RunObserver* observer = nullptr;
  const mjModel* compiled = nullptr;  // share a compiled model (sweeps)
  RunProfile* profile = nullptr;      // time each phase of the loop (mocaman bench)
};

struct RunResult {
  int exit_code = 0;                  // 0 ok, 1 expectation failed, 3 run failed
  std::string failure;                // why the run failed (exit 3)
  std::vector<std::pair<std::string, double>> metrics;
  std::vector<std::string> failed_expectations;
  double sim_time_s = 0.0, wall_time_s = 0.0;
  double metric(const std::string& name) const;  // NaN if absent
};

// All metric names a scenario on this model reports (expect: may use any of them).
std::vector<std::string> metricNames(const Painter& painter);

class Run {
 public:
  // Builds the world, controller, human and painter; checks every name the scenario uses
  // (paths, sites, metrics). Throws ConfigError before anything is written.
  Run(const Scenario& scenario, const RunOptions& options);
  ~Run();
  RunResult execute();

  const Scenario& scenario() const { return sc_; }
  const World& world() const { return *world_; }
  const Painter& painter() const { return *painter_; }
  const VirtualHuman& human() const { return *human_; }
  const HumanOutput& humanOutput() const { return human_out_; }
  const MocaManController& controller() const { return *controller_; }
  const Command& command() const { return cmd_; }

 private:
  struct Log;
  void tick(double t);
  void logEvents(double t, const ModeEvents& ev, const WorldEvents& wev);
  void writeTrajectoryRow(double t);
  std::vector<std::pair<std::string, double>> computeMetrics() const;

  Scenario sc_;
  RunOptions opt_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Painter> painter_;
  std::unique_ptr<VirtualHuman> human_;
  std::unique_ptr<MocaManController> controller_;
  std::unique_ptr<ButtonBoard> board_;
  std::unique_ptr<Log> log_;
  HumanOutput human_out_;
  Command cmd_;
  FtSample ft_;
  ButtonMsg msg_;
  bool have_msg_ = false;
  std::array<bool, 4> pins_prev_{};
  uint32_t fault_events_seen_ = 0;
  // Metric accumulators
  Vec3 target_xy_ = Vec3::Zero();
  double base_travel_m_ = 0.0, time_to_target_s_ = -1.0, max_force_N_ = 0.0, sum_force_N_ = 0.0;
  double max_tcp_speed_ = 0.0;
  long ticks_ = 0, joint_violations_ = 0, torque_violations_ = 0, velocity_violations_ = 0, grasps_ = 0;
  Vec3 prev_base_ = Vec3::Zero();
  Vec3 force_lp_ = Vec3::Zero(), force_sum_ = Vec3::Zero();
  double force_sq_sum_ = 0.0, force_hp_sq_sum_ = 0.0;
  Vec3 last_sum_ = Vec3::Zero();
  double last_sq_sum_ = 0.0;
  long late_ticks_ = 0, last_ticks_ = 0;
};

}  // namespace mocaman
