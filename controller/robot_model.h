// RobotModel: MOCA's kinematics and arm dynamics from the URDF (KDL), as the real controller
// computes them. Whole-body configuration q = (base x, y, yaw in the odometry frame; arm q1..q7).
// Frames are returned in the odometry ("world") frame. Arm dynamics assume an upright link0 (the
// base only yaws), so gravity is (0, 0, -9.81) in link0; base motion is not in the Coriolis term.
// A payload (mass, CoM in the tcp frame) can be blended in with a fraction in [0, 1], like
// franka's setLoad; both dynamics sets are prebuilt so nothing allocates per call. The URDF is
// parsed into a KDL tree; the per-tick computations run on chain kernels extracted from it
// (controller/chain_kernels.h), with the last configuration's frames cached.
#pragma once
#include <array>
#include <memory>
#include <string>

#include <kdl/chain.hpp>

#include "controller/eigen_types.h"

namespace mocaman {

struct RobotModelConfig {
  std::string urdf_path;
  // Reflected rotor inertia added to M's diagonal (= the MJCF's joint armature, as menagerie's Panda).
  std::array<double, kArmDof> arm_armature_kgm2{0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1};
  double payload_mass_kg = 1.5;                        // the paper's sprayer
  Vec3 payload_com_tcp_m = Vec3(0.0389, 0.0, 0.0318);  // sprayer CoM in the tcp frame (nominal grasp)
};

enum class Frame { kTcp = 0, kFtSensor, kHandle, kNozzle, kFlange, kCount };

class RobotModel {
 public:
  explicit RobotModel(const RobotModelConfig& config);
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const RobotModelConfig& config() const { return config_; }

  // Pose of a frame in the world frame.
  Pose framePose(Frame frame, const Vec10& q) const;
  // 6x10 Jacobian of the tcp: world-frame twist (v; w) of the tcp origin.
  void tcpJacobian(const Vec10& q, Mat6x10& J) const;
  // Arm joint-space inertia (armature included), gravity torques (the torques that hold the arm
  // still), Coriolis/centrifugal torques C(q, qd) qd. payload_fraction in [0, 1].
  void armMass(const Vec7& q, double payload_fraction, Mat7& M) const;
  void armGravity(const Vec7& q, double payload_fraction, Vec7& g) const;
  void armCoriolis(const Vec7& q, const Vec7& qd, double payload_fraction, Vec7& c) const;
  // All three at once (one forward pass).
  void armDynamics(const Vec7& q, const Vec7& qd, double payload_fraction, Mat7& M, Vec7& g, Vec7& c) const;
  // The same at the arm part of a whole-body configuration, on the frames of its whole-body pass
  // (what the 1 kHz loop uses: the kinematics' forward pass serves the dynamics too).
  void armDynamics(const Vec10& q, const Vec7& qd, double payload_fraction, Mat7& M, Vec7& g, Vec7& c) const;

  // The KDL chains, for tests that check the kernels against KDL's own solvers.
  const KDL::Chain& kdlWholeBodyChain(Frame frame) const;
  const KDL::Chain& kdlArmChain(bool with_payload) const;

  // Sum of link masses of the whole URDF [kg] and of one link by name (0 if unknown).
  double totalMass() const;
  double linkMass(const std::string& link) const;

 private:
  struct Impl;
  RobotModelConfig config_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mocaman
