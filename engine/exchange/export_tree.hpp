// What the URDF and MJCF exporters share: the compiled model's spanning tree at the level in
// force, seen as bodies with one joint each (the main chain above the low level), the
// lumped inertias split back into mass, centre of mass and tensor, the module's gateway
// frames, and the list of what the target format cannot hold.
#pragma once

#include "engine/format/model.hpp"
#include "engine/model/graph.hpp"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace rs {

/// What an export could not carry into the target format, one sentence per item, so that
/// nothing is dropped silently.
struct ExportReport {
  std::vector<std::string> cannot_hold;  ///< "closed loop through joint 'j4' ..."
  std::vector<std::string> adjusted_links;  ///< links whose inertia was changed to pass the target's checks
  std::vector<RigidInertia> adjusted_exact; ///< per adjusted link, its inertia as it was (body frame, merged links included)
  std::vector<std::string> merged_links;    ///< fixed links written into the body they are welded to
  std::vector<std::string> converted_meshes;///< "SOURCE -> TARGET": mesh files rewritten in a format the target reads
};

/// What an exporter needs besides the model.
struct ExportOptions {
  std::string name = "robot";  ///< robot / model name
  /// Named frames to write (a gateway's name and its full port name, "flange", "L6.tool").
  std::vector<std::pair<std::string, std::string>> frames;
  std::string output_dir;      ///< directory of the output file: mesh paths are written relative to it ("" : as resolved)
  /// Writes the mesh file `source` as binary STL at `target` (an absolute path); "" when done,
  /// else why not. MJCF export calls it for meshes MuJoCo cannot read (not binary STL, OBJ or MSH).
  /// Unset: such meshes are listed as not held.
  std::function<std::string(const std::string& source, const std::string& target)> convert_mesh;
  /// Directory for converted meshes, relative to output_dir ("": NAME_meshes).
  std::string converted_mesh_dir;
};

/// Principal axes of a rotational inertia: I_c = R diag(d) Rᵀ, d ascending, det R = +1.
struct PrincipalInertia {
  Vec3 moments = Vec3::Zero();   ///< d [kg·m²]
  Mat3 axes = Mat3::Identity();  ///< R, columns the principal axes
};

/// Eigen-decomposition of a symmetric 3×3 inertia tensor (see PrincipalInertia).
PrincipalInertia principalInertia(const Mat3& I_com);

/// Mass, centre of mass and tensor about it from a generalized inertia about the frame origin,
///   J = [I_c + m[c][c]ᵀ, m[c]; m[c]ᵀ, m·1]:  m = J₃₃, c = vee(J_{0:3,3:6})/m, I_c = J_ω − m[c][c]ᵀ
/// (c = 0 when m = 0).
RigidInertia rigidInertiaOf(const Mat6& J);

/// One link of the exported tree with its tree joint.
struct ExportBody {
  int link = 0;                       ///< compiled link
  int parent = 0;                     ///< compiled parent link (0: the ground)
  std::string name;                   ///< the link's full name
  SE3 pose;                           ///< M_k: pose in the parent link frame at q = 0
  int q = -1;                         ///< coordinate, -1 for a fixed joint
  std::string joint;                  ///< full name of its tree joint
  JointType type = JointType::Fixed;  ///< revolute, prismatic, screw or fixed
  Vec3 axis = Vec3::UnitZ();          ///< unit direction of S_k: ω (turning) or v (sliding), link frame
  Vec3 point = Vec3::Zero();          ///< turning joints: the point of the axis nearest the link origin, ω × v / |ω|²
  double pitch = 0.0;                 ///< screw joints: ω·v / |ω|² [m/rad]
  bool has_inertia = false;           ///< the level in force gives it a mass or a tensor
  RigidInertia inertia;               ///< at the level in force (lumped at the intermediate level)
  std::vector<MeshRef> visuals;       ///< the flat link's visual shapes, offsets in its link frame
  std::vector<MeshRef> collisions;    ///< its collision shapes (none: it collides with its visuals)
};

/// A named frame to export: on a body, at a pose in its frame.
struct ExportFrame {
  std::string name;  ///< the gateway's name
  int link = 0;      ///< compiled link
  SE3 pose;          ///< T_link_frame
};

/// The compiled tree ready for writing: bodies in compiled order (parents first).
struct ExportTree {
  std::string ground;               ///< ground link's name
  std::vector<MeshRef> ground_visuals;     ///< the ground's visual shapes, in its frame
  std::vector<MeshRef> ground_collisions;  ///< the ground's collision shapes (none: its visuals)
  std::vector<ExportBody> bodies;   ///< compiled links 1..nlinks−1
  std::vector<ExportFrame> frames;  ///< named frames found in the model
};

/// Builds the export tree. Adds to `report` the named frames it cannot find.
ExportTree exportTree(const Model& model, const FlatGraph& graph, const ExportOptions& options, ExportReport& report);

/// Shortest decimal text that reads back as exactly `x` ("0.4318", "1e-09").
std::string formatNumber(double x);
/// "x y z" with formatNumber; components below 1e-15·max(1, |v|∞) (rounding residue) as 0.
std::string formatVector(const Vec3& v);

/// Path of a mesh as the exported file should name it: relative to `output_dir` when given.
std::string meshPathFor(const MeshRef& mesh, const std::string& output_dir);

}  // namespace rs
