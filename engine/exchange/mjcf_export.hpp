// MuJoCo MJCF export of a compiled model (MuJoCo 2.2 XML reference): the spanning tree at the
// level in force as nested bodies, each with its link frame (pos, quat = M_k), its joint
// (hinge or slide through the axis point, in the link frame), its inertia at the centre of
// mass on principal axes (inertial pos, quat, diaginertia), every visual as a group-1 geom
// and every collision shape as a group-3 geom (meshes and box, cylinder, sphere primitives).
// Fixed links are merged into the body they are welded to (the world for the ground's): their
// geoms and sites move there with the fixed transform, their inertia is added by the
// parallel-axis theorem, and report.merged_links names them. Mesh files MuJoCo 2.2 cannot
// read (COLLADA, ASCII STL and others; it reads binary STL, OBJ, MSH) are converted to binary STL through
// options.convert_mesh into NAME_meshes/ next to the output (report.converted_meshes), or
// listed as not held with their geoms left out. The
// reflected rotor inertia's diagonal as joint armature; gear loops as joint equalities (two
// joints) or fixed tendons held at a length (more); torsional springs as joint stiffness;
// gravity as the model's; contacts off; no damping, friction loss or actuators.
// What MJCF cannot hold is listed in the report, never dropped silently.
#pragma once

#include "engine/exchange/export_tree.hpp"

#include <string>

namespace rs {

/// MuJoCo's lower bound for the mass and principal moments of a moving body; the exporter
/// raises smaller values of a body with a joint (its merged fixed links included) to it, and a
/// tensor breaking A + B ≥ C by the least amount, and names the link in report.adjusted_links.
inline constexpr double kMjcfMinInertia = 1e-9;

/// The MJCF text of `model` (compiled at the level to export) with names and meshes from
/// `graph`. Appends to `report` what MJCF cannot hold. Throws nothing on a compiled model.
std::string exportMjcf(const Model& model, const FlatGraph& graph, const ExportOptions& options, ExportReport& report);

}  // namespace rs
