// Forward dynamics: the accelerations a set of actuator forces gives, at every level.
//
// Tree: the joint-space equation of motion M(q) q̈ + h(q, q̇) = τ + Q, with M by the composite
// rigid body algorithm (Featherstone 2008, §6.2) in the ground frame, where inertias add
// without a transform (every one about the ground origin, by its mass, first moment and
// rotational inertia) and a wrench needs no carrying to another joint:
//   I_k^c = J_k + Σ_{c child of k} I_c^c,   M_jk = S_jᵀ I_k^c S_k, j = k and every joint inboard,
// plus the reflected rotor inertia (Model::armature), and h = RNEA(q, q̇, 0) (gravity, Coriolis,
// the payload carried). Q: the spring-dampers' and the friction's generalized forces.
// Closed chains and gear rows (DESIGN.md §4): the coordinates u (Model::independent) determine
// the motion, q̇ = Γ̃ q̇_u and q̈ = Γ̃ q̈_u + γ̃ (Γ̃ = [1; Γ], γ̃ = [0; γ] in u, v order), and
// d'Alembert's principle removes the constraint forces:
//   M_r q̈_u = τ_u − h_r,   M_r = Γ̃ᵀ M Γ̃,   h_r = Γ̃ᵀ (h − Q + M γ̃),
// solved by Cholesky (M_r is symmetric positive definite when the model's bodies have mass).
// A tree in its own coordinates goes by the articulated-body algorithm instead
// (engine/solve/articulated_body.hpp: O(n), chosen by benchmark, forward_dynamics_bench.cpp).
// It is the inverse of closedChainInverseDynamics: τ_u = Γ̃ᵀ (M q̈ + h − Q). The transmissions'
// efficiencies (the meshes', a lumped train's) are not part of it: friction is.
#pragma once

#include "engine/format/model.hpp"
#include "engine/solve/articulated_body.hpp"

#include <Eigen/Cholesky>

#include <vector>

namespace rs {

/// Scratch of the composite-rigid-body algorithm, one entry per body of the dynamics tree
/// (Data::tree), in the ground frame.
struct CompositeScratch {
  /// One body: its own inertia (model constants) and the algorithm's quantities for it.
  struct Body {
    SE3 pose;                          ///< X_k = T_0k of the joint frame
    Vec6 S = Vec6::Zero();             ///< the joint's screw Ad_{X_k} S'
    double mass = 0.0;                 ///< composite: the mass of k and everything outboard of it
    Vec3 moment = Vec3::Zero();        ///< composite: its first moment about the ground origin, Σ m c
    Mat3 inertia = Mat3::Zero();       ///< composite: its rotational inertia about the ground origin
    double body_mass = 0.0;            ///< the body's own mass (folded links and rotors included)
    Vec3 body_com = Vec3::Zero();      ///< its centre of mass in the joint frame
    Mat3 body_inertia = Mat3::Zero();  ///< its rotational inertia about that centre, joint-frame axes
  };
  std::vector<Body> body;  ///< one per body of the tree, the ground's first
  /// Sized for the tree's bodies, their inertias read from it.
  explicit CompositeScratch(const DynamicsTree& tree = DynamicsTree());
};

/// The joint-space mass matrix M(q) (nq × nq) of the spanning tree, reflected rotor inertia
/// included, by the composite rigid body algorithm; zero rows and columns for cut joints. The
/// payload data.payload names rides on its link. Writes data.joint_rel; allocation-free once M
/// is sized and `composite` built for the model.
void massMatrix(const Model& model, Data& data, const VecX& q, MatX& M, CompositeScratch& composite);

/// The same with its own scratch (allocates).
void massMatrix(const Model& model, Data& data, const VecX& q, MatX& M);

/// The model with an independent set that determines its motion: the model itself when its
/// actuated coordinates do (Actuated::Exact); otherwise its actuated coordinates and, for the
/// degrees of freedom they leave free, the first coordinates in order that keep the dependent
/// ones determined (rank of Φ_v at q_init). Throws std::runtime_error when the constraints leave
/// fewer degrees of freedom than actuators (Actuated::Redundant).
Model withDeterminingCoordinates(const Model& model);

/// Forward dynamics of one model, every buffer allocated by the constructor: accelerations()
/// allocates nothing. The model's independent set must determine its motion (Actuated::Exact;
/// see withDeterminingCoordinates).
class ForwardDynamics {
 public:
  /// Keeps a reference to `model`, which must outlive it. Throws std::runtime_error when the
  /// model's independent coordinates do not determine its motion.
  explicit ForwardDynamics(const Model& model);

