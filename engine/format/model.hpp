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
// Every gear mesh present closes a gear loop through its carrier, an exact linear constraint
//   k·q = offset                                         (engine/format/gears.hpp)
// so the constraint rows are 6 per joint loop, then one per gear loop: nc = 6·ncut + ngear.
//
// Data: every buffer a solver touches, allocated once by Data(model).
#pragma once

#include "engine/format/dynamics_tree.hpp"
#include "engine/format/force_elements.hpp"
#include "engine/lie/se3.hpp"
#include "engine/model/graph.hpp"
#include "engine/solve/least_squares.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace rs {

using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// One loop: its cut joint and the tree coordinates on its two sides, with signs.
struct LoopMap {
  int cut = -1;                  ///< index into Model::cuts
  std::vector<int> q;            ///< coordinates on the loop (cut joint last when movable)
  std::vector<double> sign;      ///< +1 on the parent side of the cut joint, −1 on the child side
};

/// A gear body of the compiled model: a gear, pulley, sprocket or rack on one link.
struct GearBody {
  std::string name;            ///< the link's full name
  int link = -1;               ///< compiled link it is on
  int flat_link = -1;          ///< index into FlatGraph::links
  bool rack = false;           ///< a rack (straight pitch line) rather than a pitch circle
  int teeth = 0;               ///< z (0: not given)
  double module = 0.0;         ///< m [m] (0: not given)
  double radius = 0.0;         ///< pitch radius [m] (0 for a rack)
  double face_width = 0.0;     ///< b [m] (0: not given), for the Lewis bending stress
  Vec3 axis = Vec3::UnitZ();   ///< unit axis in the link frame (a rack: its direction of travel)
  Vec3 center = Vec3::Zero();  ///< pitch circle centre on the axis (a rack: a point of its pitch line), link frame [m]
};

/// One gear loop (the paper's BuildGM): the mesh between gear bodies a and b closes a loop through
/// their carrier c, the link in which both axes are fixed, and the coordinates on the loop obey
///   Σ_n k_n (q_n − q0_n) = 0,  i.e.  k·q = offset,            q0: the assembly configuration,
/// with k = ±1 on the joints between the carrier and a and ±r on those between the carrier and b,
/// r = r_b / r_a (a rack is always side a, with r the pinion's pitch radius [m/rad]).
/// Worked example: spur gears a (20 teeth) and b (40 teeth) on bearings in one frame (the carrier):
/// k = (+1, +2), θ_a + 2 θ_b = 0, so b turns at −0.5 times a (Chrono's t = −0.5).
struct GearLoop {
  std::string name;                    ///< the mesh's full name
  MeshType type = MeshType::Spur;      ///< kind of mesh
  int mesh = -1;                       ///< index into FlatGraph::meshes
  int gear_a = -1;                     ///< index into Model::gears: the ±1 side (a rack when there is one)
  int gear_b = -1;                     ///< index into Model::gears: the ±r side
  int carrier = -1;                    ///< compiled link where the two axes meet
  std::vector<int> q;                  ///< coordinates on the loop: a's side (carrier → a), then b's side
  std::vector<double> k;               ///< their coefficients
  std::vector<int> side;               ///< per coordinate: 0 between carrier and a, 1 between carrier and b
  double ratio = 0.0;                  ///< r = r_b / r_a (rack: the pinion's pitch radius)
  double sense = 0.0;                  ///< ε = t_a·t_b = ±1: the senses of the two axes about the pitch point
  double offset = 0.0;                 ///< k·q at the assembly configuration
  Vec3 contact_a = Vec3::Zero();       ///< pitch point on a, carrier frame (belts: where the span leaves a)
  Vec3 contact_b = Vec3::Zero();       ///< pitch point on b, carrier frame (gears: = contact_a)
  Vec3 tangent = Vec3::Zero();         ///< t_a: velocity direction of a's pitch point per positive turn about its axis
  double efficiency = 1.0;             ///< η: a driving b, b receives η of the power a gives (engine/solve/losses.hpp)
  double reverse_efficiency = 1.0;     ///< η': b driving a (back-driven)
};

/// A motor rotor: a link turned by a revolute joint with actuation `motor`.
struct MotorRotor {
  int link = -1;                       ///< compiled link of the rotor
  int q = -1;                          ///< coordinate of its rotor joint
  double rotor_inertia = 0.0;          ///< about its axis [kg·m²] (0: not given)
  Friction friction;                   ///< the rotor's friction on q̇ of its joint
};

