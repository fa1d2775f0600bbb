#include "controller/chain_kernels.h"

#include <stdexcept>

namespace mocaman {
namespace {

Eigen::Isometry3d toEigen(const KDL::Frame& f) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    T.translation()(r) = f.p(r);
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = f.M(r, c);
  }
  return T;
}

// Adds a rigid body (mass, CoM, inertia about CoM, all in the frame F relative to the body frame).
void addBody(ChainBody& b, const KDL::RigidBodyInertia& in, const Eigen::Isometry3d& F) {
  const double m = in.getMass();
  if (m <= 0.0) return;
  const Vec3 c = F * Vec3(in.getCOG().x(), in.getCOG().y(), in.getCOG().z());
  // KDL stores the rotational inertia about the reference point: move it to the CoM first.
  Mat3 I_ref;
  const KDL::RotationalInertia ri = in.getRotationalInertia();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) I_ref(r, k) = ri.data[3 * r + k];
  const Vec3 c_local(in.getCOG().x(), in.getCOG().y(), in.getCOG().z());
  const Mat3 I_com_local = I_ref - m * (c_local.squaredNorm() * Mat3::Identity() - c_local * c_local.transpose());
  const Mat3 I_com = F.linear() * I_com_local * F.linear().transpose();
  // Combine with what the body already holds (parallel-axis theorem about the new CoM).
  const double M = b.mass_kg + m;
  const Vec3 C = (b.mass_kg * b.com_m + m * c) / M;
  auto shift = [](double mass, const Vec3& d) {
    return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
  };
  b.inertia_com = b.inertia_com + shift(b.mass_kg, b.com_m - C) + I_com + shift(m, c - C);
  b.mass_kg = M;
  b.com_m = C;
}

}  // namespace

template <int N>
ChainModel<N> chainModelFromKdl(const KDL::Chain& chain) {
  ChainModel<N> m;
  int j = -1;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms since the last joint
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain.getSegment(s);
    const KDL::Joint& jt = seg.getJoint();
    const Eigen::Isometry3d T0 = toEigen(seg.pose(0.0));
    if (jt.getType() == KDL::Joint::None) {
      pending = pending * T0;
      if (j >= 0)
        addBody(m.body[j], seg.getInertia(), pending);
      else if (seg.getInertia().getMass() > 0.0)
        throw std::runtime_error("chain '" + seg.getName() + "': mass before the first joint");
      continue;
    }
    if (++j >= N) throw std::runtime_error("chain has more moving joints than expected");
    m.pre[j] = pending * T0;
    const KDL::Vector a = jt.JointAxis();
    m.axis[j] = T0.linear().transpose() * Vec3(a.x(), a.y(), a.z());
    m.prismatic[j] = jt.getType() == KDL::Joint::TransAxis;
    // Guard the decomposition: pose(q) must equal pose(0) * motion(q).
    const double qt = 0.7;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (m.prismatic[j])
      motion.translation() = qt * m.axis[j];
    else
      motion.linear() = Eigen::AngleAxisd(qt, m.axis[j]).toRotationMatrix();
    if (!(toEigen(seg.pose(qt)).matrix() - (T0 * motion).matrix()).isZero(1e-12))
      throw std::runtime_error("joint '" + jt.getName() + "': not a transform followed by a motion about a local axis");
    pending = Eigen::Isometry3d::Identity();
    addBody(m.body[j], seg.getInertia(), pending);
  }
  if (j + 1 != N) throw std::runtime_error("chain has fewer moving joints than expected");
  m.tip = pending;
  return m;
}

template <int N>
void chainForward(const ChainModel<N>& m, const Eigen::Matrix<double, N, 1>& q, ChainFrames<N>& f) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < N; ++i) {
    T = T * m.pre[i];
    if (m.prismatic[i]) {
      T.translation() += T.linear() * (q(i) * m.axis[i]);
    } else {
      T.linear() = T.linear() * Eigen::AngleAxisd(q(i), m.axis[i]).toRotationMatrix();
    }
    f.joint[i] = T;
  }
  f.tip = T * m.tip;
}

template <int N>
void chainJacobian(const ChainModel<N>& m, const ChainFrames<N>& f, const Vec3& p, Eigen::Matrix<double, 6, N>& J) {
  for (int i = 0; i < N; ++i) {
    const Vec3 z = f.joint[i].linear() * m.axis[i];
    if (m.prismatic[i]) {
      J.template block<3, 1>(0, i) = z;
      J.template block<3, 1>(3, i).setZero();
    } else {
      J.template block<3, 1>(0, i) = z.cross(p - f.joint[i].translation());
      J.template block<3, 1>(3, i) = z;
    }
  }
}