  /// Closes the loops at q for the independent coordinates it has (the dependent ones solved
  /// from a warm start: q's, moved by Γ δq_u when q_u is a short step from the last call's) and
  /// completes q̇ from its independent rates. Returns the loop residual;
  /// throws std::runtime_error naming the residual when the loops do not close.
  double closeLoops(VecX& q, VecX& qd);

  /// q̈ (nq, every coordinate) for (q, q̇) that satisfy the loops (right after closeLoops, at
  /// the q it closed: its Γ is reused), actuator forces tau_u
  /// (model.independent order) and further generalized forces q_extra (nq, may be null) acting
  /// beside the springs, dampers and friction of the model. A tree in its own coordinates with
  /// at most a diagonal armature goes by the articulated-body algorithm (no mass matrix formed:
  /// massMatrix() and the reduced ones form it on demand); anything else by the reduced system.
  void accelerations(const VecX& q, const VecX& qd, const VecX& tau_u, const VecX* q_extra, VecX& qdd);

  /// M (nq × nq) at the last accelerations() call.
  const MatX& massMatrix();
  /// M_r = Γ̃ᵀ M Γ̃ (nu × nu) at the last accelerations() call.
  const MatX& reducedMassMatrix();
  /// h_r = Γ̃ᵀ (h − Q + M γ̃) (nu) at the last accelerations() call: τ_u = M_r q̈_u + h_r.
  const VecX& reducedBias();

  /// Kinetic energy ½ q̇ᵀ M q̇ at the last accelerations() call [J].
  double kineticEnergy(const VecX& qd);

  /// True when accelerations() runs the articulated-body algorithm.
  bool articulatedBody() const { return articulated_; }

  const Model& model;   ///< the model, its independent set the state's coordinates
  Data data;            ///< solver scratch for model
  MatX gamma_full;      ///< nq × nu: Γ̃, q̇ = Γ̃ q̇_u
  VecX gamma_bias_full; ///< nq: γ̃, q̈ = Γ̃ q̈_u + γ̃
  VecX q_force;         ///< nq: the springs', dampers' and friction's generalized forces Q at the last call
  int payload = -1;     ///< payload carried (index into model.payloads), −1 none

 private:
  /// M, M_r and h_r at the last call's (q, q̇), when the articulated-body algorithm skipped them.
  void formMatrices();

  MatX M_, M_r_;
  VecX h_r_;
  std::vector<Vec6> f_ext_;
  bool identity_ = false;  // a tree with q_u = q in order: Γ̃ = 1
  bool articulated_ = false;  // identity_ and at most a diagonal armature: ABA
  bool link_wrenches_ = false;  // a spring-damper between points: f_ext_ carries link wrenches
  bool has_springs_ = false;    // the model has spring-dampers
  bool has_friction_ = false;   // the model has joint, rotor or reflected friction
  bool q_force_zero_ = true;    // q_force is zero (the last call had no generalized forces)
  bool matrices_current_ = true;  // M_, M_r_, h_r_ are at the last call
  bool gamma_current_ = false;  // closeLoops left Γ at the q the next accelerations() gets
  bool has_last_u_ = false;     // last_u_ holds the independent coordinates closeLoops last closed
  VecX last_u_, step_u_, step_v_;  // those coordinates; the predictor's δq_u and Γ δq_u
  CompositeScratch composite_;
  std::vector<std::vector<int>> gamma_rows_;  // per column a of Γ̃: the coordinates where it may be nonzero
  ArticulatedBodyScratch aba_;
  MatX mg_;
  VecX zero_, h_, work_, qdd_u_, rhs_, last_q_, last_qd_, tau_full_;  // h_: the RNEA at q̈ = γ̃, h + M γ̃
  Eigen::LLT<MatX> llt_;
};

}  // namespace rs
