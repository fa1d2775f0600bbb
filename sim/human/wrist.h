// The worker's wrist, alone with the sprayer: the hand's orientation is where the arm's posture
// puts it (the arm is four joints: shoulder and elbow), and the wrist turns the tool from there
// toward the aim the worker intends, within the wrist's range of motion and with a visual lag.
// Its rotation is a rotation vector in the hand's frame (x: radial-ulnar deviation, y:
// flexion-extension, z: pronation-supination about the forearm), from the grasp the worker took
// (`neutral`: the tool's orientation in the hand when the run starts):
//   tool = hand * exp(wrist) * neutral.
// Each component is held within the smaller of its two normative ranges (the palm's side is not
// modelled, so neither direction is known to be the larger one): flexion 80 / extension 70 deg,
// radial 20 / ulnar 30 deg deviation, pronation and supination 80 deg (American Academy of
// Orthopaedic Surgeons normative ranges; docs/modelling.md).
#pragma once
#include <algorithm>
#include <cmath>

#include "controller/so3.h"

namespace mocaman {

struct WristRange {
  double deviation_rad = 20.0 * M_PI / 180.0;
  double flexion_rad = 70.0 * M_PI / 180.0;
  double pronation_rad = 80.0 * M_PI / 180.0;
};

// The wrist's rotation that brings the tool nearest `tool_target` (each component clamped).
inline Vec3 wristToward(const Eigen::Quaterniond& hand, const Eigen::Quaterniond& tool_target,
                        const Eigen::Quaterniond& neutral, const WristRange& r = {}) {
  const Vec3 want = quatLog(hand.conjugate() * tool_target * neutral.conjugate());
  const Vec3 lim(r.deviation_rad, r.flexion_rad, r.pronation_rad);
  return want.cwiseMax(-lim).cwiseMin(lim);
}

inline Eigen::Quaterniond toolHeld(const Eigen::Quaterniond& hand, const Vec3& wrist,
                                   const Eigen::Quaterniond& neutral) {
  return (hand * quatExp(wrist) * neutral).normalized();
}

}  // namespace mocaman