/// The friction of a transmission element of an intermediate-level module (a motor rotor, a
/// shaft's bearing), seen from the joints it drives: through the module's trains (its low level,
/// at the assembly configuration) the element turns at q̇_e = Σ h_n q̇_{q_n}, and its friction
/// torque τ_f(q̇_e) acts on those coordinates as h_n τ_f (the power τ_f q̇_e of the low level).
struct ReflectedFriction {
  std::string name;                    ///< the element's joint, full name
  std::vector<int> q;                  ///< coordinates it follows (independent ones of the model)
  std::vector<double> h;               ///< q̇_e per unit rate of each
  Friction friction;                   ///< its friction
};

/// A motor rotor of an intermediate-level module, lumped into Model::armature: it spins at
/// ω = Σ h_n q̇_{q_n} (the independent coordinates it follows), so its energy ½ I ω² adds
/// I h hᵀ to the armature. `joint` is the coordinate its own drive actuates: the term of ω its
/// reducer carries, which an elastic reducer moves to the motor side (engine/solve/plant.hpp).
struct ReflectedRotor {
  std::string name;                    ///< the rotor's link, full name
  double inertia = 0.0;                ///< I about its spin axis [kg·m²]
  std::vector<int> q;                  ///< coordinates it follows (independent ones of the model)
  std::vector<double> h;               ///< ω per unit rate of each
  int joint = -1;                      ///< the coordinate its drive actuates (one of q)
};

/// A payload or tool compiled onto the link that carries it (Scene::payloads). The RNEA adds its
/// inertia to that link's while Data::payload names it.
struct PayloadBody {
  std::string name;                    ///< as the scene names it
  int link = -1;                       ///< compiled link it rides on (not the ground)
  SE3 port;                            ///< T_link_port
  std::string port_name;               ///< full port name ("wrist/flange.tool")
  RigidInertia body;                   ///< mass, com and I_com in the port frame, as written
  Mat6 inertia = Mat6::Zero();         ///< generalized inertia in the link frame
  Mat6 joint_inertia = Mat6::Zero();   ///< the same in the link's joint frame (the RNEA's)
};

/// f(q) = M · exp([S] q) of a tree joint, expanded once so that only sin q and cos q remain:
/// for S = (ω, v) with |ω| = 1 (Rodrigues), R(q) = R₀ + cos q · R_c + sin q · R_s with
/// R₀ = R_M ωωᵀ, R_c = R_M (1 − ωωᵀ), R_s = R_M [ω]; p(q) = p_M + q a + (1 − cos q) b + (q − sin q) d
/// with a = R_M v, b = R_M (ω × v), d = R_M (ω(ω·v) − v). For ω = 0 (prismatic) R = R_M.
struct JointMotion {
  Mat3 R0, Rc, Rs;               ///< rotation terms
  Vec3 p0, a, b, d;              ///< translation terms
  bool rotates = false;          ///< ω ≠ 0
  /// Expands M exp([S] q).
  static JointMotion of(const SE3& M, const Vec6& S) {
    JointMotion j;
    const Vec3 w = S.head<3>(), v = S.tail<3>();
    j.rotates = w.squaredNorm() > 0.0;
    const Mat3 wwT = w * w.transpose();
    j.R0 = j.rotates ? Mat3(M.R * wwT) : M.R;
    j.Rc = j.rotates ? Mat3(M.R * (Mat3::Identity() - wwT)) : Mat3::Zero();
    j.Rs = M.R * skew(w);
    j.p0 = M.p;
    j.a = M.R * v;
    j.b = M.R * w.cross(v);
    j.d = M.R * (w * w.dot(v) - v);
    return j;
  }
  /// M exp([S] q).
  SE3 at(double q) const {
    if (!rotates) return SE3(R0, p0 + q * a);
    const double s = std::sin(q), c = std::cos(q);
    SE3 T;
    T.R = R0 + c * Rc + s * Rs;
    T.p = p0 + q * a + (1.0 - c) * b + (q - s) * d;
    return T;
  }
};

/// A joint not on the spanning tree; it closes one loop.
struct CutJoint {
  int link_a = 0;          ///< link on the joint's parent side
  SE3 port_a;              ///< T_a_port of the parent-side port
  int link_b = 0;          ///< link on the joint's child side
  SE3 port_b;              ///< T_b_port of the child-side port
  Vec6 S = Vec6::Zero();   ///< joint screw in the parent-side port frame (zero when fixed)
  JointMotion motion;      ///< P_a exp([S] q) expanded (JointMotion::of(port_a, S)), for the parent-side frame
  int q = -1;              ///< its coordinate, -1 when fixed
  int joint = -1;          ///< index into FlatGraph::joints
};

