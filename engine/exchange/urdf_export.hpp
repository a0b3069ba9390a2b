// URDF export of a compiled model (ROS URDF XML): the spanning tree at the level in force as
// links and joints. A URDF child link's frame is its joint frame, on the joint's axis: a link
// whose tree joint turns about an axis that misses its origin is written in the frame
// F_k = L_k · Trans(r_k), r_k the axis' point nearest the origin (orientation kept), so that
//   joint origin = F_parent⁻¹ · M_k · F_k,  axis = ω (unchanged),
// and its inertial and meshes are shifted by −r_k. Inertias are the level's (lumped at the
// intermediate level). Named frames that are not a link origin become fixed child links.
// Two-joint gear loops become mimic joints. What URDF cannot hold (closed loops, springs,
// armature, other gear loops, gravity other than −9.81 z) is listed in the report.
#pragma once

#include "engine/exchange/export_tree.hpp"

#include <string>

namespace rs {

/// Stand-in written for an unlimited prismatic joint's bounds (URDF requires them) [m].
inline constexpr double kUrdfUnboundedPrismatic = 1e9;

/// The URDF text of `model` with names and meshes from `graph`. Appends to `report` what
/// URDF cannot hold.
std::string exportUrdf(const Model& model, const FlatGraph& graph, const ExportOptions& options, ExportReport& report);

/// The pose of link k's URDF frame in its RStation link frame, Trans(r_k) (identity when its
/// joint's axis passes through the origin, or it has no turning joint).
SE3 urdfFrameOf(const Model& model, int link);

}  // namespace rs
