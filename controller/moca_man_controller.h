// MocaManController: the whole robot-side loop, called every 1 ms by the driver (or simulator):
//   button messages -> Modes (bumpless ramps) ; F/T -> WrenchEstimator -> f_m
//   f_m -> Admittance -> x_d, xd_d ; x_d -> Cartesian impedance F -> weighted whole-body law tau
//   tau_arm + gravity + Coriolis (own model, payload when the gripper holds the tool)
//     -> torque rate limit and saturation -> Command.tau_Nm
//   tau_base_vir -> BaseAdmittance (50 Hz inside) -> Command.base_twist_body
// The arm's null-space posture q_0 is the configured one, or else the posture held when the
// admittance is switched on or the priority changes. The base pose is extrapolated between 50 Hz odometry samples with the odometry twist. A fault
// of the F/T signal switches the admittance off and holds the pose. No heap allocation per tick.
#pragma once
#include "controller/admittance.h"
#include "controller/base_admittance.h"
#include "controller/controller_config.h"
#include "controller/modes.h"
#include "controller/ramp.h"
#include "controller/robot_model.h"
#include "controller/types.h"
#include "controller/wrench_estimator.h"

namespace mocaman {

class MocaManController {
 public:
  explicit MocaManController(const ControllerConfig& config);

  // One 1 kHz tick. `msg` is the button message received since the last tick, or nullptr.
  Command update(double t, const RobotState& state, const FtSample& ft, const ButtonMsg* msg);

  const ControllerStatus& status() const { return status_; }
  const ModeEvents& lastEvents() const { return events_; }
  const ControllerConfig& config() const { return cfg_; }
  const RobotModel& model() const { return model_; }

 private:
  Vec7 limitTorque(const Vec7& tau_desired);

  ControllerConfig cfg_;
  RobotModel model_;
  WrenchEstimator wrench_;
  Admittance admittance_;
  BaseAdmittance base_;
  Modes modes_;
  bool started_ = false;
  Ramp<Vec7> posture_;  // arm null-space target q_0
  double heading_ = 0.0;  // base yaw held in the null space (when its stiffness is set)
  Vec7 tau_prev_ = Vec7::Zero();
  uint32_t prev_faults_ = kFaultNone;
  ModeEvents events_;
  ControllerStatus status_;
};

}  // namespace mocaman
