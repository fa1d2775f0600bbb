#include "controller/robot_model.h"

#include <limits>
#include <stdexcept>
#include <vector>

#include "controller/chain_kernels.h"
#include "controller/urdf_to_kdl.h"

namespace mocaman {
namespace {

const char* const kFrameLinks[] = {"tcp", "ft_sensor", "handle", "nozzle", "flange"};
constexpr int kFrames = static_cast<int>(Frame::kCount);
const Vec3 kGravity(0, 0, -9.81);

Pose toPose(const Eigen::Isometry3d& T) {
  Pose p;
  p.p = T.translation();
  p.q = Eigen::Quaterniond(T.linear());
  return p;
}

}  // namespace

struct RobotModel::Impl {
  KDL::Tree tree;
  std::vector<KDL::Chain> frame_chains;  // world -> frame (KDL reference)
  KDL::Chain arm_empty, arm_loaded;      // link0 -> tcp, side branches lumped in
  ChainModel<kWholeBodyDof> wb;
  std::array<Eigen::Isometry3d, kFrames> frame_offset;  // last joint frame -> frame
  ChainModel<kArmDof> dyn_empty, dyn_loaded;
  Vec7 armature = Vec7::Zero();
  // Caches of the last configuration (const queries of the same q share one forward pass).
  mutable Vec10 wb_q = Vec10::Constant(std::numeric_limits<double>::quiet_NaN());
  mutable ChainFrames<kWholeBodyDof> wb_frames;
  mutable Vec7 arm_q = Vec7::Constant(std::numeric_limits<double>::quiet_NaN());
  mutable ChainFrames<kArmDof> arm_frames;  // the payload changes the bodies, not the frames

