// The controller's URDF model and the simulator's MJCF are the same robot: frames, whole-body
// Jacobian, arm mass matrix (armature as configured), gravity and Coriolis torques agree at random
// whole-body configurations.
#include <gtest/gtest.h>

#include <random>

#include "controller/controller_config.h"
#include "controller/robot_model.h"
#include "sim/world/mj_handles.h"
#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

class ModelPair : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = loadMjModel(test::scenePath());
    d_.reset(mj_makeData(m_.get()));
    // The controller's model as configured: armature from the gains file, not from the MJCF.
    RobotModelConfig cfg = loadControllerConfig(test::src("scenarios/gains/default.yaml")).robot;
    model_ = std::make_unique<RobotModel>(cfg);
    const char* joints[10] = {"base_x",       "base_y",       "base_yaw",     "panda_joint1", "panda_joint2",
                              "panda_joint3", "panda_joint4", "panda_joint5", "panda_joint6", "panda_joint7"};
    for (int i = 0; i < 10; ++i) {
      const int j = mjIdOrThrow(m_.get(), mjOBJ_JOINT, joints[i]);
      qadr_[i] = m_->jnt_qposadr[j];
      vadr_[i] = m_->jnt_dofadr[j];
    }
    for (const char* f : {"finger_left", "finger_right"})
      finger_qadr_.push_back(m_->jnt_qposadr[mjIdOrThrow(m_.get(), mjOBJ_JOINT, f)]);
  }

  Vec10 randomConfiguration() {
    const double lo[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
    const double hi[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Vec10 q;
    q(0) = 6 * u(rng_) - 3;
    q(1) = 6 * u(rng_) - 3;
    q(2) = 2 * M_PI * u(rng_) - M_PI;
    for (int i = 0; i < 7; ++i) q(3 + i) = lo[i] + (hi[i] - lo[i]) * u(rng_);
    return q;
  }

  void setMujoco(const Vec10& q, const Vec10& qd) {
    mj_resetData(m_.get(), d_.get());
    for (int i = 0; i < 10; ++i) {
      d_->qpos[qadr_[i]] = q(i);
      d_->qvel[vadr_[i]] = qd(i);
    }
    for (int a : finger_qadr_) d_->qpos[a] = 0.04;  // the URDF fixes the fingers open
    mj_forward(m_.get(), d_.get());
  }

  Pose sitePose(const char* name) {
    const int s = mjIdOrThrow(m_.get(), mjOBJ_SITE, name);
    Pose p;
    p.p = Eigen::Map<const Vec3>(d_->site_xpos + 3 * s);
    Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->site_xmat + 9 * s);
    p.q = Eigen::Quaterniond(R);
    return p;
  }

  static double rotationDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return (a.toRotationMatrix() - b.toRotationMatrix()).norm();
  }

  MjModelPtr m_;
  MjDataPtr d_;
  std::unique_ptr<RobotModel> model_;
  int qadr_[10], vadr_[10];
  std::vector<int> finger_qadr_;
  std::mt19937 rng_{7};
};

TEST_F(ModelPair, FramesAgreeAt200Configurations) {
  for (int trial = 0; trial < 200; ++trial) {
    const Vec10 q = randomConfiguration();
    setMujoco(q, Vec10::Zero());
    const std::pair<Frame, const char*> frames[] = {{Frame::kTcp, "tcp"},
                                                    {Frame::kFtSensor, "ft_sensor"},
                                                    {Frame::kHandle, "handle_grip"},
                                                    {Frame::kFlange, "flange"}};
    for (const auto& [frame, site] : frames) {
      const Pose a = model_->framePose(frame, q);
      const Pose b = sitePose(site);
      EXPECT_LT((a.p - b.p).norm(), 1e-9) << site;
      EXPECT_LT(rotationDistance(a.q, b.q), 1e-9) << site;
    }
  }
}

