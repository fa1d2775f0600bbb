// RunMetrics: the scenario-independent metrics of a run, accumulated tick by tick (base travel
// and target, human force, limit violations, stability of the late run), plus the task's. The
// names come from the same list as the values (values() of a fresh accumulator), so they cannot
// drift apart.
#pragma once
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "controller/band_power.h"
#include "controller/types.h"
#include "sim/analysis/coupled_mode.h"
#include "sim/human/worker.h"
#include "sim/safety/panda_firmware.h"
#include "sim/scenario/scenario.h"
#include "sim/tasks/task.h"
#include "sim/world/world.h"

namespace mocaman {

using MetricList = std::vector<std::pair<std::string, double>>;

// What the worker is doing, for per-phase load metrics: walking the robot (locomotion priority)
// or painting (spraying); else neither.
enum class WorkPhase { kOther, kLocomotion, kPainting };

class RunMetrics {
 public:
  RunMetrics(const Scenario& scenario, const Vec3& target_xy, const World& world);
  // After the controller's command of tick t.
  void tick(double t, const World& world, const Vec3& human_force_N, const RobotState& state, const Command& cmd,
            const WorldEvents& wev, const WorkerState* worker = nullptr, WorkPhase phase = WorkPhase::kOther);
  // Every tick: the worker's own input (its intended hand position; a force it imposes outright;
  // its gait's sway of the shoulder), which the stability verdict separates the forced response
  // from (coupled_mode.h).
  void workerInput(const Vec3& hand_target_m, const Vec3& imposed_force_N, const Vec3& shoulder_sway_m) {
    input_ << hand_target_m, imposed_force_N, shoulder_sway_m;
  }
  // After every physics step (sampled, as the first wave did, every 10th step).
  void afterStep(long k, const World& world);
  MetricList values(const World& world, const ControllerStatus& status, const SafetySummary& safety,
                    const Task& task) const;
  // All metric names a scenario with this task reports (expect: may use any of them).
  static std::vector<std::string> names(const Scenario& scenario, const World& world, const Task& fresh_task);

 private:
  const Scenario* sc_;
  Vec3 target_xy_, prev_base_;
  double alpha_osc_ = 0.0;
  double base_travel_m_ = 0.0, time_to_target_s_ = -1.0, max_force_N_ = 0.0, sum_force_N_ = 0.0;
  double max_tcp_speed_ = 0.0;
  long ticks_ = 0, joint_violations_ = 0, torque_violations_ = 0, velocity_violations_ = 0, grasps_ = 0;
  Vec3 force_lp_ = Vec3::Zero(), force_sum_ = Vec3::Zero(), last_sum_ = Vec3::Zero();
  double force_sq_sum_ = 0.0, force_hp_sq_sum_ = 0.0, last_sq_sum_ = 0.0;
  long late_ticks_ = 0, last_ticks_ = 0;
  BandForceRms band_;  // the coupled-instability detector
  WorkerInput input_ = WorkerInput::Zero();
  CoupledModeSplit split_;  // ... and the verdict that separates a coupled mode from forced sway
  WorkerLoads loads_;       // the worker's load proxies (%MVC), overall and per phase
};

}  // namespace mocaman
