// The chain kernels against KDL's own solvers on the same chains (an independent code path from
// the MuJoCo cross-check): frames, Jacobians, mass matrix, gravity and Coriolis torques, with and
// without the payload; the whole-body chain includes the prismatic virtual base joints.
#include <gtest/gtest.h>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <random>

#include "controller/chain_kernels.h"
#include "controller/controller_config.h"
#include "controller/so3.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

// The shipped robot without rotor armature: KDL's chains carry none.
RobotModelConfig robotWithoutArmature() {
  ControllerConfig cfg = loadControllerConfig(test::src("scenarios/gains/default.yaml"));
  cfg.robot.arm_armature_kgm2.fill(0.0);
  return cfg.robot;
}

TEST(ChainKernels, MatchKdlOnTheWholeBodyAndArmChains) {
  RobotModel model(robotWithoutArmature());
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2.5, 2.5);

  const KDL::Chain& wb = model.kdlWholeBodyChain(Frame::kTcp);
  KDL::ChainFkSolverPos_recursive fk(wb);
  KDL::ChainJntToJacSolver jac(wb);
  const ChainModel<10> wbm = chainModelFromKdl<10>(wb);
  for (int trial = 0; trial < 100; ++trial) {
    Vec10 q;
    for (int i = 0; i < 10; ++i) q(i) = u(rng);
    KDL::JntArray qk(10);
    qk.data = q;
    KDL::Frame f;
    fk.JntToCart(qk, f);
    KDL::Jacobian Jk(10);
    jac.JntToJac(qk, Jk);
    ChainFrames<10> frames;
    chainForward(wbm, q, frames);
    Eigen::Matrix<double, 6, 10> J;
    chainJacobian(wbm, frames, frames.tip.translation(), J);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(frames.tip.translation()(r), f.p(r), 1e-12);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(frames.tip.linear()(r, c), f.M(r, c), 1e-12);
    }
    EXPECT_LT((J - Jk.data).norm(), 1e-12);
  }

  for (bool payload : {false, true}) {
    const KDL::Chain& arm = model.kdlArmChain(payload);
    KDL::ChainDynParam dyn(arm, KDL::Vector(0, 0, -9.81));
    const ChainModel<7> am = chainModelFromKdl<7>(arm);
    for (int trial = 0; trial < 100; ++trial) {
      Vec7 q, qd;
      for (int i = 0; i < 7; ++i) q(i) = u(rng), qd(i) = u(rng);
      KDL::JntArray qk(7), qdk(7), gk(7), ck(7);
      qk.data = q;
      qdk.data = qd;
      KDL::JntSpaceInertiaMatrix Mk(7);
      dyn.JntToMass(qk, Mk);
      dyn.JntToGravity(qk, gk);
      dyn.JntToCoriolis(qk, qdk, ck);
      ChainFrames<7> frames;
      chainForward(am, q, frames);
      Mat7 M;
      Vec7 g, b;
      chainMass(am, frames, M);
      chainBiasTorques(am, frames, Vec7(Vec7::Zero()), Vec3(0, 0, -9.81), g);
      chainBiasTorques(am, frames, qd, Vec3(0, 0, -9.81), b);
      EXPECT_LT((M - Mk.data).norm(), 1e-10);
      EXPECT_LT((g - gk.data).norm(), 1e-10);
      EXPECT_LT((b - g - ck.data).norm(), 1e-10);
      // and the model's combined call gives the same
      Mat7 Mm;
      Vec7 gm, cm;
      model.armDynamics(q, qd, payload ? 1.0 : 0.0, Mm, gm, cm);
      EXPECT_LT((Mm - Mk.data).norm(), 1e-10);
      EXPECT_LT((cm - ck.data).norm(), 1e-10);
    }
  }
}

