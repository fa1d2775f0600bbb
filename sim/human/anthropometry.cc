#include "sim/human/anthropometry.h"

#include <algorithm>
#include <cmath>

namespace mocaman {
namespace {
Segment segment(double mass_fraction, double length_fraction, double com_fraction, double gyration_fraction,
                double height_m, double mass_kg) {
  Segment s;
  s.mass_kg = mass_fraction * mass_kg;
  s.length_m = length_fraction * height_m;
  s.com_m = com_fraction * s.length_m;
  s.gyration_m = gyration_fraction * s.length_m;
  return s;
}
}  // namespace

ArmSegments winterArm(double height_m, double mass_kg) {
  ArmSegments a;
  a.upper_arm = segment(0.028, 0.186, 0.436, 0.322, height_m, mass_kg);
  a.forearm = segment(0.016, 0.146, 0.430, 0.303, height_m, mass_kg);
  a.hand = segment(0.006, 0.108, 0.506, 0.297, height_m, mass_kg);
  return a;
}

double shoulderFlexionMvc_Nm(Sex sex, double flexion_rad) {
  const double u = std::clamp(flexion_rad / (M_PI / 4.0), 0.0, 1.0);
  const double male = 89.9 + u * (68.6 - 89.9);
  return sex == Sex::kMale ? male : 0.5 * male;
}

double elbowFlexionMvc_Nm(Sex sex) { return sex == Sex::kMale ? 70.0 : 35.0; }

double maxVoluntaryTorque_Nm(Sex sex, int joint, double flexion_rad, double sign, const StrengthRatios& r) {
  if (joint == 3) return elbowFlexionMvc_Nm(sex) * (sign >= 0.0 ? 1.0 : r.elbow_extension);
  const double flexion = shoulderFlexionMvc_Nm(sex, flexion_rad);
  if (joint == 0) return flexion * (sign >= 0.0 ? 1.0 : r.shoulder_extension);
  return flexion * (joint == 1 ? r.abduction : r.rotation);
}

}  // namespace mocaman
