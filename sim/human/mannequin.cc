#include "sim/human/mannequin.h"

#include <algorithm>
#include <cmath>

namespace mocaman {
namespace {

// Segment lengths for a 1.75 m adult (Winter's tables as fractions of height).
constexpr double kHeight = 1.75;
constexpr double kUpperArm = 0.186 * kHeight;
constexpr double kForearmHand = (0.146 + 0.054) * kHeight;  // forearm + half the hand to the grip
constexpr double kThigh = 0.245 * kHeight;
constexpr double kShank = 0.246 * kHeight;
constexpr double kHipHeight = 0.53 * kHeight;
constexpr double kShoulderAboveHip = 0.818 * kHeight - kHipHeight;
const Eigen::Vector2d kBodyFromHand(-0.30, -0.30);  // behind the hand and to its right (robot frame)
constexpr double kClearance_y = -0.55;              // the robot's half width (0.29) + half a body
constexpr double kStride = 0.7;                     // m per gait cycle

// Elbow of a 2-link chain from s to h, bending toward `pole`.
Vec3 elbow(const Vec3& s, Vec3* h, const Vec3& pole) {
  Vec3 sh = *h - s;
  double d = sh.norm();
  const double reach = kUpperArm + kForearmHand - 1e-6;
  if (d > reach) {  // out of reach: the arm points at the target, fully stretched
    *h = s + sh * (reach / d);
    sh = *h - s;
    d = reach;
  }
  d = std::max(d, std::abs(kUpperArm - kForearmHand) + 1e-6);
  const Vec3 u = sh / d;
  Vec3 perp = pole - pole.dot(u) * u;
  perp = perp.norm() > 1e-9 ? perp.normalized() : Vec3(0, 0, -1);
  const double a = (kUpperArm * kUpperArm - kForearmHand * kForearmHand + d * d) / (2 * d);
  const double hgt = std::sqrt(std::max(0.0, kUpperArm * kUpperArm - a * a));
  return s + a * u + hgt * perp;
}

double angleBetween(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

}  // namespace

Mannequin::Mannequin() = default;

void Mannequin::update(double dt, const Vec3& hand, const Vec3& base) {
  // Where to stand, in the robot's frame: behind the hand, never inside the robot's footprint.
  const double c = std::cos(base.z()), sn = std::sin(base.z());
  const Eigen::Matrix2d R = (Eigen::Matrix2d() << c, -sn, sn, c).finished();
  Eigen::Vector2d in_base = R.transpose() * (hand.head<2>() - base.head<2>()) + kBodyFromHand;
  in_base.y() = std::min(in_base.y(), kClearance_y);
  const Eigen::Vector2d target = base.head<2>() + R * in_base;
  if (!initialised_) {
    pelvis_xy_ = target;
    initialised_ = true;
  }
  const Eigen::Vector2d before = pelvis_xy_;
  const double follow = follow_(dt);
  pelvis_xy_ += follow * (target - pelvis_xy_);
  phase_rad_ += 2.0 * M_PI * (pelvis_xy_ - before).norm() / kStride;
  // How much it walks, from its speed (standing, shuffling below 5 cm/s: the legs are still).
  const double speed = (pelvis_xy_ - before).norm() / dt;
  walking_ += follow * (std::clamp((speed - 0.05) / 0.15, 0.0, 1.0) - walking_);
  hand_ = hand;
  base_ = base;
  placed_ = false;
}

const MannequinPose& Mannequin::pose() const {
  if (!placed_ && initialised_) place();  // before the first update: the default pose
  return pose_;
}

void Mannequin::place() const {
  placed_ = true;
  const double c = std::cos(base_.z()), sn = std::sin(base_.z());
  const Vec3& hand = hand_;
  const double walking = walking_;
  const double swing = 0.35 * std::sin(phase_rad_) * walking;  // hip flexion of the right leg
  const double bob = 0.02 * (1.0 - std::cos(2.0 * phase_rad_)) * walking;

  MannequinPose& p = pose_;
  const Vec3 fwd(c, sn, 0), left(-sn, c, 0), up(0, 0, 1);
  p.pelvis = Vec3(pelvis_xy_.x(), pelvis_xy_.y(), kHipHeight - bob);
  p.neck = p.pelvis + (kShoulderAboveHip + 0.05) * up;
  p.head = p.neck + 0.15 * up;
  p.shoulder_r = p.pelvis - 0.19 * left + kShoulderAboveHip * up;
  p.shoulder_l = p.pelvis + 0.19 * left + kShoulderAboveHip * up;
  // Legs: the right leg swings with the phase, the left opposite; the knee bends in swing.
  auto leg = [&](const Vec3& hip, double flex, double knee, Vec3* k, Vec3* f) {
    *k = hip + kThigh * (std::sin(flex) * fwd - std::cos(flex) * up);
    *f = *k + kShank * (std::sin(flex - knee) * fwd - std::cos(flex - knee) * up);
  };
  const double knee_r = 0.6 * std::max(0.0, std::sin(phase_rad_ + M_PI / 2)) * walking;
  const double knee_l = 0.6 * std::max(0.0, std::sin(phase_rad_ - M_PI / 2)) * walking;
  p.hip_r = p.pelvis - 0.09 * left;
  p.hip_l = p.pelvis + 0.09 * left;
  leg(p.hip_r, swing, knee_r, &p.knee_r, &p.foot_r);
  leg(p.hip_l, -swing, knee_l, &p.knee_l, &p.foot_l);
  // Left arm to the handle; the right arm hangs.
  p.hand_l = hand;
  p.elbow_l = elbow(p.shoulder_l, &p.hand_l, -0.2 * fwd + 0.4 * left - up);
  p.elbow_r = p.shoulder_r - 0.03 * left - kUpperArm * up;
  p.hand_r = p.elbow_r + 0.05 * fwd - kForearmHand * up;

  const Vec3 upper = p.elbow_l - p.shoulder_l;
  p.shoulder_flex_rad = std::atan2(upper.dot(fwd), -upper.z());  // sagittal flexion from hanging down
  p.elbow_flex_rad = M_PI - angleBetween(p.shoulder_l - p.elbow_l, p.hand_l - p.elbow_l);
  p.knee_flex_rad = knee_r;
}

}  // namespace mocaman
