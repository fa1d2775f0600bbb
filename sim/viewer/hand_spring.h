// The person's pull on the handle: a spring-damper between the cursor's 3-D point and the
// handle's grip, capped, as MuJoCo's `simulate` pulls a selected body (mjv_applyPerturbForce), but
// acting on the handle's grip so that the force takes the scripted worker's path (handle, F/T
// sensor, admittance).
#pragma once
#include "controller/eigen_types.h"

namespace mocaman {

struct HandSpring {
  double stiffness_N_per_m = 200.0;  // 10 cm of drag pulls 20 N: the 10-30 N of guided walking
  double damping_Ns_per_m = 20.0;    // on the grip's velocity: the pull does not ring with the robot
  double force_cap_N = 60.0;         // the most a drag applies, whatever its length
};

inline Vec3 handSpringForce(const HandSpring& s, const Vec3& cursor, const Vec3& grip, const Vec3& grip_vel) {
  const Vec3 f = s.stiffness_N_per_m * (cursor - grip) - s.damping_Ns_per_m * grip_vel;
  const double n = f.norm();
  return n > s.force_cap_N ? Vec3(f * (s.force_cap_N / n)) : f;
}

}  // namespace mocaman
