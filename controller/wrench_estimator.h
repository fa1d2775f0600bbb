// WrenchEstimator: raw F/T sample -> estimated human wrench in the world frame about the tcp
// (docs/control-law.md §3). Per tick: fault checks (non-finite, saturated, stale, invalid),
// subtraction of the handle's gravity wrench (mass and CoM from config) and of the tare bias,
// first-order low-pass in the sensor frame, transform to world about the tcp, and a continuous
// norm-based deadband on force and moment. A tare blends the new bias in over tare_ramp_s, so the
// output never jumps. On a fault the output is zero and faults() says why.
#pragma once
#include <cstdint>

#include "controller/eigen_types.h"
#include "controller/types.h"

namespace mocaman {

struct WrenchEstimatorConfig {
  double handle_mass_kg = 0.2;
  Vec3 handle_com_m = Vec3(0, 0, 0.07);  // in the sensor frame
  double force_range_N = 300.0;          // per axis (FT300-class)
  double torque_range_Nm = 30.0;
  double stale_timeout_s = 0.01;
  double lowpass_cutoff_hz = 8.0;
  double deadband_force_N = 1.5;
  double deadband_torque_Nm = 0.15;
  double tare_ramp_s = 0.5;
  double gravity_mps2 = 9.81;
};

class WrenchEstimator {
 public:
  explicit WrenchEstimator(const WrenchEstimatorConfig& config) : cfg_(config) {}

  // sensor: pose of the F/T sensor frame in the world; tcp_p: tcp origin in the world; dt: tick.
  // Returns the compensated, filtered human wrench (force; moment about the tcp), world frame.
  Vec6 update(double t, const FtSample& sample, const Pose& sensor, const Vec3& tcp_p, double dt);

  // Zero the current reading: the bias moves to the present compensated value over tare_ramp_s.
  void tare(double t);

  uint32_t faults() const { return faults_; }
  // Gravity wrench of the handle in the sensor frame for the given sensor orientation.
  Vec6 handleGravityWrench(const Eigen::Quaterniond& sensor_q) const;

 private:
  WrenchEstimatorConfig cfg_;
  Vec6 filtered_ = Vec6::Zero();          // low-passed compensated wrench, sensor frame
  double alpha_dt_ = -1.0, alpha_ = 0.0;  // the low-pass gain of the last step size
  Vec6 bias_ = Vec6::Zero(), bias_from_ = Vec6::Zero(), bias_to_ = Vec6::Zero();
  double tare_start_s_ = -1.0;
  double last_stamp_s_ = -1.0, last_new_sample_time_s_ = 0.0;
  bool initialised_ = false;
  uint32_t faults_ = kFaultNone;
};

}  // namespace mocaman
