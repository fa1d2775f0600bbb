#include "sim/human/worker_arm.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/world/mj_handles.h"

namespace mocaman {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string v3(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.12g %.12g %.12g", v.x(), v.y(), v.z());
  return buf;
}

// A segment's body content: inertia at its centre of mass, a capsule for the eye, no contacts.
std::string segmentBody(const Segment& s, double radius_m) {
  const double it = s.mass_kg * s.gyration_m * s.gyration_m, il = s.mass_kg * radius_m * radius_m / 2.0;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "<inertial pos=\"0 0 %.12g\" mass=\"%.12g\" diaginertia=\"%.12g %.12g %.12g\"/>"
                "<geom type=\"capsule\" fromto=\"0 0 0 0 0 %.12g\" size=\"%.12g\" contype=\"0\" conaffinity=\"0\" "
                "rgba=\"0.85 0.68 0.55 1\"/>",
                -s.com_m, s.mass_kg, it, it, il, -s.length_m, radius_m);
  return buf;
}

Eigen::Matrix3d rot(const Vec3& axis, double a) { return Eigen::AngleAxisd(a, axis).toRotationMatrix(); }

}  // namespace

std::string workerArmMjcf(const ArmSegments& a, const Vec3& shoulder, double payload_kg) {
  std::string payload;
  if (payload_kg > 0.0) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "<body name=\"worker_payload\" pos=\"0 0 %.12g\"><inertial pos=\"0 0 0\" mass=\"%.12g\" "
                  "diaginertia=\"1e-4 1e-4 1e-4\"/></body>",
                  -a.hand.com_m, payload_kg);
    payload = buf;
  }
  return "<body name=\"worker_trunk\" mocap=\"true\" pos=\"0 0 0\">"
         "<body name=\"worker_upper_arm\" pos=\"" +
         v3(shoulder) +
         "\">"
         "<joint name=\"worker_shoulder_flex\" type=\"hinge\" axis=\"0 -1 0\" damping=\"0.2\"/>"
         "<joint name=\"worker_shoulder_abd\" type=\"hinge\" axis=\"-1 0 0\" damping=\"0.2\"/>"
         "<joint name=\"worker_shoulder_rot\" type=\"hinge\" axis=\"0 0 1\" damping=\"0.2\"/>" +
         segmentBody(a.upper_arm, 0.045) + "<body name=\"worker_forearm\" pos=\"0 0 " + num(-a.upper_arm.length_m) +
         "\">"
         "<joint name=\"worker_elbow_flex\" type=\"hinge\" axis=\"0 -1 0\" damping=\"0.2\"/>" +
         segmentBody(a.forearm, 0.035) + "<body name=\"worker_hand\" pos=\"0 0 " + num(-a.forearm.length_m) + "\">" +
         segmentBody(a.hand, 0.03) + "<site name=\"worker_grip\" pos=\"0 0 " + num(-a.hand.com_m) +
         "\" size=\"0.01\"/>" + payload + "</body></body></body></body>";
}

std::string standaloneWorkerModel(const ArmSegments& a, const Vec3& trunk_pos, double payload_kg) {
  std::string arm = workerArmMjcf(a, Vec3::Zero(), payload_kg);
  arm.replace(arm.find("pos=\"0 0 0\""), 11, "pos=\"" + v3(trunk_pos) + "\"");
  return "<mujoco model=\"worker\"><compiler angle=\"radian\"/><option timestep=\"0.001\" integrator=\"Euler\"/>"
         "<worldbody>" +
         arm + "<body name=\"probe\" mocap=\"true\" pos=\"0 0 0\"/></worldbody></mujoco>";
}

Vec3 armGrip(const ArmSegments& a, const Vec4& q) {
  const Eigen::Matrix3d Ru = rot(-Vec3::UnitY(), q(0)) * rot(-Vec3::UnitX(), q(1)) * rot(Vec3::UnitZ(), q(2));
  const Eigen::Matrix3d Rf = Ru * rot(-Vec3::UnitY(), q(3));
  const Vec3 down(0, 0, -1);
  return a.upper_arm.length_m * (Ru * down) + (a.forearm.length_m + a.hand.com_m) * (Rf * down);
}

// Each joint turns the grip about its axis through its origin: J_i = a_i x (p - o_i).
Mat3x4 armGripJacobian(const ArmSegments& a, const Vec4& q) {
  const Eigen::Matrix3d R1 = rot(-Vec3::UnitY(), q(0)), R12 = R1 * rot(-Vec3::UnitX(), q(1));
  const Eigen::Matrix3d Ru = R12 * rot(Vec3::UnitZ(), q(2));
  const Vec3 down(0, 0, -1), elbow = a.upper_arm.length_m * (Ru * down);
  const Vec3 p = elbow + (a.forearm.length_m + a.hand.com_m) * (Ru * rot(-Vec3::UnitY(), q(3)) * down);
  Mat3x4 J;
  J.col(0) = (-Vec3::UnitY()).cross(p);
  J.col(1) = (R1 * -Vec3::UnitX()).cross(p);
  J.col(2) = (R12 * Vec3::UnitZ()).cross(p);
  J.col(3) = (Ru * -Vec3::UnitY()).cross(p - elbow);
  return J;
}

