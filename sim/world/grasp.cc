#include "sim/world/grasp.h"

#include <stdexcept>

#include "sim/world/mj_handles.h"

namespace mocaman {
namespace {
Eigen::Quaterniond bodyQuat(const mjData* d, int b) {
  return Eigen::Quaterniond(d->xquat[4 * b], d->xquat[4 * b + 1], d->xquat[4 * b + 2], d->xquat[4 * b + 3]);
}
}  // namespace

Grasp::Grasp(mjModel* m, const GraspConfig& config) : m_(m), cfg_(config) {
  eq_ = mjIdOrThrow(m, mjOBJ_EQUALITY, "grasp");
  if (m->eq_type[eq_] != mjEQ_WELD) throw std::runtime_error("equality 'grasp' is not a weld");
  body_gripper_ = m->eq_obj1id[eq_];
  body_tool_ = m->eq_obj2id[eq_];
  if (body_tool_ <= 0) throw std::runtime_error("weld 'grasp' must name the tool as body2");
  tool_name_ = mj_id2name(m, mjOBJ_BODY, body_tool_);
  geom_grip_ = mjIdOrThrow(m, mjOBJ_GEOM, tool_name_ + "_grip");
}

void Grasp::reset() {
  m_->eq_active[eq_] = 0;
  closed_cmd_ = false;
}

GraspEvents Grasp::update(const mjData* d, bool close_cmd, double finger_opening_m, const Vec3& tcp_p) {
  GraspEvents ev;
  if (close_cmd != closed_cmd_) {
    closed_cmd_ = close_cmd;
    if (!close_cmd && holding()) {
      m_->eq_active[eq_] = 0;
      ev.released = true;
    }
  }
  if (!closed_cmd_ || holding() || finger_opening_m >= cfg_.max_opening_m) return ev;
  const Vec3 grip = Eigen::Map<const Vec3>(d->geom_xpos + 3 * geom_grip_);
  if ((grip - tcp_p).norm() >= cfg_.grip_distance_m) return ev;
  // Weld at the present relative pose of the tool in the gripper frame.
  const Eigen::Quaterniond q1 = bodyQuat(d, body_gripper_), q2 = bodyQuat(d, body_tool_);
  const Vec3 rel_p = q1.conjugate() * (Eigen::Map<const Vec3>(d->xpos + 3 * body_tool_) -
                                       Eigen::Map<const Vec3>(d->xpos + 3 * body_gripper_));
  const Eigen::Quaterniond rel_q = q1.conjugate() * q2;
  mjtNum* data = m_->eq_data + mjNEQDATA * eq_;  // anchor(3), relpose pos(3) quat(4), torquescale
  for (int i = 0; i < 3; ++i) data[i] = 0.0;
  for (int i = 0; i < 3; ++i) data[3 + i] = rel_p(i);
  data[6] = rel_q.w();
  data[7] = rel_q.x();
  data[8] = rel_q.y();
  data[9] = rel_q.z();
  m_->eq_active[eq_] = 1;
  ev.grasped = true;
  return ev;
}

}  // namespace mocaman