/// A tree joint seen from its joint frame: a frame on the link whose z axis is the joint's
/// screw axis, so that its screw is S' = Ad_{X⁻¹} S = (0, 0, w, 0, 0, v) and exp([S'] q) is a
/// turn w·q about z and a slide v·q along z. The RNEA works in these frames: a z-axis screw
/// makes the joint transform, the velocity product ad_V S' and τ = S'ᵀF a few multiplications.
struct JointFrame {
  SE3 X;                     ///< T_link,joint: the joint frame on its link (identity when fixed)
  SE3 M;                     ///< X_p⁻¹ M_k X_k: the joint frame in its parent's joint frame at q = 0
  double w = 0.0, v = 0.0;   ///< S' = (0, 0, w, 0, 0, v): turn and slide per unit of q
  Mat6 inertia = Mat6::Zero(); ///< the link's generalized inertia in the joint frame
};

/// A joint at a module's gateway port: the wrench it passes into the module is reported
/// (bearing loads between modules), as the wrench on its compiled child link, in the port frame.
struct GatewayJoint {
  std::string name;                  ///< the gateway's full port name ("wrist/housing.mount")
  std::string module;                ///< path of the module whose gateway it is
  int link = -1;                     ///< compiled link on the tree-outboard side of the joint
  SE3 port;                          ///< T_link_port of that side's port
};

/// Why a set of independent coordinates does or does not determine the motion.
enum class Actuated { Exact, Under, Redundant };

/// The compiled robot (see header comment). Never mutated by a solver.
struct Model {
  // ---- sizes
  int nlinks = 0;   ///< links in the compiled model, ground included
  int nq = 0;       ///< coordinates: movable joints, tree and cut
  int ncut = 0;     ///< cut joints (= joint loops)
  int ngear = 0;    ///< gear loops (one constraint row each)
  int nc = 0;       ///< constraint rows: 6 per joint loop, then 1 per gear loop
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
  std::vector<JointMotion> link_motion; ///< M_k exp([S_k] q) expanded for fast evaluation
  std::vector<int> link_q;              ///< coordinate of its tree joint (-1: fixed or ground)
  std::vector<int> link_joint;          ///< index into FlatGraph::joints of its tree joint (-1 ground)
  std::vector<Mat6> link_inertia;       ///< generalized inertia in the link frame at the level in force
  std::vector<double> link_mass;        ///< mass at the level in force [kg]
  std::vector<JointFrame> link_joint_frame; ///< the RNEA's working frame of each link's tree joint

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

  // ---- gears and motors (present at the low level of their module)
  std::vector<GearBody> gears;          ///< gear bodies on present links
  std::vector<GearLoop> gear_loops;     ///< one per present mesh; constraint row 6·ncut + index
  std::vector<MotorRotor> motors;       ///< motor rotors present

  // ---- frames: every link and every port, by full name ("L3", "L3.tool")
  std::vector<std::string> frame_name;
  std::vector<int> frame_link;          ///< link the frame is on
  std::vector<SE3> frame_pose;          ///< T_link_frame

  // ---- modules
  std::vector<std::string> module_path; ///< "" for the top
  std::vector<Level> module_level;      ///< level in force

  // ---- dynamics
  std::vector<SpringDamper> springs;   ///< spring-dampers present at the levels in force
  std::vector<GatewayJoint> gateway_joints; ///< tree joints through module gateways
  MatX armature;                       ///< nq × nq reflected rotor inertia (intermediate level), or empty
  std::vector<ReflectedRotor> reflected_rotors; ///< the rotors armature sums: armature = Σ I h hᵀ
  Vec3 gravity = Vec3(0.0, 0.0, -9.81); ///< gravitational acceleration in the ground frame [m/s²]

  // ---- loads and losses (engine/solve/losses.hpp); plain fields, so that a caller (sizing
  //      from a catalogue) may set them on a copy
  std::vector<Friction> q_friction;    ///< nq: bearing friction of each joint on its rate (every level)
  VecX q_efficiency;                   ///< nq: forward efficiency of the train lumped at an intermediate-level joint (1: none)
  VecX q_reverse_efficiency;           ///< nq: its reverse (back-driven) efficiency (1: none)
  std::vector<ReflectedFriction> reflected_friction; ///< rotors and shafts of intermediate-level modules, through their trains
  std::vector<PayloadBody> payloads;   ///< payloads and tools a motion may carry

