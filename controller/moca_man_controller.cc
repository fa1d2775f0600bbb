#include "controller/moca_man_controller.h"

#include <cmath>

#include "controller/whole_body_impedance.h"

namespace mocaman {

MocaManController::MocaManController(const ControllerConfig& config)
    : cfg_(config),
      model_(config.robot),
      wrench_(config.wrench),
      admittance_(config.admittance_limits),
      base_(config.base),
      modes_(config.modes) {}

Vec7 MocaManController::limitTorque(const Vec7& tau_desired) {
  const double step = cfg_.torque.rate_limit_Nm_per_s * cfg_.period_s;
  const Vec7 rate_limited = tau_prev_ + (tau_desired - tau_prev_).cwiseMax(-step).cwiseMin(step);
  const Vec7 tau = rate_limited.cwiseMax(-cfg_.torque.max_Nm).cwiseMin(cfg_.torque.max_Nm);
  tau_prev_ = tau;
  return tau;
}

Command MocaManController::update(double t, const RobotState& s, const FtSample& ft, const ButtonMsg* msg) {
  const double dt = cfg_.period_s;
  events_ = msg ? modes_.consume(*msg, t) : ModeEvents{};
  if (events_.tare) wrench_.tare(t);

  // Whole-body state: base pose extrapolated from the last odometry sample.
  const double c = std::cos(s.base_pose(2)), sn = std::sin(s.base_pose(2));
  Vec3 base_vel_world(c * s.base_twist_body(0) - sn * s.base_twist_body(1),
                      sn * s.base_twist_body(0) + c * s.base_twist_body(1), s.base_twist_body(2));
  Vec10 q, qd;
  q << s.base_pose + base_vel_world * (t - s.base_stamp_s), s.q_rad;
  qd << base_vel_world, s.qd_radps;

  const Pose x = model_.framePose(Frame::kTcp, q);
  const Pose sensor = model_.framePose(Frame::kFtSensor, q);
  Mat6x10 J;
  model_.tcpJacobian(q, J);
  const Vec6 xd = J * qd;

  const double payload = modes_.payloadFraction(t);
  Mat7 M_arm;
  Vec7 g, cor;
  model_.armDynamics(s.q_rad, s.qd_radps, payload, M_arm, g, cor);

  if (!started_) {
    started_ = true;
    posture_ = Ramp<Vec7>(cfg_.nullspace.has_posture ? cfg_.nullspace.posture_rad : s.q_rad);
    heading_ = q(2);
    admittance_.reset(x);
    tau_prev_ = g;  // start from holding the arm, not from zero torque
  }

  // F/T -> human wrench; a fault switches the admittance off and holds the present pose.
  const Vec6 f_m = wrench_.update(t, ft, sensor, x.p, dt);
  const uint32_t faults = wrench_.faults();
  if (faults != kFaultNone && prev_faults_ == kFaultNone) {
    ++status_.fault_events;
    modes_.inhibitAdmittance();
    admittance_.reset(x);
  }
  prev_faults_ = faults;
  if (events_.admittance_enabled) admittance_.reset(x);
  // Without a configured posture, the arm's null-space target is the posture the worker left it
  // in when switching the admittance on or the priority (ramped: the spring does not jump).
  if (!cfg_.nullspace.has_posture && (events_.admittance_enabled || events_.priority_changed))
    posture_.retarget(s.q_rad, t, cfg_.modes.ramp_s);
  if (events_.admittance_enabled || events_.priority_changed) heading_ = q(2);
  if (modes_.admittanceOn())
    admittance_.step(f_m, modes_.admittanceGains(t), dt);
  else
    admittance_.stop();

  // Impedance wrench and the weighted whole-body law.
  const Vec6 F = cartesianImpedanceWrench(x, xd, admittance_.pose(), admittance_.twist(), cfg_.impedance);
  Vec10 tau0;
  tau0.head<kBaseDof>() = -cfg_.nullspace.base_damping.cwiseProduct(qd.head<kBaseDof>());
  // Optional heading hold in the null space (no stiffness on the base position: theory §1.3.7).
  tau0(2) -= cfg_.nullspace.base_yaw_stiffness_Nm_per_rad * std::remainder(q(2) - heading_, 2.0 * M_PI);
  tau0.tail<kArmDof>() = -cfg_.nullspace.arm_damping_Nms_per_rad * s.qd_radps -
                         cfg_.nullspace.arm_stiffness_Nm_per_rad * (s.q_rad - posture_.value(t));
  const PriorityWeights w = modes_.weights(t);
  const Vec10 tau = weightedWholeBodyTorques(J, cfg_.base.inertia, M_arm, w.eta_base, w.eta_arm, F, tau0).total();

  Command cmd;
  cmd.tau_Nm = limitTorque(tau.tail<kArmDof>() + g + cor);
  cmd.base_twist_new = base_.push(tau.head<kBaseDof>(), q(2));
  cmd.base_twist_body = base_.twistBody();
  cmd.gripper_close = modes_.gripperClosed();

  status_.admittance_on = modes_.admittanceOn();
  status_.behaviour = modes_.behaviour();
  status_.priority = modes_.priority();
  status_.gripper_closed = modes_.gripperClosed();
  status_.eta_base = w.eta_base;
  status_.eta_arm = w.eta_arm;
  status_.payload_fraction = payload;
  status_.faults = faults;
  status_.ignored_messages = modes_.ignoredMessages();
  status_.wrench_world = f_m;
  status_.x = x;
  status_.x_d = admittance_.pose();
  status_.xd_d = admittance_.twist();
  status_.tau_base_vir = tau.head<kBaseDof>();
  return cmd;
}

}  // namespace mocaman