  const ChainFrames<kWholeBodyDof>& wholeBody(const Vec10& q) const {
    if (q != wb_q) {
      chainForward(wb, q, wb_frames);
      wb_q = q;
    }
    return wb_frames;
  }
  void dynamics(const Eigen::Isometry3d* joints, const Vec7& qd, double payload, Mat7& M, Vec7& g, Vec7& c) const;
  void arm(const Vec7& q) const {
    if (q != arm_q) {
      chainForward(dyn_empty, q, arm_frames);
      arm_q = q;
    }
  }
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
  m.wb = chainModelFromKdl<kWholeBodyDof>(m.frame_chains[static_cast<int>(Frame::kTcp)]);
  for (int f = 0; f < kFrames; ++f) {
    // Every frame hangs rigidly off the last arm joint; its chain shares the joints of the tcp's.
    const ChainModel<kWholeBodyDof> fm = chainModelFromKdl<kWholeBodyDof>(m.frame_chains[f]);
    for (int j = 0; j < kWholeBodyDof; ++j)
      if (!fm.pre[j].isApprox(m.wb.pre[j], 1e-12) || !fm.axis[j].isApprox(m.wb.axis[j], 1e-12))
        throw std::runtime_error(config.urdf_path + std::string(": frame '") + kFrameLinks[f] +
                                 "' is not on the arm's chain");
    m.frame_offset[f] = fm.tip;
  }
  m.arm_empty = chainWithLumpedBranches(m.tree, "panda_link0", "tcp");
  if (m.arm_empty.getNrOfJoints() != kArmDof) throw std::runtime_error(config.urdf_path + ": arm chain is not 7-DoF");
  // Payload: a point mass at its CoM, added to the last (tcp) segment.
  for (unsigned i = 0; i < m.arm_empty.getNrOfSegments(); ++i) {
    KDL::Segment s = m.arm_empty.getSegment(i);
    if (i + 1 == m.arm_empty.getNrOfSegments()) {
      const Vec3& c = config.payload_com_tcp_m;
      s.setInertia(s.getInertia() + KDL::RigidBodyInertia(config.payload_mass_kg, KDL::Vector(c.x(), c.y(), c.z())));
    }
    m.arm_loaded.addSegment(s);
  }
  m.dyn_empty = chainModelFromKdl<kArmDof>(m.arm_empty);
  m.dyn_loaded = chainModelFromKdl<kArmDof>(m.arm_loaded);
  for (int j = 0; j < kArmDof; ++j)
    if (!m.dyn_loaded.pre[j].isApprox(m.dyn_empty.pre[j]) || !m.dyn_loaded.axis[j].isApprox(m.dyn_empty.axis[j]))
      throw std::logic_error("the payload must not change the arm's kinematics");
  for (int i = 0; i < kArmDof; ++i) m.armature(i) = config.arm_armature_kgm2[i];
}

RobotModel::~RobotModel() = default;

Pose RobotModel::framePose(Frame frame, const Vec10& q) const {
  const auto& f = impl_->wholeBody(q);
  if (frame == Frame::kTcp) return toPose(f.tip);  // the pass composed it: the model is the tcp's chain
  return toPose(f.joint[kWholeBodyDof - 1] * impl_->frame_offset[static_cast<int>(frame)]);
}

void RobotModel::tcpJacobian(const Vec10& q, Mat6x10& J) const {
  const auto& f = impl_->wholeBody(q);
  chainJacobian(impl_->wb, f, f.tip.translation(), J);
}

void RobotModel::Impl::dynamics(const Eigen::Isometry3d* joints, const Vec7& qd, double payload, Mat7& M, Vec7& g,
                                Vec7& c) const {
  ChainBodies<kArmDof> bodies;
  auto one = [&](const ChainModel<kArmDof>& model, Mat7& Mi, Vec7& gi, Vec7& ci) {
    chainBodies(model, joints, bodies);
    chainMass(model, bodies, Mi, kGravity, &gi);                  // M and gravity from composite bodies
    chainBiasTorques(model, bodies, qd, Vec3(Vec3::Zero()), ci);  // Coriolis: RNE without gravity
  };
  if (payload <= 0.0 || payload >= 1.0) {  // outside a payload ramp: one set
    one(payload <= 0.0 ? dyn_empty : dyn_loaded, M, g, c);
  } else {  // the dynamics are linear in the payload's inertia: blend the two sets
    Mat7 Ml;
    Vec7 gl, cl;
    one(dyn_empty, M, g, c);
    one(dyn_loaded, Ml, gl, cl);
    M = (1.0 - payload) * M + payload * Ml;
    g = (1.0 - payload) * g + payload * gl;
    c = (1.0 - payload) * c + payload * cl;
  }
  M.diagonal() += armature;
}

void RobotModel::armDynamics(const Vec7& q, const Vec7& qd, double payload, Mat7& M, Vec7& g, Vec7& c) const {
  impl_->arm(q);
  impl_->dynamics(impl_->arm_frames.joint.data(), qd, payload, M, g, c);
}

void RobotModel::armDynamics(const Vec10& q, const Vec7& qd, double payload, Mat7& M, Vec7& g, Vec7& c) const {
  // The whole-body pass's arm frames are link0's frames moved by the base's pose: a yaw and a
  // shift, which change neither M, nor C qd, nor the torques of a vertical gravity.
  impl_->dynamics(impl_->wholeBody(q).joint.data() + kBaseDof, qd, payload, M, g, c);
}

void RobotModel::armMass(const Vec7& q, double payload_fraction, Mat7& M) const {
  Vec7 g, c;
  armDynamics(q, Vec7::Zero(), payload_fraction, M, g, c);
}

void RobotModel::armGravity(const Vec7& q, double payload_fraction, Vec7& g) const {
  Mat7 M;
  Vec7 c;
  armDynamics(q, Vec7::Zero(), payload_fraction, M, g, c);
}

void RobotModel::armCoriolis(const Vec7& q, const Vec7& qd, double payload_fraction, Vec7& c) const {
  Mat7 M;
  Vec7 g;
  armDynamics(q, qd, payload_fraction, M, g, c);
}

const KDL::Chain& RobotModel::kdlWholeBodyChain(Frame frame) const {
  return impl_->frame_chains[static_cast<int>(frame)];
}
const KDL::Chain& RobotModel::kdlArmChain(bool with_payload) const {
  return with_payload ? impl_->arm_loaded : impl_->arm_empty;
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
