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
//   root link → the ground; gateways `base` (the root link) and `flange` (the last link of the
//              longest chain from the root)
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
};

/// Reads the URDF file at `path` into a Scene (see the header comment). Throws SceneError.
Scene importUrdf(const std::string& path, const UrdfImportOptions& options = {});

}  // namespace rs
