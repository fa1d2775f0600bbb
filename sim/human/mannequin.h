// Mannequin: the human's body for videos, placed from the hand position. The body stands behind
// the hand on the robot's right (outside its footprint), facing the way the robot faces, follows
// with a walking lag, and swings its legs with the distance walked; the left arm reaches the
// handle by 2-link IK, the right one hangs. Visual only: no physics.
// Its shoulder, elbow and knee flexion angles are logged (for a with/without cross-correlation).
#pragma once
#include "controller/eigen_types.h"
#include "sim/human/lag_gain.h"

namespace mocaman {

struct MannequinPose {
  Vec3 pelvis, neck, head;
  Vec3 shoulder_r, elbow_r, hand_r, shoulder_l, elbow_l, hand_l;  // the left hand holds the handle
  Vec3 hip_r, knee_r, foot_r, hip_l, knee_l, foot_l;
  double shoulder_flex_rad = 0.0, elbow_flex_rad = 0.0, knee_flex_rad = 0.0;  // holding arm, leading leg
};

class Mannequin {
 public:
  Mannequin();
  // hand: grip position (world); base: robot x, y, yaw. Every tick: where it stands and how far
  // it has walked.
  void update(double dt, const Vec3& hand, const Vec3& base);
  // The body, placed from the last update (computed when asked: logs and videos sample it).
  const MannequinPose& pose() const;

 private:
  void place() const;
  mutable MannequinPose pose_;
  mutable bool placed_ = false;
  Vec3 hand_ = Vec3::Zero(), base_ = Vec3::Zero();
  LagGain follow_{0.3};  // s: the walking lag
  Eigen::Vector2d pelvis_xy_ = Eigen::Vector2d::Zero();
  bool initialised_ = false;
  double phase_rad_ = 0.0;
  double walking_ = 0.0;  // 0 standing .. 1 walking, from the pelvis speed
};

}  // namespace mocaman
