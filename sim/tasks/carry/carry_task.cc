#include "sim/tasks/carry/carry_task.h"

#include "sim/world/mj_handles.h"
#include "sim/world/world.h"

namespace mocaman {

CarryTask::CarryTask(const mjModel* m, const mjData* d, const CarryConfig& config, int tool_body)
    : tool_body_(tool_body) {
  const int site = mjIdOrThrow(m, mjOBJ_SITE, config.dropoff_site);
  dropoff_ = Eigen::Map<const Vec3>(d->site_xpos + 3 * site);
  tool_p_ = Eigen::Map<const Vec3>(d->xpos + 3 * tool_body_);
}

Pose CarryTask::toolFrame(const World& world) const {
  const mjData* d = world.data();
  Pose p;
  p.p = Eigen::Map<const Vec3>(d->xpos + 3 * tool_body_);
  p.q = Eigen::Quaterniond(d->xquat[4 * tool_body_], d->xquat[4 * tool_body_ + 1], d->xquat[4 * tool_body_ + 2],
                           d->xquat[4 * tool_body_ + 3]);
  return p;
}

void CarryTask::update(double t, const World& world, bool /*tool_on*/) {
  tool_p_ = toolFrame(world).p;
  mjtNum v[6];  // (rot; lin) of the tool body
  mj_objectVelocity(world.model(), world.data(), mjOBJ_BODY, tool_body_, v, 0);
  tool_speed_mps_ = Vec3(v[3], v[4], v[5]).norm();
  held_ = world.grasped();
  if (was_held_ && !held_) release_time_s_ = t;
  was_held_ = held_;
}

void CarryTask::metrics(std::vector<std::pair<std::string, double>>& out) const {
  out.emplace_back("carry.dropoff_error_m", (tool_p_.head<2>() - dropoff_.head<2>()).norm());
  out.emplace_back("carry.released", held_ ? 0.0 : 1.0);
  out.emplace_back("carry.release_time_s", release_time_s_);
  out.emplace_back("carry.tool_speed_end_mps", tool_speed_mps_);
}

std::vector<std::string> CarryTask::columns() const { return {"tool_x_m", "tool_y_m", "tool_z_m"}; }

void CarryTask::columnValues(std::vector<double>& out) const {
  out.push_back(tool_p_.x());
  out.push_back(tool_p_.y());
  out.push_back(tool_p_.z());
}

}  // namespace mocaman
