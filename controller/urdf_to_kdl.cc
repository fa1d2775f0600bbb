#include "controller/urdf_to_kdl.h"

#include <filesystem>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <stdexcept>

namespace mocaman {
namespace {

KDL::Vector toKdl(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

KDL::Frame toKdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    toKdl(p.position));
}

KDL::RigidBodyInertia toKdl(const urdf::InertialSharedPtr& in) {
  if (!in) return KDL::RigidBodyInertia::Zero();
  const KDL::Frame origin = toKdl(in->origin);
  const KDL::RotationalInertia about_com_inertial_frame(in->ixx, in->iyy, in->izz, in->ixy, in->ixz, in->iyz);
  // Rotate the inertia about the CoM from the <inertial> frame into the link frame (KDL has no
  // rotation of a RotationalInertia alone, so go through a massless RigidBodyInertia).
  const KDL::RotationalInertia about_com_link_frame =
      (origin.M * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), about_com_inertial_frame)).getRotationalInertia();
  return KDL::RigidBodyInertia(in->mass, origin.p, about_com_link_frame);
}

KDL::Joint toKdl(const urdf::Joint& j) {
  const KDL::Frame origin = toKdl(j.parent_to_joint_origin_transform);
  const KDL::Vector axis = origin.M * toKdl(j.axis);
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: return KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC: return KDL::Joint(j.name, origin.p, axis, KDL::Joint::TransAxis);
    case urdf::Joint::FIXED: return KDL::Joint(j.name, KDL::Joint::None);
    default:
      throw std::runtime_error("joint '" + j.name +
                               "': only revolute, continuous, prismatic and fixed joints are supported");
  }
}

void addChildren(const urdf::LinkConstSharedPtr& link, KDL::Tree& tree) {
  for (const auto& child : link->child_links) {
    const auto& joint = child->parent_joint;
    KDL::Segment seg(child->name, toKdl(*joint), toKdl(joint->parent_to_joint_origin_transform),
                     toKdl(child->inertial));
    tree.addSegment(seg, link->name);
    addChildren(child, tree);
  }
}

// Inertia of the subtree rooted at element `el`, in el's link frame; all of it must be rigid.
KDL::RigidBodyInertia rigidSubtreeInertia(const KDL::TreeElement& el) {
  KDL::RigidBodyInertia total = GetTreeElementSegment(el).getInertia();
  for (const auto& child_it : GetTreeElementChildren(el)) {
    const KDL::Segment& child = GetTreeElementSegment(child_it->second);
    if (child.getJoint().getType() != KDL::Joint::None)
      throw std::runtime_error("branch '" + child.getName() + "' off the chain has a moving joint");
    total = total + child.pose(0.0) * rigidSubtreeInertia(child_it->second);
  }
  return total;
}

}  // namespace

KDL::Tree kdlTreeFromUrdfFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))  // a directory, a FIFO (would block), a missing file
    throw std::runtime_error(path +
                             (std::filesystem::exists(path, ec) ? ": not a regular file" : ": cannot open file"));
  // urdfdom reports its parse errors on stderr through console_bridge, several lines each: the
  // caller's one line (": not a valid URDF") says it instead.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) throw std::runtime_error(path + ": not a valid URDF");
  KDL::Tree tree(model->getRoot()->name);
  addChildren(model->getRoot(), tree);
  return tree;
}

KDL::Chain chainWithLumpedBranches(const KDL::Tree& tree, const std::string& root, const std::string& tip) {
  KDL::Chain plain;
  if (!tree.getChain(root, tip, plain)) throw std::runtime_error("no chain from '" + root + "' to '" + tip + "'");
  const auto& segments = tree.getSegments();
  KDL::Chain lumped;
  for (unsigned i = 0; i < plain.getNrOfSegments(); ++i) {
    const KDL::Segment& seg = plain.getSegment(i);
    const std::string next = i + 1 < plain.getNrOfSegments() ? plain.getSegment(i + 1).getName() : "";
    KDL::RigidBodyInertia inertia = seg.getInertia();
    for (const auto& child_it : GetTreeElementChildren(segments.at(seg.getName()))) {
      if (child_it->first == next) continue;
      const KDL::Segment& child = GetTreeElementSegment(child_it->second);
      if (child.getJoint().getType() != KDL::Joint::None)
        throw std::runtime_error("branch '" + child.getName() + "' off the chain has a moving joint");
      inertia = inertia + child.pose(0.0) * rigidSubtreeInertia(child_it->second);
    }
    lumped.addSegment(KDL::Segment(seg.getName(), seg.getJoint(), seg.getFrameToTip(), inertia));
  }
  return lumped;
}

}  // namespace mocaman
