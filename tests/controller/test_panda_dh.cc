// Forward kinematics of the flange from the URDF model against the modified-DH table of
// Franka's published DH table, written out independently here.
#include <gtest/gtest.h>

#include <random>

#include "controller/robot_model.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

Eigen::Matrix4d craigDh(double a, double d, double alpha, double theta) {
  const double ca = std::cos(alpha), sa = std::sin(alpha), ct = std::cos(theta), st = std::sin(theta);
  Eigen::Matrix4d T;
  T << ct, -st, 0, a,                  //
      st * ca, ct * ca, -sa, -d * sa,  //
      st * sa, ct * sa, ca, d * ca,    //
      0, 0, 0, 1;
  return T;
}

TEST(PandaDh, FlangeMatchesDhTableAt200RandomConfigurations) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  const double lo[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double hi[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  RobotModelConfig cfg;
  cfg.urdf_path = test::urdfPath();
  RobotModel model(cfg);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Vec10 q;
    q(0) = 4 * u(rng) - 2;
    q(1) = 4 * u(rng) - 2;
    q(2) = 2 * M_PI * u(rng) - M_PI;
    for (int i = 0; i < 7; ++i) q(3 + i) = lo[i] + (hi[i] - lo[i]) * u(rng);
    // world -> link0: base at (x, y, 0.127) with yaw, Panda mount (0.2, 0, 0.38212) on base_link.
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<3, 3>(0, 0) = Eigen::AngleAxisd(q(2), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.block<3, 1>(0, 3) = Eigen::Vector3d(q(0), q(1), 0.127);
    Eigen::Matrix4d mount = Eigen::Matrix4d::Identity();
    mount.block<3, 1>(0, 3) = Eigen::Vector3d(0.2, 0, 0.38212);
    T = T * mount;
    for (int i = 0; i < 7; ++i) T = T * craigDh(a[i], d[i], alpha[i], q(3 + i));
    T = T * craigDh(0, 0.107, 0, 0);  // flange
    const Pose flange = model.framePose(Frame::kFlange, q);
    EXPECT_LT((flange.p - T.block<3, 1>(0, 3)).norm(), 1e-9);
    EXPECT_LT((flange.q.toRotationMatrix() - T.block<3, 3>(0, 0)).norm(), 1e-9);
  }
}

TEST(PandaDh, HomeKeyframeFlangePositionMatchesFacts) {
  // Franka's DH table, checked in MuJoCo 2.2.2: flange at home = (0.5545, 0, 0.6245) relative to link0.
  RobotModelConfig cfg;
  cfg.urdf_path = test::urdfPath();
  RobotModel model(cfg);
  Vec10 q = Vec10::Zero();
  q.tail<7>() << 0, 0, 0, -1.57079, 0, 1.57079, -0.7853;
  const Pose flange = model.framePose(Frame::kFlange, q);
  EXPECT_NEAR(flange.p.x() - 0.2, 0.5545, 5e-4);
  EXPECT_NEAR(flange.p.y(), 0.0, 1e-9);
  EXPECT_NEAR(flange.p.z() - 0.127 - 0.38212, 0.6245, 5e-4);
}

}  // namespace
}  // namespace mocaman
