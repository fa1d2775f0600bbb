#include "controller/chain_kernels.h"

#include "controller/so3.h"

#include <cmath>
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

// The axis k of R when R is exactly a turn about coordinate axis k (every entry of row and column
// k zero but the one, the other two columns a cosine-sine pair); kPreIdentity, kPreGeneral.
int exactCoordinateTurn(const Mat3& R, double& c, double& s) {
  if (R == Mat3::Identity()) return kPreIdentity;
  for (int k = 0; k < 3; ++k) {
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    const bool axis_fixed = R(k, k) == 1.0 && R(k, a) == 0.0 && R(k, b) == 0.0 && R(a, k) == 0.0 && R(b, k) == 0.0;
    if (axis_fixed && R(a, a) == R(b, b) && R(a, b) == -R(b, a)) {
      c = R(a, a), s = R(b, a);
      return k;
    }
  }
  return kPreGeneral;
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
    m.pre_axis[j] = exactCoordinateTurn(m.pre[j].linear(), m.pre_cos[j], m.pre_sin[j]);
    const KDL::Vector a = jt.JointAxis();
    m.axis[j] = T0.linear().transpose() * Vec3(a.x(), a.y(), a.z());
    m.axis_index[j] = -1;
    for (int k = 0; k < 3; ++k)
      if (std::abs(std::abs(m.axis[j](k)) - 1.0) < 1e-12) {  // a coordinate axis up to round-off
        m.axis_index[j] = k;
        m.axis_sign[j] = m.axis[j](k) > 0.0 ? 1.0 : -1.0;
        m.axis[j] = m.axis_sign[j] * Vec3::Unit(k);
      }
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

namespace {

// The world axis of joint i, whose frame's rotation is R.
template <int N>
Vec3 worldAxis(const ChainModel<N>& m, const Mat3& R, int i) {
  return m.axis_index[i] >= 0 ? Vec3(m.axis_sign[i] * R.col(m.axis_index[i])) : Vec3(R * m.axis[i]);
}

}  // namespace

template <int N>
void chainForward(const ChainModel<N>& m, const Eigen::Matrix<double, N, 1>& q, ChainFrames<N>& f) {
  // T = T pre_i motion_i, the fixed rotations of pre as column turns where they are exact ones.
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < N; ++i) {
    p = R * m.pre[i].translation() + p;
    if (m.pre_axis[i] >= 0)
      turnColumns(R, m.pre_axis[i], m.pre_cos[i], m.pre_sin[i]);
    else if (m.pre_axis[i] == kPreGeneral)
      R = R * m.pre[i].linear();
    if (m.prismatic[i])
      p += R * (q(i) * m.axis[i]);
    else if (m.axis_index[i] >= 0)
      turnAboutLocalAxis(R, m.axis_index[i], m.axis_sign[i], q(i));
    else
      R = R * Eigen::AngleAxisd(q(i), m.axis[i]).toRotationMatrix();
    f.joint[i].linear() = R;
    f.joint[i].translation() = p;
    f.joint[i].makeAffine();
  }
  f.tip = f.joint[N - 1] * m.tip;
}

template <int N>
void chainBodies(const ChainModel<N>& m, const Eigen::Isometry3d* joint, ChainBodies<N>& b) {
  for (int i = 0; i < N; ++i) {
    const Mat3& R = joint[i].linear();
    b.z[i] = worldAxis(m, R, i);
    b.p[i] = joint[i].translation();
    b.c[i] = joint[i] * m.body[i].com_m;
    b.I[i].noalias() = R * m.body[i].inertia_com * R.transpose();
  }
}

