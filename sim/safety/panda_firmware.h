// PandaFirmware: the robot's side of a torque loop after each physics step: the contacts (its
// collision monitor), the external torques and wrench its estimator would see, and the reflexes
// (franka_reflexes.h). In `abort` mode the first reflex stops the loop; in `log` mode each
// reflex onset is counted and the run goes on.
#pragma once
#include <mujoco/mujoco.h>

#include <set>
#include <string>
#include <vector>

#include "controller/types.h"
#include "sim/safety/contact_monitor.h"
#include "sim/safety/franka_reflexes.h"

namespace mocaman {

class World;

// Plain counts for the run's metrics.
struct SafetySummary {
  long reflexes = 0;  // onsets (abort: 0 or 1)
  double first_reflex_s = -1.0;
  long contacts = 0;  // contact onsets involving the robot or its tool
  double max_contact_force_N = 0.0;
  double max_penetration_m = 0.0;
  double first_contact_s = -1.0;
};

// The torques of a wrench (force at `point`, moment; world frame) on the hinges `joints`, all of
// which carry the body it acts on: tau_i = a_i . ((point - o_i) x force + moment) with a_i, o_i the
// joint's axis and anchor. Equals mj_applyFT on those dofs, without a Jacobian over the scene.
Vec7 hingeTorquesOfWrench(const mjData* d, const std::vector<int>& joints, const Vec3& point, const Vec3& force,
                          const Vec3& moment);

class PandaFirmware {
 public:
  PandaFirmware(const World& world, const SafetyConfig& config);
  // After mj_step. cmd: the command the arm received this tick (after any loss); lost: the
  // consecutive lost commands. New contacts go to `onsets`; returns the reflexes that started.
  std::vector<Reflex> afterStep(const World& world, const Command& cmd, int lost, bool check_reflexes,
                                std::vector<ContactOnset>& onsets);
  SafetySummary summary() const;
  const SafetyConfig& config() const { return cfg_; }

 private:
  SafetyConfig cfg_;
  ContactMonitor contacts_;
  std::vector<int> arm_joints_, arm_dofs_;
  int body_gripper_, body_handle_;
  Vec7 tau_prev_ = Vec7::Zero();
  bool started_ = false;
  std::set<std::string> active_;  // reflexes whose condition holds (log mode: counted once per onset)
  long reflexes_ = 0;
  double first_reflex_s_ = -1.0;
};

}  // namespace mocaman
