// Grasp: the gripper holding a tool. The scene names a weld equality "grasp" between the gripper
// body and the tool body (inactive at start), and the tool's grip geom "<tool>_grip". Closing the
// gripper with the grip between the fingers (fingers nearly shut, grip centre near the tcp)
// activates the weld at the present relative pose (no jump); opening releases it. MuJoCo 2.2.2
// keeps eq_active in mjModel, so each run needs its own model copy.
#pragma once
#include <mujoco/mujoco.h>

#include <string>

#include "controller/eigen_types.h"

namespace mocaman {

struct GraspConfig {
  double grip_distance_m = 0.03;  // grip centre to tcp, to count as "between the fingers"
  double max_opening_m = 0.012;   // finger opening below which the gripper holds
};

struct GraspEvents {
  bool grasped = false;
  bool released = false;
};

class Grasp {
 public:
  Grasp(mjModel* m, const GraspConfig& config);
  void reset();  // released (the model's weld off)
  // Every step, with the gripper command and the present tcp.
  GraspEvents update(const mjData* d, bool close_cmd, double finger_opening_m, const Vec3& tcp_p);
  bool holding() const { return m_->eq_active[eq_] != 0; }
  const std::string& toolName() const { return tool_name_; }
  int toolBody() const { return body_tool_; }

 private:
  mjModel* m_;
  GraspConfig cfg_;
  int eq_, body_gripper_, body_tool_, geom_grip_;
  std::string tool_name_;
  bool closed_cmd_ = false;
};

}  // namespace mocaman