template <int N>
void chainJacobian(const ChainModel<N>& m, const ChainFrames<N>& f, const Vec3& p, Eigen::Matrix<double, 6, N>& J) {
  for (int i = 0; i < N; ++i) {
    const Vec3 z = worldAxis(m, f.joint[i].linear(), i);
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
  ChainBodies<N> b;
  chainBodies(m, f.joint.data(), b);
  chainMass(m, b, M, g_world, gravity_tau);
}

template <int N>
void chainMass(const ChainModel<N>& m, const ChainBodies<N>& b, Eigen::Matrix<double, N, N>& M_out, const Vec3& g_world,
               Eigen::Matrix<double, N, 1>* gravity_tau) {
  // Composite bodies from the tip inwards: mass, CoM and inertia about the CoM, world frame.
  // Results go to locals first: a store into the caller's matrix could alias the model's doubles.
  // Moments are taken about o, the first joint's origin: M(i, j) = z_i . (N_j + (c_j - o) x F_j)
  // + F_j . ((p_i - o) x z_i), with the line moment (p_i - o) x z_i of each axis computed once.
  const Vec3 o = b.p[0];
  std::array<Vec3, N> line;
  for (int i = 0; i < N; ++i) line[i] = (b.p[i] - o).cross(b.z[i]);
  double cm = 0.0;
  Vec3 cc = Vec3::Zero();
  Mat3 cI = Mat3::Zero();
  Eigen::Matrix<double, N, N> M;
  Eigen::Matrix<double, N, 1> gt;
  for (int j = N - 1; j >= 0; --j) {
    const double mj = m.body[j].mass_kg;
    const double M2 = cm + mj;
    if (M2 > 0.0) {
      // Two bodies about their joint CoM: I_1 + I_2 + mu (|d|^2 1 - d d^T), mu = m_1 m_2 / (m_1 + m_2).
      const Vec3 d = b.c[j] - cc;
      const double mu = cm * mj / M2;
      cI += b.I[j] + mu * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
      cc += (mj / M2) * d;
      cm = M2;
    }
    // Wrench on the composite body for a unit motion of joint j (moment about o).
    Vec3 F, N0;
    if (m.prismatic[j]) {
      F = cm * b.z[j];
      N0 = (cc - o).cross(F);
    } else {
      F = cm * b.z[j].cross(cc - b.p[j]);
      N0 = cI * b.z[j] + (cc - o).cross(F);
    }
    for (int i = 0; i <= j; ++i) {
      const double v = m.prismatic[i] ? b.z[i].dot(F) : b.z[i].dot(N0) + F.dot(line[i]);
      M(i, j) = v;
      M(j, i) = v;
    }
    // Holding the composite body against gravity: minus the moment (or force) of its weight.
    gt(j) = m.prismatic[j] ? -b.z[j].dot(cm * g_world) : -b.z[j].dot((cc - b.p[j]).cross(cm * g_world));
  }
  M_out = M;
  if (gravity_tau) *gravity_tau = gt;
}

template <int N>
void chainBiasTorques(const ChainModel<N>& m, const ChainFrames<N>& f, const Eigen::Matrix<double, N, 1>& qd,
                      const Vec3& g_world, Eigen::Matrix<double, N, 1>& tau) {
  ChainBodies<N> b;
  chainBodies(m, f.joint.data(), b);
  chainBiasTorques(m, b, qd, g_world, tau);
}

template <int N>
void chainBiasTorques(const ChainModel<N>& m, const ChainBodies<N>& b, const Eigen::Matrix<double, N, 1>& qd,
                      const Vec3& g_world, Eigen::Matrix<double, N, 1>& tau_out) {
  std::array<Vec3, N> Fi, Ni;
  Vec3 w = Vec3::Zero(), wd = Vec3::Zero(), a = -g_world, p_prev = Vec3::Zero();
  for (int i = 0; i < N; ++i) {
    const Vec3 r = b.p[i] - p_prev;
    a += wd.cross(r) + w.cross(w.cross(r));  // origin acceleration, carried by the previous body
    const Vec3 zq = b.z[i] * qd(i);
    if (m.prismatic[i]) {
      a += 2.0 * w.cross(zq);  // Coriolis of the sliding origin (qdd = 0)
    } else {
      wd += w.cross(zq);
      w += zq;
    }
    const Vec3 rc = b.c[i] - b.p[i];
    const Vec3 ac = a + wd.cross(rc) + w.cross(w.cross(rc));
    Fi[i] = m.body[i].mass_kg * ac;
    Ni[i] = b.I[i] * wd + w.cross(b.I[i] * w);
    p_prev = b.p[i];
  }
  // Wrench of bodies i..N-1, its moment about o = p[0]: tau_i = z_i . (n_o - (p_i - o) x f)
  // = z_i . n_o + f . ((p_i - o) x z_i).
  const Vec3 o = b.p[0];
  Vec3 fn = Vec3::Zero(), no = Vec3::Zero();
  Eigen::Matrix<double, N, 1> tau;
  for (int i = N - 1; i >= 0; --i) {
    no += Ni[i] + (b.c[i] - o).cross(Fi[i]);
    fn += Fi[i];
    tau(i) = m.prismatic[i] ? b.z[i].dot(fn) : b.z[i].dot(no) + fn.dot((b.p[i] - o).cross(b.z[i]));
  }
  tau_out = tau;
}

#define MOCAMAN_CHAIN(N)                                                                                             \
  template ChainModel<N> chainModelFromKdl<N>(const KDL::Chain&);                                                    \
  template void chainForward<N>(const ChainModel<N>&, const Eigen::Matrix<double, N, 1>&, ChainFrames<N>&);          \
  template void chainJacobian<N>(const ChainModel<N>&, const ChainFrames<N>&, const Vec3&,                           \
                                 Eigen::Matrix<double, 6, N>&);                                                      \
  template void chainMass<N>(const ChainModel<N>&, const ChainFrames<N>&, Eigen::Matrix<double, N, N>&, const Vec3&, \
                             Eigen::Matrix<double, N, 1>*);                                                          \
  template void chainMass<N>(const ChainModel<N>&, const ChainBodies<N>&, Eigen::Matrix<double, N, N>&, const Vec3&, \
                             Eigen::Matrix<double, N, 1>*);                                                          \
  template void chainBodies<N>(const ChainModel<N>&, const Eigen::Isometry3d*, ChainBodies<N>&);                     \
  template void chainBiasTorques<N>(const ChainModel<N>&, const ChainBodies<N>&, const Eigen::Matrix<double, N, 1>&, \
                                    const Vec3&, Eigen::Matrix<double, N, 1>&);                                      \
  template void chainBiasTorques<N>(const ChainModel<N>&, const ChainFrames<N>&, const Eigen::Matrix<double, N, 1>&, \
                                    const Vec3&, Eigen::Matrix<double, N, 1>&);
MOCAMAN_CHAIN(7)
MOCAMAN_CHAIN(10)
#undef MOCAMAN_CHAIN

}  // namespace mocaman
