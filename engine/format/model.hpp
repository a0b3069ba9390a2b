// The compiled model and the per-call data of the solvers (DESIGN.md §1, as MuJoCo's
// mjModel/mjData and Pinocchio's Model/Data).
//
// Model: immutable flat arrays, built once by compile() from a FlatGraph and a level per
// module. Link 0 is the ground. Every other link k has exactly one tree joint, found by
// depth-first search from the ground, and its pose in its parent is
//   f_{parent(k),k}(q) = M_k · exp([S_k] q_k)          (S_k in link k's frame).
// Every joint not on the spanning tree is a cut joint closing one loop:
//   T_a · P_a · exp([S_c] q_c) = T_b · P_b              (P = port poses, S_c in P_a's frame).
// Coordinates q (size nq) are the movable joints, tree and cut alike.
//
// Data: every buffer a solver touches, allocated once by Data(model).
#pragma once

#include "engine/format/force_elements.hpp"
#include "engine/lie/se3.hpp"
#include "engine/model/graph.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rs {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// A joint not on the spanning tree; it closes one loop.
struct CutJoint {
  int link_a = 0;          ///< link on the joint's parent side
  SE3 port_a;              ///< T_a_port of the parent-side port
  int link_b = 0;          ///< link on the joint's child side
  SE3 port_b;              ///< T_b_port of the child-side port
  Vec6 S = Vec6::Zero();   ///< joint screw in the parent-side port frame (zero when fixed)
  int q = -1;              ///< its coordinate, -1 when fixed
  int joint = -1;          ///< index into FlatGraph::joints
};

/// One loop: its cut joint and the tree coordinates on its two sides, with signs.
struct LoopMap {
  int cut = -1;                  ///< index into Model::cuts
  std::vector<int> q;            ///< coordinates on the loop (cut joint last when movable)
  std::vector<double> sign;      ///< +1 on the parent side of the cut joint, −1 on the child side
};

/// Why a set of independent coordinates does or does not determine the motion.
enum class Actuated { Exact, Under, Redundant };

/// The compiled robot (see header comment). Never mutated by a solver.
struct Model {
  // ---- sizes
  int nlinks = 0;   ///< links in the compiled model, ground included
  int nq = 0;       ///< coordinates: movable joints, tree and cut
  int ncut = 0;     ///< cut joints (= joint loops)
  int nc = 0;       ///< constraint rows, 6 per loop
  int dof = 0;      ///< degrees of freedom: nq − rank of the constraint Jacobian at q_init
  int rank = 0;     ///< rank of the constraint Jacobian at q_init

  // ---- links (nlinks; [0] is the ground)
  std::vector<std::string> link_name;   ///< full names
  std::vector<int> link_parent;         ///< parent link in the spanning tree (-1 for ground)
  std::vector<int> link_flat;           ///< index into FlatGraph::links
  std::vector<int> link_module;         ///< index into module arrays
  std::vector<Role> link_role;          ///< main or transmission
  std::vector<SE3> link_M;              ///< M_k: pose of link k in its parent at q = 0
  std::vector<Vec6> link_S;             ///< S_k: screw of its tree joint in its own frame
  std::vector<int> link_q;              ///< coordinate of its tree joint (-1: fixed or ground)
  std::vector<int> link_joint;          ///< index into FlatGraph::joints of its tree joint (-1 ground)
  std::vector<Mat6> link_inertia;       ///< generalized inertia in the link frame at the level in force
  std::vector<double> link_mass;        ///< mass at the level in force [kg]

  // ---- coordinates (nq)
  std::vector<std::string> q_name;      ///< full joint names
  std::vector<int> q_joint;             ///< index into FlatGraph::joints
  std::vector<int> q_link;              ///< link whose tree joint it is, -1 for a cut joint
  std::vector<JointType> q_type;        ///< revolute, prismatic or screw
  std::vector<Role> q_role;             ///< main or transmission
  std::vector<Actuation> q_actuation;   ///< who drives it (direct, transmission, motor, passive)
  VecX q_lower, q_upper;                ///< position limits
  VecX q_velocity, q_effort;            ///< velocity and effort limits
  VecX q_init;                          ///< assembly configuration (loops closed when dof > 0)

  // ---- loops
  std::vector<CutJoint> cuts;           ///< cut joints
  std::vector<LoopMap> loops;           ///< one per cut joint
  std::vector<int> independent;         ///< q_u: actuated coordinates at the levels in force
  std::vector<int> dependent;           ///< q_v: the others
  Actuated actuated = Actuated::Exact;  ///< do q_u determine the motion?

  // ---- frames: every link and every port, by full name ("L3", "L3.tool")
  std::vector<std::string> frame_name;
  std::vector<int> frame_link;          ///< link the frame is on
  std::vector<SE3> frame_pose;          ///< T_link_frame

  // ---- modules
  std::vector<std::string> module_path; ///< "" for the top
  std::vector<Level> module_level;      ///< level in force

  // ---- dynamics
  std::vector<SpringDamper> springs;   ///< spring-dampers present at the levels in force
  Vec3 gravity = Vec3(0.0, 0.0, -9.81); ///< gravitational acceleration in the ground frame [m/s²]

  // ---- what was left out at the levels in force
  int dropped_links = 0;                ///< transmission links not present as bodies
  int dropped_joints = 0;               ///< transmission joints not present

  /// Index of a frame by full name, or -1.
  int findFrame(const std::string& name) const;
  /// Index of a coordinate by full joint name, or -1.
  int findCoordinate(const std::string& name) const;
  /// Index of a module by path, or -1.
  int findModule(const std::string& path) const;
};

/// Scratch and results of the solvers; sized once for one Model.
struct Data {
  explicit Data(const Model& model);

  std::vector<SE3> link_pose;   ///< T_0k: pose of every link in the ground frame
  std::vector<Vec6> link_twist; ///< spatial twist of every link (ground frame), from fkVelocity
  std::vector<Vec6> link_bias;  ///< spatial bias acceleration (q̈ = 0), from fkVelocity
  Mat6X jacobian;               ///< 6 × nq frame Jacobian
  MatX constraint_jacobian;     ///< nc × nq spatial constraint Jacobian Φ_q
  VecX constraint_error;        ///< nc loop-closure errors (spatial twists)
  VecX constraint_bias;         ///< nc: Φ̇_q q̇, the loop's bias acceleration
  MatX gamma;                   ///< nv × nu: q̇_v = Γ q̇_u
  MatX dependent_pinv;          ///< nv × nc: Φ_v⁺, from loopVelocityMap
  VecX gamma_bias;              ///< nv: q̈_v = Γ q̈_u + γ
  VecX q_work;                  ///< nq scratch

  // ---- dynamics (engine/solve/rnea): body-frame quantities per link, [0] the ground
  std::vector<SE3> link_rel;    ///< T_parent,k = M_k exp([S_k] q_k)
  std::vector<Vec6> body_twist; ///< V_k in link k's frame
  std::vector<Vec6> body_accel; ///< V̇_k in link k's frame (gravity included as base acceleration)
  std::vector<Vec6> body_wrench;///< F_k: wrench the tree joint of k transmits to k, in k's frame
  VecX tau;                     ///< nq: joint forces and torques of the spanning tree
};

/// Compiles a flattened graph at its module levels into a Model. Throws SceneError when the
/// graph cannot be compiled (a link not reachable from the ground, a loop that does not
/// close at q_init, ...), naming the element.
Model compile(const FlatGraph& graph);

/// Counts of the compiled model per level, for `rstation info`.
struct ModelSummary {
  int links = 0, joints = 0, ports = 0, transmission = 0;
};

}  // namespace rs
