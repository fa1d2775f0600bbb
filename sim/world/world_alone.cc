// The World without a robot (world.h, "Without a robot"): the worker's trunk is the base, its
// grip the handle and the tcp, and the tool it carries follows its hand.
#include <cmath>
#include <stdexcept>

#include "sim/world/contact_pairs.h"
#include "sim/world/world.h"

namespace mocaman {

void World::resolveAlone() {
  const int trunk = mjIdOrThrow(m_, mjOBJ_BODY, "worker_trunk");
  trunk_mocap_ = m_->body_mocapid[trunk];
  if (trunk_mocap_ < 0) throw std::runtime_error(cfg_.model_path + ": 'worker_trunk' must be a mocap body");
  site_tcp_ = site_ft_ = site_handle_grip_ = site("worker_grip");
  body_handle_ = mjIdOrThrow(m_, mjOBJ_BODY, "worker_hand");
  const int tool = mj_name2id(m_, mjOBJ_BODY, cfg_.carried_body.c_str());
  if (tool < 0) throw std::runtime_error(cfg_.model_path + ": no body '" + cfg_.carried_body + "' to carry");
  const int joint = m_->body_jntadr[tool];
  if (m_->body_jntnum[tool] != 1 || m_->jnt_type[joint] != mjJNT_FREE)
    throw std::runtime_error(cfg_.model_path + ": the carried body '" + cfg_.carried_body + "' needs a free joint");
  if (std::abs(m_->body_subtreemass[tool] - cfg_.carried_mass_kg) > 1e-9)
    throw std::runtime_error(cfg_.model_path + ": held_tool.mass_kg " + std::to_string(cfg_.carried_mass_kg) +
                             " is not the mass of '" + cfg_.carried_body + "' (" +
                             std::to_string(m_->body_subtreemass[tool]) + " kg)");
  carried_body_ = tool;
  carried_qpos_ = m_->jnt_qposadr[joint];
  carried_dof_ = m_->jnt_dofadr[joint];
  // Held, not collided: the hand's hold replaces the stand's and the fingers' contacts.
  disableGeomContacts(m_, [&](int g) { return m_->geom_bodyid[g] == tool; });
  steps_per_period_ = 1;
}

Vec3 World::trunkPose() const {
  const mjtNum* p = d_->mocap_pos + 3 * trunk_mocap_;
  const mjtNum* q = d_->mocap_quat + 4 * trunk_mocap_;  // (w, x, y, z), a rotation about z
  return Vec3(p[0], p[1], 2.0 * std::atan2(q[3], q[0]));
}

// From the same kinematics as its nozzle's (the worker aims the nozzle through this grip).
Pose World::carriedPose() const {
  Pose p;
  p.p = Eigen::Map<const Vec3>(d_->xpos + 3 * carried_body_);
  p.q = Eigen::Quaterniond(d_->xquat[4 * carried_body_], d_->xquat[4 * carried_body_ + 1],
                           d_->xquat[4 * carried_body_ + 2], d_->xquat[4 * carried_body_ + 3]);
  return p;
}

// After each step: the tool's origin (its grip centre) where the worker's grip point is, at the
// orientation the worker's wrist holds it (holdCarried), at rest (its own dynamics never act: its mass is the arm's
// payload). (The hand is the one of this step's kinematics: the tool, and what the task sees of it, follow one step
// later.)
void World::placeCarried() {
  mjtNum* q = d_->qpos + carried_qpos_;
  const mjtNum* grip = d_->site_xpos + 3 * site_handle_grip_;
  q[0] = grip[0], q[1] = grip[1], q[2] = grip[2];
  q[3] = carried_q_.w(), q[4] = carried_q_.x(), q[5] = carried_q_.y(), q[6] = carried_q_.z();
  for (int i = 0; i < 6; ++i) d_->qvel[carried_dof_ + i] = 0.0;
}

}  // namespace mocaman
