#include "controller/urdf_to_kdl.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <mutex>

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

bool finite(const urdf::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const urdf::Pose& p) {
  return finite(p.position) && std::isfinite(p.rotation.x) && std::isfinite(p.rotation.y) &&
         std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

// urdfdom reads "nan" and "inf" as numbers: every number the model is built from must be finite
// (a NaN joint limit or inertia would reach the controller's torques), named by its element.
void checkFinite(const urdf::ModelInterface& model, const std::string& path) {
  for (const auto& [name, joint] : model.joints_) {
    const auto bad = [&](const char* what) {
      throw std::runtime_error(path + ": joint '" + name + "': " + what + " is not finite");
    };
    if (!finite(joint->parent_to_joint_origin_transform)) bad("<origin>");
    if (!finite(joint->axis)) bad("<axis>");
    if (const auto& l = joint->limits) {
      if (!std::isfinite(l->lower) || !std::isfinite(l->upper)) bad("<limit> lower/upper");
      if (!std::isfinite(l->effort) || !std::isfinite(l->velocity)) bad("<limit> effort/velocity");
      if (l->lower > l->upper) throw std::runtime_error(path + ": joint '" + name + "': <limit> lower is above upper");
    }
  }
  for (const auto& [name, link] : model.links_) {
    const urdf::InertialSharedPtr& in = link->inertial;
    if (!in) continue;
    if (!std::isfinite(in->mass) || in->mass < 0.0 || !finite(in->origin) || !std::isfinite(in->ixx) ||
        !std::isfinite(in->iyy) || !std::isfinite(in->izz) || !std::isfinite(in->ixy) || !std::isfinite(in->ixz) ||
        !std::isfinite(in->iyz))
      throw std::runtime_error(path + ": link '" + name + "': <inertial> is not finite (or its mass is negative)");
  }
}

// urdfdom reports its parse errors through console_bridge, several lines each, and for some (a
// mass it cannot read) goes on with a default value: any error it reports is the file's error,
// said in one line. console_bridge's handler is global, hence the lock (a sweep's runs load
// their controllers on several threads).
class FirstError : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

urdf::ModelInterfaceSharedPtr parseUrdfStrictly(const std::string& path) {
  static std::mutex console;
  const std::lock_guard<std::mutex> lock(console);
  FirstError errors;
  console_bridge::useOutputHandler(&errors);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  console_bridge::restorePreviousOutputHandler();
  std::string first = errors.first.substr(0, errors.first.find('\n'));
  while (!first.empty() && std::isspace(static_cast<unsigned char>(first.back()))) first.pop_back();
  if (!model || !first.empty())
    throw std::runtime_error(path + ": not a valid URDF" + (first.empty() ? "" : " (" + first + ")"));
  checkFinite(*model, path);
  return model;
}

}  // namespace

KDL::Tree kdlTreeFromUrdfFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))  // a directory, a FIFO (would block), a missing file
    throw std::runtime_error(path +
                             (std::filesystem::exists(path, ec) ? ": not a regular file" : ": cannot open file"));
  const urdf::ModelInterfaceSharedPtr model = parseUrdfStrictly(path);
  checkFinite(*model, path);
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
