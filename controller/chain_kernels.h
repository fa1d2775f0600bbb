// Fast kinematics and dynamics of a serial chain, on parameters extracted once from a KDL chain:
// each moving joint is a fixed transform followed by a rotation about (or a translation along) a
// local axis, and carries the rigid body up to the next joint (fixed segments lumped in). One
// forward pass computes every joint frame; the Jacobian, CRBA mass matrix and RNE torques reuse
// it. KDL stays the reference: tests/controller/test_chain_kernels.cc checks these against KDL's
// solvers, and tests/sim/test_model_pair.cc against MuJoCo. Fixed sizes, no allocation per call.
#pragma once
#include <kdl/chain.hpp>

#include <array>

#include "controller/eigen_types.h"

namespace mocaman {

struct ChainBody {
  double mass_kg = 0.0;
  Vec3 com_m = Vec3::Zero();        // in the joint's frame
  Mat3 inertia_com = Mat3::Zero();  // about the CoM, in the joint's frame
};

inline constexpr int kPreIdentity = -1, kPreGeneral = -2;  // ChainModel::pre_axis other than an axis

template <int N>
struct ChainModel {
  std::array<Eigen::Isometry3d, N> pre;  // parent joint frame -> this joint's frame at q = 0
  // The rotation of `pre` when it is exactly a turn about a coordinate axis (its index, cosine and
  // sine; URDF origins with one rpy angle are), so composing it turns two columns; kPreIdentity
  // when it is exactly the identity, kPreGeneral otherwise.
  std::array<int, N> pre_axis{};
  std::array<double, N> pre_cos{}, pre_sin{};
  std::array<Vec3, N> axis;  // in the joint's own frame
  // When the axis is a coordinate axis (as every URDF joint of MOCA's is): its index and sign, so
  // a rotation turns two columns instead of composing a general axis-angle matrix; else -1.
  std::array<int, N> axis_index{};
  std::array<double, N> axis_sign{};
  std::array<bool, N> prismatic{};
  std::array<ChainBody, N> body;
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();  // last joint frame -> chain tip
};

template <int N>
struct ChainFrames {
  std::array<Eigen::Isometry3d, N> joint;  // world pose of each joint frame (after its motion)
  Eigen::Isometry3d tip;
};

// What the inertial kernels need of one model at one set of frames, in the world frame: computed
// once, shared by the mass matrix and the bias torques.
template <int N>
struct ChainBodies {
  std::array<Vec3, N> z, p, c;  // joint axis, joint origin, body centre of mass
  std::array<Mat3, N> I;        // body inertia about its centre of mass
};

// Builds the model from a KDL chain with exactly N moving joints (throws otherwise).
// `tip_offset` is appended after the chain's last segment.
template <int N>
ChainModel<N> chainModelFromKdl(const KDL::Chain& chain);

template <int N>
void chainForward(const ChainModel<N>& m, const Eigen::Matrix<double, N, 1>& q, ChainFrames<N>& f);

// The world-frame bodies of `m` on joint frames joint[0..N-1] (a ChainFrames' joints, or a
// contiguous run of a longer chain's joints that are the same physical frames).
template <int N>
void chainBodies(const ChainModel<N>& m, const Eigen::Isometry3d* joint, ChainBodies<N>& b);

// 6xN Jacobian of a point `p` (world) moving with the last joint's frame: rows (v; w).
template <int N>
void chainJacobian(const ChainModel<N>& m, const ChainFrames<N>& f, const Vec3& p, Eigen::Matrix<double, 6, N>& J);

// Joint-space inertia (CRBA), revolute or prismatic joints, base fixed. When `gravity_tau` is
// given, also the torques that hold the chain against `g_world`, from the same composite bodies.
template <int N>
void chainMass(const ChainModel<N>& m, const ChainFrames<N>& f, Eigen::Matrix<double, N, N>& M,
               const Vec3& g_world = Vec3::Zero(), Eigen::Matrix<double, N, 1>* gravity_tau = nullptr);
template <int N>
void chainMass(const ChainModel<N>& m, const ChainBodies<N>& b, Eigen::Matrix<double, N, N>& M,
               const Vec3& g_world = Vec3::Zero(), Eigen::Matrix<double, N, 1>* gravity_tau = nullptr);

// Inverse dynamics with qdd = 0 (RNE): the torques of gravity `g_world` (e.g. (0,0,-9.81)) plus
// the Coriolis/centrifugal terms at qd.
template <int N>
void chainBiasTorques(const ChainModel<N>& m, const ChainFrames<N>& f, const Eigen::Matrix<double, N, 1>& qd,
                      const Vec3& g_world, Eigen::Matrix<double, N, 1>& tau);
template <int N>
void chainBiasTorques(const ChainModel<N>& m, const ChainBodies<N>& b, const Eigen::Matrix<double, N, 1>& qd,
                      const Vec3& g_world, Eigen::Matrix<double, N, 1>& tau);

}  // namespace mocaman