// The forward pass turns columns for the fixed rotations that are exact coordinate turns: the
// frames must equal the plain product of the model's transforms (pre_i, then the joint's motion)
// entry for entry, not only to round-off: the terms it leaves out are products with exact zeros.
TEST(ChainKernels, ForwardPassEqualsThePlainProductOfTheModelsTransforms) {
  RobotModel model(robotWithoutArmature());
  const ChainModel<10> wbm = chainModelFromKdl<10>(model.kdlWholeBodyChain(Frame::kTcp));
  // MOCA's URDF: the virtual base joints and link0's mount have no fixed rotation, the Panda's
  // joints 2..7 one turn about x each (rpy = +-pi/2).
  for (int i = 0; i < 4; ++i) EXPECT_EQ(wbm.pre_axis[i], kPreIdentity) << i;
  for (int i = 4; i < 10; ++i) {
    EXPECT_EQ(wbm.pre_axis[i], 0) << i;
    EXPECT_EQ(std::abs(wbm.pre_sin[i]), 1.0) << i;
  }
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 200; ++trial) {
    Vec10 q;
    for (int i = 0; i < 10; ++i) q(i) = u(rng);
    ChainFrames<10> f;
    chainForward(wbm, q, f);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 10; ++i) {
      T = T * wbm.pre[i];
      if (wbm.prismatic[i]) {
        T.translation() += T.linear() * (q(i) * wbm.axis[i]);
      } else {
        Mat3 R = T.linear();
        turnAboutLocalAxis(R, wbm.axis_index[i], wbm.axis_sign[i], q(i));
        T.linear() = R;
      }
      for (int r = 0; r < 3; ++r) {
        EXPECT_EQ(f.joint[i].translation()(r), T.translation()(r)) << trial << " " << i;
        for (int c = 0; c < 3; ++c) EXPECT_EQ(f.joint[i].linear()(r, c), T.linear()(r, c)) << trial << " " << i;
      }
    }
    EXPECT_TRUE(f.tip.isApprox(T * wbm.tip, 0.0));
  }
}

// The 1 kHz loop takes the arm's dynamics on the whole-body pass's frames (moved by the base's
// pose): they must equal KDL's on link0's frames, for any base pose, payload fraction and speed.
TEST(ChainKernels, ArmDynamicsOnWholeBodyFramesMatchKdlAtAnyBasePose) {
  RobotModel model(robotWithoutArmature());
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (bool payload : {false, true}) {
    KDL::ChainDynParam dyn(model.kdlArmChain(payload), KDL::Vector(0, 0, -9.81));
    for (int trial = 0; trial < 100; ++trial) {
      Vec10 q;
      Vec7 qd;
      for (int i = 0; i < 10; ++i) q(i) = 3.0 * u(rng);  // base x, y [m] and yaw too
      for (int i = 0; i < 7; ++i) qd(i) = u(rng);
      KDL::JntArray qk(7), qdk(7), gk(7), ck(7);
      qk.data = q.tail<7>();
      qdk.data = qd;
      KDL::JntSpaceInertiaMatrix Mk(7);
      dyn.JntToMass(qk, Mk);
      dyn.JntToGravity(qk, gk);
      dyn.JntToCoriolis(qk, qdk, ck);
      Mat7 M;
      Vec7 g, c;
      model.armDynamics(q, qd, payload ? 1.0 : 0.0, M, g, c);
      EXPECT_LT((M - Mk.data).norm(), 1e-10);
      EXPECT_LT((g - gk.data).norm(), 1e-10);
      EXPECT_LT((c - ck.data).norm(), 1e-10);
    }
  }
  // A blended payload on both paths: the same numbers up to round-off.
  Mat7 M7, M10;
  Vec7 g7, g10, c7, c10;
  const Vec7 qa = Vec7::Constant(0.4), qd = Vec7::Constant(0.7);
  Vec10 q;
  q << 1.2, -0.8, 2.1, qa;
  model.armDynamics(qa, qd, 0.37, M7, g7, c7);
  model.armDynamics(q, qd, 0.37, M10, g10, c10);
  EXPECT_LT((M7 - M10).norm(), 1e-12);
  EXPECT_LT((g7 - g10).norm(), 1e-12);
  EXPECT_LT((c7 - c10).norm(), 1e-12);
}

}  // namespace
}  // namespace mocaman
