#include "sim/mannequin.h"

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
const Eigen::Vector2d kBodyFromHand(-0.35, 0.30);  // behind the hand, on the robot's left
constexpr double kStride = 0.7;                    // m per gait cycle
constexpr double kFollowTau = 0.3;                 // s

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

double angleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

Mannequin::Mannequin() = default;

void Mannequin::update(double dt, const Vec3& hand) {
  const Eigen::Vector2d target = hand.head<2>() + kBodyFromHand;
  if (!initialised_) {
    pelvis_xy_ = target;
    initialised_ = true;
  }
  const Eigen::Vector2d before = pelvis_xy_;
  pelvis_xy_ += (1.0 - std::exp(-dt / kFollowTau)) * (target - pelvis_xy_);
  phase_rad_ += 2.0 * M_PI * (pelvis_xy_ - before).norm() / kStride;
  const double swing = 0.35 * std::sin(phase_rad_);  // hip flexion of the right leg
  const double bob = 0.02 * (1.0 - std::cos(2.0 * phase_rad_)) * std::min(1.0, std::abs(swing) * 5.0);

  MannequinPose& p = pose_;
  p.pelvis = Vec3(pelvis_xy_.x(), pelvis_xy_.y(), kHipHeight - bob);
  p.neck = p.pelvis + Vec3(0, 0, kShoulderAboveHip + 0.05);
  p.head = p.neck + Vec3(0, 0, 0.15);
  p.shoulder_r = p.pelvis + Vec3(0, -0.19, kShoulderAboveHip);
  p.shoulder_l = p.pelvis + Vec3(0, 0.19, kShoulderAboveHip);
  // Legs: the right leg swings with the phase, the left opposite; the knee bends in swing.
  auto leg = [&](const Vec3& hip, double flex, double knee, Vec3* k, Vec3* f) {
    *k = hip + kThigh * Vec3(std::sin(flex), 0, -std::cos(flex));
    *f = *k + kShank * Vec3(std::sin(flex - knee), 0, -std::cos(flex - knee));
  };
  const double knee_r = 0.6 * std::max(0.0, std::sin(phase_rad_ + M_PI / 2)) * std::min(1.0, std::abs(swing) * 5.0);
  const double knee_l = 0.6 * std::max(0.0, std::sin(phase_rad_ - M_PI / 2)) * std::min(1.0, std::abs(swing) * 5.0);
  p.hip_r = p.pelvis + Vec3(0, -0.09, 0);
  p.hip_l = p.pelvis + Vec3(0, 0.09, 0);
  leg(p.hip_r, swing, knee_r, &p.knee_r, &p.foot_r);
  leg(p.hip_l, -swing, knee_l, &p.knee_l, &p.foot_l);
  // Right arm to the handle; the left arm hangs.
  p.hand_r = hand;
  p.elbow_r = elbow(p.shoulder_r, &p.hand_r, Vec3(-0.2, -0.4, -1.0));
  p.elbow_l = p.shoulder_l + Vec3(0, 0.03, -kUpperArm);
  p.hand_l = p.elbow_l + Vec3(0.05, 0, -kForearmHand);

  const Vec3 upper = p.elbow_r - p.shoulder_r;
  p.shoulder_flex_rad = std::atan2(upper.x(), -upper.z());  // sagittal flexion from hanging down
  p.elbow_flex_rad = M_PI - angleBetween(p.shoulder_r - p.elbow_r, p.hand_r - p.elbow_r);
  p.knee_flex_rad = knee_r;
}

}  // namespace mocaman