WorkerArm::WorkerArm(const mjModel* m, const ArmSegments& arm, const MuscleConfig& muscles)
    : m_(m), arm_(arm), cfg_(muscles), rng_(muscles.seed), jacp_(static_cast<size_t>(3 * m->nv)) {
  const char* joints[4] = {"worker_shoulder_flex", "worker_shoulder_abd", "worker_shoulder_rot", "worker_elbow_flex"};
  for (int i = 0; i < 4; ++i) dof_[i] = m->jnt_dofadr[mjIdOrThrow(m, mjOBJ_JOINT, joints[i])];
  const char* bodies[3] = {"worker_upper_arm", "worker_forearm", "worker_hand"};
  for (int i = 0; i < 3; ++i) body_[i] = mjIdOrThrow(m, mjOBJ_BODY, bodies[i]);
  // A load held in the hand is known to the worker: its weight is in the feed-forward too.
  body_[3] = mj_name2id(m, mjOBJ_BODY, "worker_payload");
  trunk_mocap_ = m->body_mocapid[mjIdOrThrow(m, mjOBJ_BODY, "worker_trunk")];
  if (trunk_mocap_ < 0) throw std::runtime_error("worker_trunk must be a mocap body");
  // The hand and half the forearm move with the grip: the mass the endpoint damping acts on.
  endpoint_mass_kg_ = arm.hand.mass_kg + 0.5 * arm.forearm.mass_kg;
}

Vec4 WorkerArm::q(const mjData* d) const {
  Vec4 q;
  for (int i = 0; i < 4; ++i) q(i) = d->qpos[m_->jnt_qposadr[m_->dof_jntid[dof_[i]]]];
  return q;
}

Vec4 WorkerArm::inverseKinematics(const mjData* d, const Vec3& grip_world, const Vec4& q_start) const {
  // Target in the trunk frame, relative to the shoulder.
  const Vec3 shoulder = Eigen::Map<const Vec3>(d->xpos + 3 * body_[0]);
  const Eigen::Quaterniond trunk(d->mocap_quat[4 * trunk_mocap_], d->mocap_quat[4 * trunk_mocap_ + 1],
                                 d->mocap_quat[4 * trunk_mocap_ + 2], d->mocap_quat[4 * trunk_mocap_ + 3]);
  const Vec3 target = trunk.conjugate() * (grip_world - shoulder);
  Vec4 q = q_start;
  const Vec4 rest(0.3, 0.2, 0.0, 0.6);  // where the swivel rests: elbow down, slightly out
  for (int it = 0; it < 12; ++it) {     // warm-started: one or two iterations a tick
    const Vec3 e = target - armGrip(arm_, q);
    if (e.norm() < 1e-5) break;  // 10 um: far below the grip coupling's stretch
    const Mat3x4 J = armGripJacobian(arm_, q);
    const double lambda = 1e-3;  // damping: well-behaved near the straight-elbow singularity
    const Eigen::Matrix4d A = J.transpose() * J + lambda * Eigen::Matrix4d::Identity();
    Vec4 step = A.ldlt().solve(J.transpose() * e + lambda * 0.1 * (rest - q));
    if (step.norm() > 0.3) step *= 0.3 / step.norm();  // a trust region: no jumps across postures
    q += step;
    q(3) = std::max(q(3), 0.0);  // the elbow does not hyperextend
  }
  return q;
}

// k_e J^T J on J's row space and k_0 on its null space (the swivel): the two act on orthogonal
// subspaces, so the endpoint stiffness is exactly k_e I.
Eigen::Matrix4d WorkerArm::jointStiffness(const Vec4& q) const { return jointStiffness(armGripJacobian(arm_, q)); }

Eigen::Matrix4d WorkerArm::jointStiffness(const Mat3x4& J) const {
  const Eigen::Matrix4d N =
      Eigen::Matrix4d::Identity() - J.transpose() * (J * J.transpose()).ldlt().solve(J);  // I - J^+ J
  return cfg_.endpoint_stiffness_N_per_m * J.transpose() * J + cfg_.null_stiffness_Nm_per_rad * N;
}

Eigen::Matrix3d WorkerArm::endpointStiffness(const Vec4& q) const {
  const Mat3x4 J = armGripJacobian(arm_, q);
  return (J * jointStiffness(q).inverse() * J.transpose()).inverse();
}

Vec4 WorkerArm::gravityTorques(const mjData* d) const {
  // The torques that hold the arm's own segments (and a held load) against gravity: sum of J_com^T m g.
  Vec4 g = Vec4::Zero();
  std::vector<mjtNum>& jacp = jacp_;
  for (int b : body_) {
    if (b < 0) continue;
    mj_jacBodyCom(m_, d, jacp.data(), nullptr, b);
    const double w = m_->body_mass[b] * -m_->opt.gravity[2];
    for (int i = 0; i < 4; ++i) g(i) += jacp[static_cast<size_t>(2 * m_->nv + dof_[i])] * w;  // z row
  }
  return g;
}

void WorkerArm::apply(mjData* d, const Vec4& q_target) {
  const Vec4 qnow = q(d);
  Vec4 qd;
  for (int i = 0; i < 4; ++i) qd(i) = d->qvel[dof_[i]];
  const Mat3x4 J = armGripJacobian(arm_, qnow);
  const Eigen::Matrix4d K = jointStiffness(J);
  const double d_e = 2.0 * cfg_.damping_ratio * std::sqrt(cfg_.endpoint_stiffness_N_per_m * endpoint_mass_kg_);
  const Eigen::Matrix4d D = d_e * J.transpose() * J + 0.5 * Eigen::Matrix4d::Identity();
  tau_ = K * (q_target - qnow) - D * qd + gravityTorques(d);
  if (cfg_.motor_noise > 0.0)  // signal-dependent noise: larger torques are noisier
    for (int i = 0; i < 4; ++i) tau_(i) += cfg_.motor_noise * std::abs(tau_(i)) * normal_(rng_);
  for (int i = 0; i < 4; ++i) d->qfrc_applied[dof_[i]] = tau_(i);
}

}  // namespace mocaman
