#include "controller/robot_model.h"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <stdexcept>

#include "controller/urdf_to_kdl.h"

namespace mocaman {
namespace {

const char* const kFrameLinks[] = {"tcp", "ft_sensor", "handle", "nozzle", "flange"};

// Arm dynamics of one payload setting; all buffers sized once.
struct ArmDynamics {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainDynParam> solver;
  ArmDynamics(const KDL::Chain& c) : chain(c), solver(new KDL::ChainDynParam(chain, KDL::Vector(0, 0, -9.81))) {}
};

}  // namespace

struct RobotModel::Impl {
  KDL::Tree tree;
  std::vector<KDL::Chain> frame_chains;  // world -> frame, one per Frame
  std::vector<std::unique_ptr<KDL::ChainFkSolverPos_recursive>> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac_solver;
  std::unique_ptr<ArmDynamics> empty, loaded;
  Vec7 armature = Vec7::Zero();
  // Scratch, mutable so that const queries do not allocate.
  mutable KDL::JntArray q_wb{kWholeBodyDof}, q_arm{kArmDof}, qd_arm{kArmDof}, tmp_arm{kArmDof};
  mutable KDL::Jacobian jac{kWholeBodyDof};
  mutable KDL::JntSpaceInertiaMatrix mass{kArmDof};
};

RobotModel::RobotModel(const RobotModelConfig& config) : config_(config), impl_(new Impl) {
  Impl& m = *impl_;
  m.tree = kdlTreeFromUrdfFile(config.urdf_path);
  for (const char* link : kFrameLinks) {
    KDL::Chain chain;
    if (!m.tree.getChain("world", link, chain))
      throw std::runtime_error(config.urdf_path + ": no chain from 'world' to '" + link + "'");
    if (chain.getNrOfJoints() != kWholeBodyDof)
      throw std::runtime_error(config.urdf_path + ": chain to '" + link + "' has " +
                               std::to_string(chain.getNrOfJoints()) + " joints, expected 10");
    m.frame_chains.push_back(chain);
  }
  for (const auto& chain : m.frame_chains) m.fk.emplace_back(new KDL::ChainFkSolverPos_recursive(chain));
  m.jac_solver.reset(new KDL::ChainJntToJacSolver(m.frame_chains[static_cast<int>(Frame::kTcp)]));

  KDL::Chain arm = chainWithLumpedBranches(m.tree, "panda_link0", "tcp");
  if (arm.getNrOfJoints() != kArmDof) throw std::runtime_error(config.urdf_path + ": arm chain is not 7-DoF");
  m.empty.reset(new ArmDynamics(arm));
  // Payload: a point mass at its CoM, added to the last (tcp) segment.
  KDL::Chain with_load;
  for (unsigned i = 0; i < arm.getNrOfSegments(); ++i) {
    KDL::Segment s = arm.getSegment(i);
    if (i + 1 == arm.getNrOfSegments()) {
      const Vec3& c = config.payload_com_tcp_m;
      s.setInertia(s.getInertia() + KDL::RigidBodyInertia(config.payload_mass_kg, KDL::Vector(c.x(), c.y(), c.z())));
    }
    with_load.addSegment(s);
  }
  m.loaded.reset(new ArmDynamics(with_load));
  for (int i = 0; i < kArmDof; ++i) m.armature(i) = config.arm_armature_kgm2[i];
}

RobotModel::~RobotModel() = default;

Pose RobotModel::framePose(Frame frame, const Vec10& q) const {
  impl_->q_wb.data = q;
  KDL::Frame f;
  impl_->fk[static_cast<int>(frame)]->JntToCart(impl_->q_wb, f);
  Pose pose;
  pose.p = Vec3(f.p.x(), f.p.y(), f.p.z());
  double x, y, z, w;
  f.M.GetQuaternion(x, y, z, w);
  pose.q = Eigen::Quaterniond(w, x, y, z);
  return pose;
}

void RobotModel::tcpJacobian(const Vec10& q, Mat6x10& J) const {
  impl_->q_wb.data = q;
  impl_->jac_solver->JntToJac(impl_->q_wb, impl_->jac);
  J = impl_->jac.data;
}

void RobotModel::armMass(const Vec7& q, double payload_fraction, Mat7& M) const {
  Impl& m = *impl_;
  m.q_arm.data = q;
  M.setZero();
  if (payload_fraction < 1.0) {
    m.empty->solver->JntToMass(m.q_arm, m.mass);
    M += (1.0 - payload_fraction) * m.mass.data;
  }
  if (payload_fraction > 0.0) {
    m.loaded->solver->JntToMass(m.q_arm, m.mass);
    M += payload_fraction * m.mass.data;
  }
  M.diagonal() += m.armature;
}

void RobotModel::armGravity(const Vec7& q, double payload_fraction, Vec7& g) const {
  Impl& m = *impl_;
  m.q_arm.data = q;
  g.setZero();
  if (payload_fraction < 1.0) {
    m.empty->solver->JntToGravity(m.q_arm, m.tmp_arm);
    g += (1.0 - payload_fraction) * m.tmp_arm.data;
  }
  if (payload_fraction > 0.0) {
    m.loaded->solver->JntToGravity(m.q_arm, m.tmp_arm);
    g += payload_fraction * m.tmp_arm.data;
  }
}

void RobotModel::armCoriolis(const Vec7& q, const Vec7& qd, double payload_fraction, Vec7& c) const {
  Impl& m = *impl_;
  m.q_arm.data = q;
  m.qd_arm.data = qd;
  c.setZero();
  if (payload_fraction < 1.0) {
    m.empty->solver->JntToCoriolis(m.q_arm, m.qd_arm, m.tmp_arm);
    c += (1.0 - payload_fraction) * m.tmp_arm.data;
  }
  if (payload_fraction > 0.0) {
    m.loaded->solver->JntToCoriolis(m.q_arm, m.qd_arm, m.tmp_arm);
    c += payload_fraction * m.tmp_arm.data;
  }
}

double RobotModel::totalMass() const {
  double sum = 0.0;
  for (const auto& kv : impl_->tree.getSegments()) sum += GetTreeElementSegment(kv.second).getInertia().getMass();
  return sum;
}

double RobotModel::linkMass(const std::string& link) const {
  const auto& segs = impl_->tree.getSegments();
  auto it = segs.find(link);
  return it == segs.end() ? 0.0 : GetTreeElementSegment(it->second).getInertia().getMass();
}

}  // namespace mocaman
