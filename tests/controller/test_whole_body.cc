// The weighted whole-body law (docs/control-law.md §2) on the real MOCA model at random
// configurations: dynamic consistency, the null-space projector, the H = I special case, and the
// effect of the loco-motion priority.
#include <gtest/gtest.h>

#include <random>

#include "controller/controller_config.h"
#include "controller/so3.h"
#include "controller/whole_body_impedance.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

class WholeBody : public ::testing::Test {
 protected:
  void SetUp() override {
    cfg_ = loadControllerConfig(test::src("scenarios/gains/default.yaml"));
    model_ = std::make_unique<RobotModel>(cfg_.robot);
  }
  // A random whole-body configuration where the task inertia is well conditioned.
  void sample(Mat6x10& J, Mat10& Minv) {
    const double lo[7] = {-2.8, -1.7, -2.8, -3.0, -2.8, 0.0, -2.8};
    const double hi[7] = {2.8, 1.7, 2.8, -0.1, 2.8, 3.7, 2.8};
    std::uniform_real_distribution<double> u(0, 1);
    for (;;) {
      Vec10 q;
      q.head<3>() << 4 * u(rng_) - 2, 4 * u(rng_) - 2, 6 * u(rng_) - 3;
      for (int i = 0; i < 7; ++i) q(3 + i) = lo[i] + (hi[i] - lo[i]) * u(rng_);
      model_->tcpJacobian(q, J);
      Mat7 M;
      model_->armMass(q.tail<7>(), 0.0, M);
      Minv = wholeBodyInverseInertia(cfg_.base.inertia, M);
      Eigen::JacobiSVD<Mat6> svd(J * Minv * J.transpose());
      if (svd.singularValues()(0) / svd.singularValues()(5) < 1e4) return;
    }
  }
  Vec6 randomWrench() {
    std::normal_distribution<double> n(0, 10);
    Vec6 F;
    for (int i = 0; i < 6; ++i) F(i) = n(rng_);
    return F;
  }
  Vec10 randomTorque() {
    std::normal_distribution<double> n(0, 5);
    Vec10 t;
    for (int i = 0; i < 10; ++i) t(i) = n(rng_);
    return t;
  }

  ControllerConfig cfg_;
  std::unique_ptr<RobotModel> model_;
  std::mt19937 rng_{3};
};

// Khatib's dynamically consistent inverse, transposed: Jbar^T = Lambda J M^-1.
Eigen::Matrix<double, 6, 10> dynamicallyConsistentInverseT(const Mat6x10& J, const Mat10& Minv) {
  const Mat6 Lambda = (J * Minv * J.transpose()).inverse();
  return Lambda * J * Minv;
}

const std::pair<double, double> kModes[] = {{5.0, 1.0}, {1.0, 3.0}, {1.0, 1.0}, {0.3, 7.0}};

TEST_F(WholeBody, DynamicallyConsistentTaskAndNullSpace) {
  for (int trial = 0; trial < 200; ++trial) {
    Mat6x10 J;
    Mat10 Minv;
    sample(J, Minv);
    const Eigen::Matrix<double, 6, 10> JbarT = dynamicallyConsistentInverseT(J, Minv);
    for (const auto& [eb, ea] : kModes) {
      const Vec6 F = randomWrench();
      const Vec10 tau0 = randomTorque();
      const WholeBodyTorques t = weightedWholeBodyTorques(J, Minv, WholeBodyWeights::paper(eb, ea), F, tau0);
      EXPECT_LT((JbarT * t.task - F).norm(), 1e-9) << "eta " << eb << "," << ea;
      EXPECT_LT((JbarT * t.null).norm(), 1e-9);
      const Mat10 N = weightedNullProjector(J, Minv, WholeBodyWeights::paper(eb, ea));
      EXPECT_LT((N * N - N).norm(), 1e-9);
      EXPECT_LT((N * tau0 - t.null).norm(), 1e-9);
    }
  }
}

TEST_F(WholeBody, BlockStructuredFormEqualsTheReferenceForm) {
  std::uniform_real_distribution<double> u(-2.5, 2.5);
  for (int trial = 0; trial < 100; ++trial) {
    Vec10 q;
    for (int i = 0; i < 10; ++i) q(i) = u(rng_);
    Mat6x10 J;
    model_->tcpJacobian(q, J);
    Mat7 M;
    model_->armMass(q.tail<7>(), 0.0, M);
    const Mat10 Minv = wholeBodyInverseInertia(cfg_.base.inertia, M);
    for (const auto& [eb, ea] : kModes) {
      const Vec6 F = randomWrench();
      const Vec10 tau0 = randomTorque();
      const WholeBodyTorques ref = weightedWholeBodyTorques(J, Minv, WholeBodyWeights::paper(eb, ea), F, tau0);
      const WholeBodyTorques fast =
          weightedWholeBodyTorques(J, cfg_.base.inertia.cwiseInverse(), M, WholeBodyWeights::paper(eb, ea), F, tau0);
      EXPECT_LT((ref.task - fast.task).norm(), 1e-9 * (1.0 + ref.task.norm()));
      EXPECT_LT((ref.null - fast.null).norm(), 1e-9 * (1.0 + ref.null.norm()));
    }
  }
}

