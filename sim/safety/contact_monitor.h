// ContactMonitor: the contacts that matter for safety, after every physics step. A contact counts
// when it involves a robot geom (the subtree of base_link) or the tool the gripper holds. It
// reports each new touching pair once (an event naming both geoms), keeps the count of such
// onsets, the largest normal force and the first contact time, and gives the external wrench the
// contacts put on the robot (for the Franka reflexes) and whether two robot geoms touch (self
// collision).
#pragma once
#include <mujoco/mujoco.h>

#include <string>
#include <utility>
#include <vector>

#include "controller/eigen_types.h"

namespace mocaman {

struct ContactOnset {
  std::string geom1, geom2;
  double normal_force_N = 0.0;
};

class ContactMonitor {
 public:
  explicit ContactMonitor(const mjModel* m);
  // After mj_step. tool_body: the held tool's body, or -1; holder_body: the robot body the tool
  // is welded to (its contact forces reach the arm there). Appends new pairs to `onsets`.
  void update(const mjModel* m, const mjData* d, int tool_body, int holder_body, std::vector<ContactOnset>& onsets);

  bool selfCollision() const { return self_collision_; }
  // Generalised force (nv entries) of this step's contact forces on the arm (link1 and below: what
  // the Panda's joints feel; the wheels' and the base's contacts move no arm joint and are left
  // out), and the wrench of those forces about `point` (world frame).
  const std::vector<mjtNum>& contactQfrc() const { return qfrc_; }
  Vec6 wrenchAbout(const Vec3& point) const;

  long count() const { return count_; }
  double maxNormalForce() const { return max_force_N_; }
  double maxPenetration() const { return max_penetration_m_; }
  double firstTime() const { return first_time_s_; }
  std::string geomName(const mjModel* m, int geom) const;

 private:
  std::vector<char> robot_body_;  // per body: part of the robot
  std::vector<char> arm_body_;    // per body: moved by the Panda's joints (link1 and below)
  // Touching geom pairs (a few at a time: sorted vectors whose capacity is kept, no allocation
  // per step).
  std::vector<std::pair<int, int>> touching_, now_;
  std::vector<mjtNum> qfrc_;
  std::vector<std::pair<Vec3, Vec3>> forces_;  // (point, force) on the robot, world frame
  bool self_collision_ = false;
  long count_ = 0;
  double max_force_N_ = 0.0, first_time_s_ = -1.0, max_penetration_m_ = 0.0;
};

}  // namespace mocaman
