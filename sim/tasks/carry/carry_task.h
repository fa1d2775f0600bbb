// CarryTask: grasp the sprayer at its stand, walk it to the drop-off table and set it down there
// (site "dropoff" on the table top). It needs no painting: proof that the runner, the human and the
// renderer know a task only through the Task interface. Metrics: carry.dropoff_error_m (horizontal
// distance of the released tool to the drop-off mark at the end), carry.released (1 when the tool
// ends released), carry.release_time_s (last release, -1 if none), carry.tool_speed_end_mps (the
// tool's speed at the end: ~0 once it rests on the table).
#pragma once
#include <mujoco/mujoco.h>

#include <string>

#include "sim/tasks/task.h"

namespace mocaman {

struct CarryConfig {
  std::string dropoff_site = "dropoff";
};

class CarryTask : public Task {
 public:
  CarryTask(const mjModel* m, const mjData* d, const CarryConfig& config, int tool_body);

  void update(double t, const World& world, bool tool_on) override;
  void metrics(std::vector<std::pair<std::string, double>>& out) const override;
  std::vector<std::string> columns() const override;
  void columnValues(std::vector<double>& out) const override;
  Pose toolFrame(const World& world) const override;

 private:
  int tool_body_;
  Vec3 dropoff_ = Vec3::Zero();
  Vec3 tool_p_ = Vec3::Zero();
  double tool_speed_mps_ = 0.0;
  bool held_ = false, was_held_ = false;
  double release_time_s_ = -1.0;
};

}  // namespace mocaman