TEST_F(WholeBody, UnitWeightsGiveTheClassicalLaw) {
  for (int trial = 0; trial < 100; ++trial) {
    Mat6x10 J;
    Mat10 Minv;
    sample(J, Minv);
    const Eigen::Matrix<double, 6, 10> JbarT = dynamicallyConsistentInverseT(J, Minv);
    const Vec6 F = randomWrench();
    const Vec10 tau0 = randomTorque();
    const Vec10 expected = J.transpose() * F + (Mat10::Identity() - J.transpose() * JbarT) * tau0;
    EXPECT_LT((weightedWholeBodyTorques(J, Minv, WholeBodyWeights::paper(1.0, 1.0), F, tau0).total() - expected).norm(),
              1e-8);
    // and it differs from J^T F once H != I (the weights matter)
    EXPECT_GT((weightedWholeBodyTorques(J, Minv, WholeBodyWeights::paper(5.0, 1.0), F, Vec10::Zero()).task -
               J.transpose() * F)
                  .norm(),
              1e-3);
  }
}

TEST_F(WholeBody, ManipulationModeGivesTheBaseASmallerShareThanLocomotion) {
  int manip_smaller = 0;
  const int trials = 100;
  for (int trial = 0; trial < trials; ++trial) {
    Mat6x10 J;
    Mat10 Minv;
    sample(J, Minv);
    const Vec6 F = randomWrench();
    auto baseShare = [&](double eb, double ea) {
      const Vec10 qdd =
          Minv * weightedWholeBodyTorques(J, Minv, WholeBodyWeights::paper(eb, ea), F, Vec10::Zero()).task;
      return qdd.head<3>().norm() / qdd.norm();
    };
    manip_smaller += baseShare(5.0, 1.0) < baseShare(1.0, 3.0);
  }
  EXPECT_EQ(manip_smaller, trials);
}

// A separate base-yaw weight: the block form still equals the reference form, the law stays
// dynamically consistent, and a heavy yaw weight takes the yaw out of the task's motion.
TEST_F(WholeBody, BaseYawWeightIsPartOfHAndSuppressesTheYawShare) {
  for (int trial = 0; trial < 100; ++trial) {
    Mat6x10 J;
    Mat10 Minv;
    sample(J, Minv);
    const Eigen::Matrix<double, 6, 10> JbarT = dynamicallyConsistentInverseT(J, Minv);
    const Vec3 base_inertia(1.0 / Minv(0, 0), 1.0 / Minv(1, 1), 1.0 / Minv(2, 2));
    const Mat7 M_arm = Minv.bottomRightCorner<7, 7>().inverse();
    const Vec6 F = randomWrench();
    const Vec10 tau0 = randomTorque();
    const WholeBodyWeights w{Vec3(1.0, 1.0, 3.0), 3.0};
    const WholeBodyTorques ref = weightedWholeBodyTorques(J, Minv, w, F, tau0);
    const WholeBodyTorques fast = weightedWholeBodyTorques(J, base_inertia.cwiseInverse(), M_arm, w, F, tau0);
    EXPECT_LT((ref.task - fast.task).norm(), 1e-8 * (1.0 + ref.task.norm()));
    EXPECT_LT((ref.null - fast.null).norm(), 1e-8 * (1.0 + ref.null.norm()));
    EXPECT_LT((JbarT * ref.task - F).norm(), 1e-9);
    // Hand calculation of one entry: H^-2 J^T Lambda_W scales the yaw row by 1/eta_yaw^2.
    const Vec10 qdd_paper =
        Minv * weightedWholeBodyTorques(J, Minv, WholeBodyWeights::paper(1, 3), F, Vec10::Zero()).task;
    const Vec10 qdd_heavy =
        Minv * weightedWholeBodyTorques(J, Minv, WholeBodyWeights{Vec3(1, 1, 100), 3}, F, Vec10::Zero()).task;
    EXPECT_LT(std::abs(qdd_heavy(2)), 1e-3 * std::abs(qdd_paper(2)) + 1e-12);
  }
}

TEST(Impedance, LogMapOrientationErrorAndPaperForm) {
  ImpedanceGains g;
  g.stiffness << 1000, 1000, 1000, 100, 100, 100;
  g.damping << 80, 80, 80, 6, 6, 6;
  EXPECT_TRUE(g.velocity_feedforward);  // the default law damps the tracking error
  g.velocity_feedforward = false;       // the paper's form
  Pose x, x_d;
  x.p = Vec3(0.1, 0, 0);
  const double angle = 2.5;  // large: the log map keeps the full angle, not sin(angle/2)
  x.q = Eigen::Quaterniond(Eigen::AngleAxisd(angle, Vec3(0, 0, 1)));
  Vec6 xd = Vec6::Zero();
  xd(1) = 0.2;
  Vec6 xd_d = Vec6::Zero();
  xd_d(1) = 0.2;
  const Vec6 F = cartesianImpedanceWrench(x, xd, x_d, xd_d, g);
  EXPECT_NEAR(F(0), -100.0, 1e-9);
  EXPECT_NEAR(F(1), -16.0, 1e-9);  // paper form damps the absolute velocity
  EXPECT_NEAR(F(5), -100.0 * angle, 1e-9);
  g.velocity_feedforward = true;
  EXPECT_NEAR(cartesianImpedanceWrench(x, xd, x_d, xd_d, g)(1), 0.0, 1e-12);
}

}  // namespace
}  // namespace mocaman
