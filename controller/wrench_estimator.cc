#include "controller/wrench_estimator.h"

#include <algorithm>
#include <cmath>

#include "controller/so3.h"

namespace mocaman {

Vec6 WrenchEstimator::handleGravityWrench(const Eigen::Quaterniond& sensor_q) const {
  // The handle's weight, as the sensor sees it: force m g and moment r_com x m g, sensor frame.
  const Vec3 g_sensor = sensor_q.conjugate() * Vec3(0, 0, -cfg_.gravity_mps2);
  Vec6 w;
  w.head<3>() = cfg_.handle_mass_kg * g_sensor;
  w.tail<3>() = cfg_.handle_com_m.cross(w.head<3>());
  return w;
}

void WrenchEstimator::tare(double t) {
  bias_from_ = bias_;
  bias_to_ = bias_ + filtered_;
  tare_start_s_ = t;
}

Vec6 WrenchEstimator::update(double t, const FtSample& s, const Pose& sensor, const Vec3& tcp_p, double dt) {
  faults_ = kFaultNone;
  if (!s.valid) faults_ |= kFaultInvalid;
  if (!s.wrench.allFinite()) {
    faults_ |= kFaultNonFinite;
  } else if ((s.wrench.head<3>().cwiseAbs().array() >= cfg_.force_range_N).any() ||
             (s.wrench.tail<3>().cwiseAbs().array() >= cfg_.torque_range_Nm).any()) {
    faults_ |= kFaultSaturated;
  }
  if (s.stamp_s != last_stamp_s_) {
    last_stamp_s_ = s.stamp_s;
    last_new_sample_time_s_ = t;
  } else if (t - last_new_sample_time_s_ > cfg_.stale_timeout_s) {
    faults_ |= kFaultStale;
  }
  if (faults_ != kFaultNone) return Vec6::Zero();

  if (tare_start_s_ >= 0.0) {
    const double a = cfg_.tare_ramp_s > 0.0 ? std::min(1.0, (t - tare_start_s_) / cfg_.tare_ramp_s) : 1.0;
    bias_ = bias_from_ + a * (bias_to_ - bias_from_);
    if (a >= 1.0) tare_start_s_ = -1.0;
  }
  const Vec6 compensated = s.wrench - handleGravityWrench(sensor.q) - bias_;
  if (!initialised_) {
    filtered_ = compensated;
    initialised_ = true;
  } else {
    if (dt != alpha_dt_) alpha_dt_ = dt, alpha_ = 1.0 - std::exp(-2.0 * M_PI * cfg_.lowpass_cutoff_hz * dt);
    filtered_ += alpha_ * (compensated - filtered_);
  }
  // Sensor frame -> world, moment moved from the sensor origin to the tcp.
  const Vec3 f = sensor.q * filtered_.head<3>();
  const Vec3 m = sensor.q * filtered_.tail<3>() + (sensor.p - tcp_p).cross(f);
  Vec6 out;
  out.head<3>() = normDeadband(f, cfg_.deadband_force_N);
  out.tail<3>() = normDeadband(m, cfg_.deadband_torque_Nm);
  return out;
}

}  // namespace mocaman
