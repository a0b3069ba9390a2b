// URDF import (ROS URDF XML, read with tinyxml2 for its line numbers): a robot becomes one
// module of a scene, at the high level (the low level when it couples mimic joints).
//   link     → link: inertial (mass; com = origin xyz; tensor turned into link axes,
//              I = R I_inertial Rᵀ, R from origin rpy), the first visual mesh (else the
//              collision mesh), with package:// and relative paths resolved on a search path
//   joint    → joint: revolute, continuous (no position limits), prismatic, fixed; its origin
//              becomes a port on the parent link named after the joint; the child link's
//              origin is the child port; axis (default 1 0 0) normalised; limits (an effort or
//              velocity of 0 reads as not given)
//   mimic    → q_f = k q_l + c (follower f, leader l) becomes a belt, a gear loop of the scene:
//              pulleys (gear bodies, `pitch_radius`) on the two joints' child links, their axes
//              the joints' axes, radii r_f = r_l / |k| (scaled so that each pair's radii sum to
//              half the centre distance); open when k and the axes agree in sign (ε = +1),
//              crossed otherwise, so that BuildGM gives q_l − (1/k) q_f = const (`rstation gears`).
//              The offset c is the follower's `initial` (= k·initial_l + c), where the belt
//              engages; the follower's actuation is `transmission`, and the module is at the low
//              level (a belt is a transmission element), where the follower is not an
//              independent coordinate (`--set NAME=high` frees it). Mapped only for two revolute
//              joints on one parent link with parallel, distinct axes and k ≠ 0; otherwise the
//              mimic is warned about, saying which condition fails, and the joint stays driven.
//              A mimic naming no joint of the URDF (or its own) is an error.
//   root link → the ground; gateways `base` (the root link) and `flange`: the link asked for
//              (UrdfImportOptions::flange), else the end of the longest chain from the root not
//              on a gripper, else the end of the longest chain. A link is on a gripper when the
//              joint into it, or one before it, is a mimic (leader or follower), is named
//              *finger* or *gripper* (or its child link is), moves on a link named *hand*, or
//              is a prismatic joint whose parent carries a second one (two finger slides).
//              UrdfImportNotes says which link and why.
// Bad input throws SceneError with every problem found, each naming the file, the line
// (tinyxml2's GetLineNum(); the column is given as 1) and the element: a link with two
// parents or a cycle (URDF is a tree), a missing link or mesh, a zero axis, an inertia that is
// not positive definite or breaks the triangle inequality, an unsupported joint type. Unknown
// or ignored tags are warnings in Scene::warnings.
#pragma once

#include "engine/model/graph.hpp"

#include <string>
#include <vector>

namespace rs {

/// How a URDF is read.
struct UrdfImportOptions {
  /// Directories searched for package://PKG/PATH (as DIR/PKG/PATH, then DIR/PATH) and for
  /// relative mesh paths not found next to the URDF.
  std::vector<std::string> search_path;
  bool missing_mesh_is_warning = false;  ///< a mesh not found only warns (and is left out)
  bool unphysical_inertia_is_warning = false;  ///< published data: an unphysical inertia only warns (inertia_check: warn)
  std::string flange;  ///< the link of the `flange` gateway ("": chosen, see the header comment); not a link: an error
};

/// What the import chose that the user should be told.
struct UrdfImportNotes {
  std::string flange;         ///< the link of the `flange` gateway ("" : none, a robot of one link)
  std::string flange_reason;  ///< why that link ("the end of the longest chain not on a gripper (...)")
};

/// Reads the URDF file at `path` into a Scene (see the header comment), filling `notes` when
/// given. Throws SceneError.
Scene importUrdf(const std::string& path, const UrdfImportOptions& options = {}, UrdfImportNotes* notes = nullptr);

}  // namespace rs
