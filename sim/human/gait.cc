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

namespace {

// 0 over stance, 1 over swing: which of the two knee amplitudes scales the curve's excursion
// from heel strike where. Raised cosines from the end of the stance extension (40 %) to the
// swing's rise (55 %), and back after the curve's late-swing minimum (98 %), so that the range
// (swing peak to that minimum) scales by the range's ratio alone and the curve stays smooth.
double swingWeight(double s) {
  s -= std::floor(s);
  auto ramp = [](double x, double a, double b) {
    const double u = std::clamp((x - a) / (b - a), 0.0, 1.0);
    return 0.5 - 0.5 * std::cos(M_PI * u);
  };
  return ramp(s, 0.40, 0.55) * (1.0 - ramp(s, 0.98, 1.0));
}

// The normative curve's stance peak (its loading response, within the first 30 %) [deg].
double stancePeak_deg() {
  double peak = kNormativeKneeFlexion_deg[0];
  for (size_t i = 0; i <= 15; ++i) peak = std::max(peak, kNormativeKneeFlexion_deg[i]);
  return peak;
}

// The knee at stride fraction s with the speed's amplitudes [deg]: the stance excursion scaled so
// that its peak is the stance ratio of the curve's, the rest by the range's ratio.
double kneeAt_deg(double s, const KneeAmplitude& a) {
  static const double peak = stancePeak_deg();
  const double k0 = kNormativeKneeFlexion_deg[0];
  const double stance = (a.stance_peak * peak - k0) / (peak - k0);
  const double w = swingWeight(s);
  return k0 + ((1.0 - w) * stance + w * a.range) * (normativeKneeFlexion_deg(s) - k0);
}

}  // namespace

uint64_t gaitSeed(uint64_t trial_seed, const std::string& subject_name) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : subject_name) h = (h ^ c) * 0x100000001b3ULL;
  return trial_seed ^ h;
}

Gait::Gait(const GaitConfig& cfg) : cfg_(cfg), onset_(cfg.onset_s), rng_(cfg.seed ^ 0x9e3779b97f4a7c15ULL) {
  knee_r_ = knee_l_ = kNormativeKneeFlexion_deg[0] * M_PI / 180.0;
  drawStride();
}

// A stride's duration: the model's times 1 + cv z, z standard normal clipped at 3 sd.
void Gait::drawStride() {
  if (cfg_.stride_time_cv <= 0.0) return;
  std::normal_distribution<double> normal(0.0, 1.0);
  stride_factor_ = 1.0 + cfg_.stride_time_cv * std::clamp(normal(rng_), -3.0, 3.0);
}

void Gait::update(double dt, double speed_mps, bool walk_step) {
  constexpr double kDeg = M_PI / 180.0;
  const bool moving = speed_mps > cfg_.standing_speed_mps;
  const double g = onset_(dt);
  walking_ += g * ((moving ? 1.0 : 0.0) - walking_);
  swaying_ += g * ((moving && walk_step ? 1.0 : 0.0) - swaying_);
  speed_lp_ += g * (speed_mps - speed_lp_);
  // Two steps a stride. The stride advances only while walking, so standing freezes it.
  if (moving) {
    const double rate = cadenceAt(speed_mps, cfg_.leg_length_m, cfg_.max_cadence_steps_per_min) / 120.0;
    stride_ += dt * rate / stride_factor_;
    cur_time_s_ += dt, cur_dist_m_ += speed_mps * dt;
  }
  // Once under way, a stride that stands still, or strays outside the steps it counts, is not
  // one of the walk's strides (a first stride from rest is).
  if (cur_time_s_ > 0.0 && (!moving || !walk_step)) cur_valid_ = false;
  if (stride_ >= 1.0) {
    stride_ -= std::floor(stride_);
    if (cur_valid_ && cur_time_s_ > 0.0) {
      const double mean_speed = cur_dist_m_ / cur_time_s_;
      const double model_s = 120.0 / cadenceAt(mean_speed, cfg_.leg_length_m, cfg_.max_cadence_steps_per_min);
      const double rel = cur_time_s_ / model_s;
      ++summary_.strides;
      summary_.time_s += cur_time_s_, summary_.distance_m += cur_dist_m_;
      summary_.rel_sum += rel, summary_.rel_sq_sum += rel * rel;
    }
    cur_time_s_ = cur_dist_m_ = 0.0;
    cur_valid_ = true;
    drawStride();
  }
  const KneeAmplitude amp = kneeAmplitudeAt(speed_lp_);
  const double stand_deg = kNormativeKneeFlexion_deg[0];
  knee_r_ = (stand_deg + walking_ * (kneeAt_deg(stride_, amp) - stand_deg)) * kDeg;
  knee_l_ = (stand_deg + walking_ * (kneeAt_deg(stride_ + 0.5, amp) - stand_deg)) * kDeg;
  // The centre of mass: highest in mid single support (30 and 80 % of the stride), over the
  // right foot in its stance (30 %) and the left in its own (80 %).
  const ComExcursion ex = comExcursionAt(speed_lp_, cfg_.leg_length_m);
  const double phase = 2.0 * M_PI * (stride_ - 0.3);
  vertical_m_ = swaying_ * 0.5 * ex.vertical_m * std::cos(2.0 * phase);
  lateral_m_ = -swaying_ * 0.5 * cfg_.lateral_sway_scale * ex.lateral_m * std::cos(phase);
  summary_.lateral_min_m = std::min(summary_.lateral_min_m, lateral_m_);
  summary_.lateral_max_m = std::max(summary_.lateral_max_m, lateral_m_);
  summary_.vertical_min_m = std::min(summary_.vertical_min_m, vertical_m_);
  summary_.vertical_max_m = std::max(summary_.vertical_max_m, vertical_m_);
}

}  // namespace mocaman
