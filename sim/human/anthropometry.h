// The worker's right arm from body height and mass: Winter's segment table (Biomechanics and
// Motor Control of Human Movement, 4th ed., 2009, Table 4.1): mass fraction of body mass, length
// fraction of height, centre of mass from the proximal joint and radius of gyration about it, both
// as fractions of the segment's length. And the maximum voluntary flexion torques that normalise
// the load proxies (%MVC), angle-dependent where the literature gives it.
#pragma once

namespace mocaman {

enum class Sex { kMale, kFemale };

struct Segment {
  double mass_kg = 0.0;
  double length_m = 0.0;
  double com_m = 0.0;       // from the proximal joint, along the segment
  double gyration_m = 0.0;  // radius of gyration about the centre of mass (transverse axes)
};

struct ArmSegments {
  Segment upper_arm, forearm, hand;
};

// Winter (2009): upper arm 0.028 M, 0.186 H, CoM 0.436, rho 0.322; forearm 0.016 M, 0.146 H,
// 0.430, 0.303; hand 0.006 M, 0.108 H, 0.506, 0.297 (hand length: wrist to fingertip).
ArmSegments winterArm(double height_m, double mass_kg);

// Maximum voluntary isometric flexion torques [Nm]. Shoulder: men 89.9 Nm at 0 deg and 68.6 Nm
// at 45 deg of flexion ("Dynamic shoulder flexion strength for use in occupational risk analysis"),
// linear in between and held beyond; women about half. Elbow: 70 Nm men, 35 Nm women (the middle
// of the commonly cited isometric ranges, 60-80 and 30-40 Nm).
double shoulderFlexionMvc_Nm(Sex sex, double flexion_rad);
double elbowFlexionMvc_Nm(Sex sex);

}  // namespace mocaman
