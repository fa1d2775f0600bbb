#include "sim/safety/franka_reflexes.h"

#include <cmath>

namespace mocaman {
namespace {

Reflex tripped(const char* name, std::string detail) { return Reflex{true, name, std::move(detail)}; }
std::string joint(int i) { return "joint " + std::to_string(i + 1); }

}  // namespace

Reflex checkReflexes(const SafetyConfig& c, const FirmwareInputs& in) {
  for (int i = 0; i < kArmDof; ++i)
    if (in.q(i) < c.q_min_rad[i] || in.q(i) > c.q_max_rad[i])
      return tripped("joint_position_limits_violation", joint(i));
  for (int i = 0; i < kArmDof; ++i)
    if (std::abs(in.dq(i)) > c.dq_max_radps[i]) return tripped("joint_velocity_violation", joint(i));
  if (in.tcp_v.norm() > c.cartesian_speed_max_mps) return tripped("cartesian_velocity_violation", "translation");
  if (in.tcp_w.norm() > c.cartesian_angular_speed_max_radps) return tripped("cartesian_velocity_violation", "rotation");
  const double step = c.dtau_max_Nm_per_s * in.dt;
  for (int i = 0; i < kArmDof; ++i)
    if (std::abs(in.tau_d(i) - in.tau_d_prev(i)) > step + 1e-9)
      return tripped("controller_torque_discontinuity", joint(i));
  for (int i = 0; i < kArmDof; ++i)
    if (std::abs(in.tau_d(i)) > c.tau_max_Nm[i] + 1e-9) return tripped("tau_j_range_violation", joint(i));
  for (int i = 0; i < kArmDof; ++i)
    if (std::abs(in.tau_ext(i)) > c.joint_torque_upper_Nm[i]) return tripped("joint_reflex", joint(i));
  const char* axes[6] = {"fx", "fy", "fz", "mx", "my", "mz"};
  for (int k = 0; k < 6; ++k)
    if (std::abs(in.f_ext(k)) > c.cartesian_force_upper[static_cast<size_t>(k)])
      return tripped("cartesian_reflex", axes[k]);
  if (in.self_collision) return tripped("self_collision_avoidance_violation", "");
  if (in.lost_commands >= c.max_lost_commands)
    return tripped("communication_constraints_violation", std::to_string(in.lost_commands) + " lost commands");
  return {};
}

}  // namespace mocaman