TEST_F(ModelPair, WholeBodyJacobianAgreesAt200Configurations) {
  std::vector<double> jacp(3 * m_->nv), jacr(3 * m_->nv);
  const int tcp = mjIdOrThrow(m_.get(), mjOBJ_SITE, "tcp");
  for (int trial = 0; trial < 200; ++trial) {
    const Vec10 q = randomConfiguration();
    setMujoco(q, Vec10::Zero());
    mj_jacSite(m_.get(), d_.get(), jacp.data(), jacr.data(), tcp);
    Mat6x10 J;
    model_->tcpJacobian(q, J);
    for (int i = 0; i < 10; ++i)
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(J(r, i), jacp[r * m_->nv + vadr_[i]], 1e-9);
        EXPECT_NEAR(J(3 + r, i), jacr[r * m_->nv + vadr_[i]], 1e-9);
      }
  }
}

TEST_F(ModelPair, ArmMassMatrixGravityAndCoriolisAgreeAt200Configurations) {
  std::vector<double> full(m_->nv * m_->nv);
  std::vector<double> bias_static(m_->nv);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec10 q = randomConfiguration();
    const Vec7 qa = q.tail<7>();
    setMujoco(q, Vec10::Zero());
    mj_fullM(m_.get(), full.data(), d_->qM);
    std::copy(d_->qfrc_bias, d_->qfrc_bias + m_->nv, bias_static.begin());
    Mat7 M;
    model_->armMass(qa, 0.0, M);
    Vec7 g;
    model_->armGravity(qa, 0.0, g);
    for (int r = 0; r < 7; ++r) {
      EXPECT_NEAR(g(r), bias_static[vadr_[3 + r]], 1e-6);
      for (int c = 0; c < 7; ++c) EXPECT_NEAR(M(r, c), full[vadr_[3 + r] * m_->nv + vadr_[3 + c]], 1e-6);
    }
    // Coriolis: MuJoCo's bias at arm velocity qd (base at rest) minus its gravity part.
    Vec10 qd = Vec10::Zero();
    for (int i = 3; i < 10; ++i) qd(i) = n(rng_);
    setMujoco(q, qd);
    Vec7 c;
    model_->armCoriolis(qa, qd.tail<7>(), 0.0, c);
    for (int r = 0; r < 7; ++r) EXPECT_NEAR(c(r), d_->qfrc_bias[vadr_[3 + r]] - bias_static[vadr_[3 + r]], 1e-6);
  }
}

TEST_F(ModelPair, PayloadAtTheTcpMatchesMujocoAppliedWeight) {
  // A 1.5 kg point payload at the tcp: its gravity torques equal J^T m g from MuJoCo's Jacobian.
  RobotModelConfig cfg = model_->config();
  cfg.payload_mass_kg = 1.5;
  cfg.payload_com_tcp_m = Vec3(0.03, -0.01, 0.04);
  RobotModel loaded(cfg);
  std::vector<double> jacp(3 * m_->nv);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec10 q = randomConfiguration();
    setMujoco(q, Vec10::Zero());
    const Pose tcp = loaded.framePose(Frame::kTcp, q);
    const Vec3 point = tcp.p + tcp.q * cfg.payload_com_tcp_m;
    mj_jac(m_.get(), d_.get(), jacp.data(), nullptr, point.data(), mjIdOrThrow(m_.get(), mjOBJ_BODY, "gripper"));
    Vec7 g0, g1;
    loaded.armGravity(q.tail<7>(), 0.0, g0);
    loaded.armGravity(q.tail<7>(), 1.0, g1);
    for (int r = 0; r < 7; ++r) {
      const double expected = 1.5 * 9.81 * jacp[2 * m_->nv + vadr_[3 + r]];  // J_z^T m g
      EXPECT_NEAR(g1(r) - g0(r), expected, 1e-9);
    }
  }
}

}  // namespace
}  // namespace mocaman
