// Library modules: joints that stand for small modules of revolutes (FORMAT.md).
//
//   spherical J  =  parent ─J~x─► J~1 ─J~y─► J~2 ─J~z─► child     (about the parent port's x, y, z)
//   universal J  =  parent ─J~x─► J~1 ─J~y─► child                 (about the parent port's x, y)
//
// The intermediate links J~k are massless and coincide with the parent port at q = 0, so each
// revolute's axis, written in its own parent frame, is the parent port's x, y or z.
#pragma once

#include "engine/model/graph.hpp"

#include <vector>

namespace rs {

/// True for the joint types that stand for library modules (spherical, universal).
bool isLibraryJoint(JointType type);

/// Axes of the revolutes a library joint expands into, in order (x, y, z or x, y); empty otherwise.
std::vector<Vec3> libraryJointAxes(JointType type);

/// Appends to graph the revolutes and massless links that the spherical or universal `joint`
/// (already resolved: parent/child links and ports, full name, module) stands for.
void expandLibraryJoint(const FlatJoint& joint, FlatGraph& graph);

}  // namespace rs
