#include "sim/safety/panda_firmware.h"

#include "sim/world/mj_handles.h"
#include "sim/world/world.h"

namespace mocaman {

Vec7 hingeTorquesOfWrench(const mjData* d, const std::vector<int>& joints, const Vec3& point, const Vec3& force,
                          const Vec3& moment) {
  Vec7 tau;
  for (int i = 0; i < kArmDof; ++i) {
    const size_t j = static_cast<size_t>(joints[static_cast<size_t>(i)]);
    const Vec3 axis = Eigen::Map<const Vec3>(d->xaxis + 3 * j), anchor = Eigen::Map<const Vec3>(d->xanchor + 3 * j);
    tau(i) = axis.dot((point - anchor).cross(force) + moment);
  }
  return tau;
}

PandaFirmware::PandaFirmware(const World& world, const SafetyConfig& config) : cfg_(config), contacts_(world.model()) {
  const mjModel* m = world.model();
  for (int i = 0; i < kArmDof; ++i) {
    arm_joints_.push_back(mjIdOrThrow(m, mjOBJ_JOINT, "panda_joint" + std::to_string(i + 1)));
    arm_dofs_.push_back(m->jnt_dofadr[arm_joints_.back()]);
  }
  body_gripper_ = mjIdOrThrow(m, mjOBJ_BODY, "gripper");
  body_handle_ = mjIdOrThrow(m, mjOBJ_BODY, "handle");
}

std::vector<Reflex> PandaFirmware::afterStep(const World& world, const Command& cmd, int lost, bool check_reflexes,
                                             std::vector<ContactOnset>& onsets) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  const int tool = world.grasped() ? world.grasp().toolBody() : -1;
  contacts_.update(m, d, tool, body_gripper_, onsets);
  if (!check_reflexes) return {};

  // External joint torques: the contacts plus the worker's wrench on the handle (what Franka's
  // estimator attributes to the outside: the payload is configured, so the tool's weight is not).
  // The handle hangs below all seven hinges: its wrench acts at its centre of mass.
  const mjtNum* f = d->xfrc_applied + 6 * body_handle_;
  const Vec3 force(f[0], f[1], f[2]), moment(f[3], f[4], f[5]);
  const Vec3 c = Eigen::Map<const Vec3>(d->xipos + 3 * body_handle_);
  const std::vector<mjtNum>& contact_qfrc = contacts_.contactQfrc();
  FirmwareInputs in;
  in.tau_ext = hingeTorquesOfWrench(d, arm_joints_, c, force, moment);
  for (int i = 0; i < kArmDof; ++i)
    in.tau_ext(i) += contact_qfrc[static_cast<size_t>(arm_dofs_[static_cast<size_t>(i)])];
  const Vec3 tcp = world.tcpPosition();
  in.f_ext = contacts_.wrenchAbout(tcp);
  in.f_ext.head<3>() += force;
  in.f_ext.tail<3>() += moment + (c - tcp).cross(force);
  in.q = world.armQ();
  in.dq = world.armQd();
  in.tau_d = cmd.tau_Nm;
  in.tau_d_prev = started_ ? tau_prev_ : cmd.tau_Nm;
  started_ = true;
  tau_prev_ = cmd.tau_Nm;
  const Vec6 v = world.tcpTwist();
  in.tcp_v = v.head<3>();
  in.tcp_w = v.tail<3>();
  in.self_collision = contacts_.selfCollision();
  in.lost_commands = lost;
  in.dt = m->opt.timestep;

  std::vector<Reflex> started;
  const Reflex r = checkReflexes(cfg_, in);
  std::set<std::string> now;
  if (r.tripped) now.insert(r.name);
  for (const std::string& name : now)
    if (!active_.count(name)) {
      started.push_back(r);
      ++reflexes_;
      if (first_reflex_s_ < 0) first_reflex_s_ = d->time;
    }
  active_.swap(now);
  return started;
}

SafetySummary PandaFirmware::summary() const {
  SafetySummary s;
  s.reflexes = reflexes_;
  s.first_reflex_s = first_reflex_s_;
  s.contacts = contacts_.count();
  s.max_contact_force_N = contacts_.maxNormalForce();
  s.max_penetration_m = contacts_.maxPenetration();
  s.first_contact_s = contacts_.firstTime();
  return s;
}

}  // namespace mocaman