template <int N>
void chainMass(const ChainModel<N>& m, const ChainFrames<N>& f, Eigen::Matrix<double, N, N>& M, const Vec3& g_world,
               Eigen::Matrix<double, N, 1>* gravity_tau) {
  // Composite bodies from the tip inwards: mass, CoM and inertia about the CoM, world frame.
  double cm = 0.0;
  Vec3 cc = Vec3::Zero();
  Mat3 cI = Mat3::Zero();
  std::array<Vec3, N> z, p;
  for (int i = 0; i < N; ++i) {
    z[i] = f.joint[i].linear() * m.axis[i];
    p[i] = f.joint[i].translation();
  }
  for (int j = N - 1; j >= 0; --j) {
    const ChainBody& b = m.body[j];
    const Vec3 c = f.joint[j] * b.com_m;
    const Mat3 I = f.joint[j].linear() * b.inertia_com * f.joint[j].linear().transpose();
    const double M2 = cm + b.mass_kg;
    if (M2 > 0.0) {
      const Vec3 C = (cm * cc + b.mass_kg * c) / M2;
      auto shift = [](double mass, const Vec3& d) {
        return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
      };
      cI = cI + shift(cm, cc - C) + I + shift(b.mass_kg, c - C);
      cm = M2;
      cc = C;
    }
    // Wrench on the composite body for a unit motion of joint j.
    Vec3 F, Nc;
    if (m.prismatic[j]) {
      F = cm * z[j];
      Nc.setZero();
    } else {
      F = cm * z[j].cross(cc - p[j]);
      Nc = cI * z[j];
    }
    for (int i = 0; i <= j; ++i) {
      const double v = m.prismatic[i] ? z[i].dot(F) : z[i].dot(Nc + (cc - p[i]).cross(F));
      M(i, j) = v;
      M(j, i) = v;
    }
    // Holding the composite body against gravity: minus the moment (or force) of its weight.
    if (gravity_tau)
      (*gravity_tau)(j) = m.prismatic[j] ? -z[j].dot(cm * g_world) : -z[j].dot((cc - p[j]).cross(cm * g_world));
  }
}

template <int N>
void chainBiasTorques(const ChainModel<N>& m, const ChainFrames<N>& f, const Eigen::Matrix<double, N, 1>& qd,
                      const Vec3& g_world, Eigen::Matrix<double, N, 1>& tau) {
  std::array<Vec3, N> z, p, c, Fi, Ni;
  Vec3 w = Vec3::Zero(), wd = Vec3::Zero(), a = -g_world, p_prev = Vec3::Zero();
  for (int i = 0; i < N; ++i) {
    z[i] = f.joint[i].linear() * m.axis[i];
    p[i] = f.joint[i].translation();
    const Vec3 r = p[i] - p_prev;
    a += wd.cross(r) + w.cross(w.cross(r));  // origin acceleration, carried by the previous body
    if (m.prismatic[i]) {
      a += 2.0 * w.cross(z[i] * qd(i));  // Coriolis of the sliding origin (qdd = 0)
    } else {
      const Vec3 w_new = w + z[i] * qd(i);
      wd += w.cross(z[i] * qd(i));
      w = w_new;
    }
    const ChainBody& b = m.body[i];
    c[i] = f.joint[i] * b.com_m;
    const Vec3 rc = c[i] - p[i];
    const Vec3 ac = a + wd.cross(rc) + w.cross(w.cross(rc));
    const Mat3 I = f.joint[i].linear() * b.inertia_com * f.joint[i].linear().transpose();
    Fi[i] = b.mass_kg * ac;
    Ni[i] = I * wd + w.cross(I * w);
    p_prev = p[i];
  }
  Vec3 fn = Vec3::Zero(), nn = Vec3::Zero();  // wrench of the outer bodies on body i, about p[i+1]
  for (int i = N - 1; i >= 0; --i) {
    const Vec3 p_next = i + 1 < N ? p[i + 1] : p[i];
    nn = Ni[i] + nn + (p_next - p[i]).cross(fn) + (c[i] - p[i]).cross(Fi[i]);
    fn = Fi[i] + fn;
    tau(i) = m.prismatic[i] ? z[i].dot(fn) : z[i].dot(nn);
  }
}

#define MOCAMAN_CHAIN(N)                                                                                             \
  template ChainModel<N> chainModelFromKdl<N>(const KDL::Chain&);                                                    \
  template void chainForward<N>(const ChainModel<N>&, const Eigen::Matrix<double, N, 1>&, ChainFrames<N>&);          \
  template void chainJacobian<N>(const ChainModel<N>&, const ChainFrames<N>&, const Vec3&,                           \
                                 Eigen::Matrix<double, 6, N>&);                                                      \
  template void chainMass<N>(const ChainModel<N>&, const ChainFrames<N>&, Eigen::Matrix<double, N, N>&, const Vec3&, \
                             Eigen::Matrix<double, N, 1>*);                                                          \
  template void chainBiasTorques<N>(const ChainModel<N>&, const ChainFrames<N>&, const Eigen::Matrix<double, N, 1>&, \
                                    const Vec3&, Eigen::Matrix<double, N, 1>&);
MOCAMAN_CHAIN(7)
MOCAMAN_CHAIN(10)
#undef MOCAMAN_CHAIN

}  // namespace mocaman
