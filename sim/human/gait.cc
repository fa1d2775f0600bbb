#include "sim/human/gait.h"

#include <algorithm>
#include <cmath>

#include "sim/human/gait_normative.h"

namespace mocaman {

double normativeKneeFlexion_deg(double s) {
  s -= std::floor(s);
  const double x = s * (kNormativeKneeFlexion_deg.size() - 1);
  const size_t i = std::min(static_cast<size_t>(x), kNormativeKneeFlexion_deg.size() - 2);
  const double u = x - static_cast<double>(i);
  return kNormativeKneeFlexion_deg[i] + u * (kNormativeKneeFlexion_deg[i + 1] - kNormativeKneeFlexion_deg[i]);
}

double cadenceAt(double speed_mps, const GaitConfig& cfg) {
  if (!(speed_mps > 0.0)) return 0.0;
  return std::min(std::sqrt(60.0 * speed_mps / cfg.walk_ratio_m_per_steps_per_min), cfg.max_cadence_steps_per_min);
}

void Gait::update(double dt, double speed_mps) {
  constexpr double kDeg = M_PI / 180.0;
  const double stand_rad = kNormativeKneeFlexion_deg[0] * kDeg;  // the heel-strike posture
  if (!init_) knee_r_ = knee_l_ = stand_rad, init_ = true;
  const bool moving = speed_mps > cfg_.standing_speed_mps;
  walking_ += onset_(dt) * ((moving ? 1.0 : 0.0) - walking_);
  // Two steps a stride. The stride advances only while walking, so standing freezes it.
  if (moving) stride_ = std::fmod(stride_ + dt * cadenceAt(speed_mps, cfg_) / 120.0, 1.0);
  knee_r_ = stand_rad + walking_ * (normativeKneeFlexion_deg(stride_) * kDeg - stand_rad);
  knee_l_ = stand_rad + walking_ * (normativeKneeFlexion_deg(stride_ + 0.5) * kDeg - stand_rad);
}

}  // namespace mocaman
