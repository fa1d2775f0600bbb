// Fixed-size Eigen types shared by the controller and the simulation. Whole-body vectors are
// ordered (base x [m], base y [m], base yaw [rad], panda joint 1..7 [rad]); wrenches and twists are
// (linear; angular).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mocaman {

constexpr int kBaseDof = 3;
constexpr int kArmDof = 7;
constexpr int kWholeBodyDof = kBaseDof + kArmDof;

using Vec3 = Eigen::Matrix<double, 3, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec7 = Eigen::Matrix<double, kArmDof, 1>;
using Vec10 = Eigen::Matrix<double, kWholeBodyDof, 1>;
using Mat3 = Eigen::Matrix<double, 3, 3>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat7 = Eigen::Matrix<double, kArmDof, kArmDof>;
using Mat10 = Eigen::Matrix<double, kWholeBodyDof, kWholeBodyDof>;
using Mat6x10 = Eigen::Matrix<double, 6, kWholeBodyDof>;
using Mat10x6 = Eigen::Matrix<double, kWholeBodyDof, 6>;

// A rigid-body pose: position [m] and unit quaternion, both in the parent (usually world) frame.
struct Pose {
  Vec3 p = Vec3::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

}  // namespace mocaman
