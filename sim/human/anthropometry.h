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

// The strength ceiling of the four arm joints (flexion, abduction, rotation; elbow flexion) at
// flexion angle `flexion_rad`, in the direction of `sign` (+1: flexion, abduction, internal
// rotation; -1: the antagonists). Flexion as above; the other directions as ratios to it, estimates
// within the normative isometric data's spread (docs/modelling.md): shoulder extension 1.0 x
// flexion (0.9-1.3), abduction 0.9 x (0.8-1.0), rotation 0.5 x (0.4-0.6) either way, elbow
// extension 0.7 x elbow flexion (0.6-0.8).
struct StrengthRatios {
  double shoulder_extension = 1.0, abduction = 0.9, rotation = 0.5, elbow_extension = 0.7;
};
double maxVoluntaryTorque_Nm(Sex sex, int joint, double flexion_rad, double sign, const StrengthRatios& r = {});

}  // namespace mocaman