  // ---- what was left out at the levels in force
  int dropped_links = 0;                ///< transmission links not present as bodies
  int dropped_joints = 0;               ///< transmission joints not present

  /// Index of a frame by full name, or -1.
  int findFrame(const std::string& name) const;
  /// Index of a coordinate by full joint name, or -1.
  int findCoordinate(const std::string& name) const;
  /// Index of a module by path, or -1.
  int findModule(const std::string& path) const;
  /// Index of a payload by name, or -1.
  int findPayload(const std::string& name) const;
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
  VecX gamma_bias;              ///< nv: q̈_v = Γ q̈_u + γ
  VecX q_work;                  ///< nq scratch
  std::vector<int> solver_links; ///< links the loop solver poses and the acceleration bias moves: each cut joint's and each
                                 ///< spring-damper's two links and their ancestors, ascending (LinkPoses::SolverLinks)
  std::vector<int> other_links;  ///< every other link but the ground, ascending

  // ---- the loop solver (engine/solve/loops.hpp). Gear rows G q = offset are linear with
  //      constant coefficients: eliminated once here, for the model's independent set, by
  //      q_v = q_v⁰ + N z with G_v N = 0. Only the joint loops' 6·ncut rows need Newton, on z.
  std::vector<int> dependent_index;   ///< nq: position of each coordinate in model.dependent, or −1
  std::vector<int> independent_index; ///< nq: position in model.independent, or −1
  MatX gear_null;               ///< nv × nz: N, orthonormal basis of the null space of G_v (constant)
  MatX gear_particular;         ///< nv × ngear: G_v⁺, the gear rows' least-norm correction (constant)
  MatX gear_gamma;              ///< nv × nu: Γ_g = −G_v⁺ G_u, the gear rows' part of Γ (constant)
  MatX reduced_jacobian;        ///< 6·ncut × nz: Φ_J,v N, the joint loops' Jacobian on z
  MatX reduced_independent;     ///< 6·ncut × nu: Φ_J,u + Φ_J,v Γ_g
  MinNormLeastSquares reduced_solver; ///< factors Φ_J,v N once per configuration (Newton step, Γ, γ)
  VecX gear_step;               ///< nv: G_v⁺ e_g
  VecX joint_error;             ///< 6·ncut: right-hand side on the joint rows
  VecX reduced_step;            ///< nz
  VecX dependent_step;          ///< nv

  // ---- dynamics (engine/solve/rnea): body quantities per link in its joint frame
  //      (model.link_joint_frame[k]), [0] the ground, for the links that are bodies of the
  //      dynamics tree (tree.bodies[·].link); a link folded into a body or a rotor has none
  DynamicsTree tree;            ///< the links folded into bodies and rotors (engine/format/dynamics_tree.hpp)
  std::vector<SE3> joint_rel;   ///< T_parent,k = M_b exp([S'_k] q_k), body k's frame in its parent body's
  std::vector<Vec6> body_twist; ///< V_k in link k's joint frame
  std::vector<Vec6> body_accel; ///< V̇_k in link k's joint frame (gravity included as base acceleration)
  std::vector<Vec6> body_wrench;///< F_k: wrench the tree joint of k transmits to k (its rotors and folded links included), in k's joint frame
  VecX tau;                     ///< nq: joint forces and torques of the spanning tree

  // ---- loads and losses (engine/solve/losses.hpp)
  int payload = -1;             ///< input of rnea: the payload carried (index into model.payloads), −1 none
  VecX constraint_force;        ///< nc: λ, the loops' constraint forces on the coordinates, Φ̃ᵀλ (gearLoopForces)
  MatX force_system;            ///< nv × nc: Φ̃_vᵀ, the gear rows weighted by each mesh's efficiency
  MinNormLeastSquares force_solver; ///< factors force_system
  VecX force_rhs;               ///< nv: τ_r,v
  std::vector<unsigned char> mesh_back_driven; ///< ngear: the last direction of power found (1: b drives a)
};

/// Compiles a flattened graph at its module levels into a Model. Throws SceneError when the
/// graph cannot be compiled (a link not reachable from the ground, a loop that does not
/// close at q_init, ...), naming the element.
Model compile(const FlatGraph& graph);


}  // namespace rs
