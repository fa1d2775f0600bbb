// URDF (urdfdom) -> KDL tree, and chains whose links carry the inertia of the rigidly attached
// side branches. Written here because Debian's kdl_parser drags in roscpp.
#pragma once
#include <kdl/chain.hpp>
#include <kdl/tree.hpp>
#include <string>

namespace mocaman {

// Parses the URDF file and builds the KDL tree rooted at the URDF's root link.
// Throws std::runtime_error naming the file on a parse failure.
KDL::Tree kdlTreeFromUrdfFile(const std::string& path);

// The chain root -> tip, where each segment's inertia also holds every fixed-jointed subtree that
// hangs off it but is not on the chain (e.g. the F/T sensor and handle beside the gripper), so
// chain dynamics equal the tree's. Throws if such a subtree contains a moving joint.
KDL::Chain chainWithLumpedBranches(const KDL::Tree& tree, const std::string& root, const std::string& tip);

}  // namespace mocaman
