// Closed kinematic loops (DESIGN.md §4): each cut joint c between links a and b demands
//   X_a(q) = T_a · P_a · exp([S_c] q_c)  equal to  X_b(q) = T_b · P_b.
// In spatial (ground) coordinates the velocity constraint is Φ_q q̇ = 0 with
//   Φ_q = Σ_{j ∈ a-side} ξ_j e_jᵀ − Σ_{j ∈ b-side} ξ_j e_jᵀ + ξ_c e_cᵀ,   ξ = Ad_{T_0j} S_j,
// the loop's error twist is e = Ad_{X_a} log(X_a⁻¹ X_b), and the geometric Newton–Raphson
// step on the dependent coordinates q_v solves Φ_v Δq_v = e in the least-squares,
// minimum-norm sense (rank-revealing, so a planar loop's 6 rows of rank 3 are fine).
// Gear loops (engine/format/gears.hpp) add one exact linear row each after the 6·ncut joint
// rows: k·q = offset, with Jacobian row k, error offset − k·q and bias acceleration 0.
// Velocities: q̇_v = Γ q̇_u, Γ = −Φ_v⁺ Φ_u. Accelerations: q̈_v = Γ q̈_u + γ, γ = −Φ_v⁺ b with
// b = Φ̇_q q̇ the loop's bias acceleration from a forward pass with q̈ = 0. Φ, Γ and γ cover
// both kinds of rows, so at the low level motor rates drive the main joints through the gears.
// The gear rows are constant and eliminated once per Data (eliminateGearRows: q̇_v = Γ_g q̇_u + N ż),
// so Newton, Γ and γ factor only the joint rows on z, Φ_J,v N (6·ncut × nz; the HR120's low
// level: 6 × 3 instead of 23 × 20), once per configuration, into storage kept in Data: after
// Data(model) none of these functions allocates.
#pragma once

#include "engine/format/model.hpp"

#include <string>

namespace rs {

/// Outcome of a loop-closure solve.
struct LoopSolveResult {
  bool converged = false;  ///< every loop closed to tolerance
  int iterations = 0;      ///< Newton steps taken
  double residual = 0.0;   ///< largest |log(X_a⁻¹ X_b)| over joint loops and |k·q − offset| / max(1, Σ|k_n q_n|) over gear loops
};

/// Loop-closure errors (data.constraint_error: spatial twists, then offset − k·q per gear loop)
/// and the largest error norm, for coordinates q. Runs forward kinematics.
double loopResidual(const Model& model, Data& data, const VecX& q);

/// The nc × nq spatial constraint Jacobian Φ_q (data.constraint_jacobian) at the poses in
/// data.link_pose (call forwardKinematics or loopResidual first) and coordinates q.
void loopJacobian(const Model& model, Data& data, const VecX& q);

/// Which links a loop solve leaves posed at its solution.
enum class LinkPoses {
  Every,        ///< every link (data.link_pose is forward kinematics at q)
  SolverLinks,  ///< only Data::solver_links: enough for Γ, γ and the spring-dampers, not for drawing
};

/// Solves the dependent coordinates of q so that every joint loop and gear loop closes,
/// starting from q (warm start); the independent coordinates are not changed. Newton poses
/// only Data::solver_links; with loops, data.link_pose holds the links `poses` asks for at q.
LoopSolveResult solveLoops(const Model& model, Data& data, VecX& q, double tol = 1e-12, int max_iterations = 50,
                           LinkPoses poses = LinkPoses::Every);

/// Γ (data.gamma, nv × nu) at a closed configuration q: q̇_v = Γ q̇_u. Runs forward kinematics.
void loopVelocityMap(const Model& model, Data& data, const VecX& q);

/// The same at the poses already in data.link_pose for q (after solveLoops, loopResidual or
/// forwardKinematics at q): no forward kinematics. Leaves Φ_J,v N factored for the bias.
void loopVelocityMapAtPoses(const Model& model, Data& data, const VecX& q);

/// q_v += Γ δq_u: the dependent coordinates' first-order move for a step δq_u (model.independent
/// order) of the independent ones, Γ in data.gamma from the last closed configuration; a
/// predictor for solveLoops. step_v is scratch (nv, sized).
void followIndependentStep(const Model& model, const Data& data, const VecX& step_u, VecX& q, VecX& step_v);

/// Full q̇ from q̇_u at a closed q: writes the dependent rates; needs loopVelocityMap first.
void completeVelocity(const Model& model, const Data& data, VecX& qd);

/// γ (data.gamma_bias, nv) at (q, q̇) with q̇ satisfying the loops: q̈_v = Γ q̈_u + γ.
/// Needs loopVelocityMap at q first (it reuses the factorization of Φ_J,v N). Runs forwardVelocity.
void loopAccelerationBias(const Model& model, Data& data, const VecX& q, const VecX& qd);

/// The same at the poses already in data.link_pose for q (of Data::solver_links at least): runs
/// only their velocity pass (data.link_twist, data.link_bias of Data::solver_links, which the
/// spring-dampers read too). Needs loopVelocityMap(AtPoses) at q first.
void loopAccelerationBiasAtPoses(const Model& model, Data& data, const VecX& q, const VecX& qd);

/// The coupling of the main joints to the independent (actuated) coordinates at a closed q:
/// q̇_main = C q̇_u, one row per main coordinate (in coordinate order, written to `rows` when
/// given), one column per model.independent; rows of independent main joints are unit rows.
/// At the low level this is the map from motor rates to joint rates through the gear trains.
/// Runs loopVelocityMap (data.gamma).
MatX mainCoupling(const Model& model, Data& data, const VecX& q, std::vector<int>* rows = nullptr);

/// How far the loop that is furthest from closing stays open, at the poses in data.link_pose.
struct LoopGap {
  int loop = -1;          ///< a joint loop (0 … ncut − 1) or a gear loop (ncut + g); −1: none open
  double angle = 0.0;     ///< joint loop: |ω| of log(X_a⁻¹ X_b) [rad]; gear loop: |offset − k·q| [rad of gear a]
  double distance = 0.0;  ///< joint loop: |v| of log(X_a⁻¹ X_b) [m]
};

/// The loop furthest from closing at q (data.link_pose at q: after loopResidual or solveLoops).
LoopGap largestLoopGap(const Model& model, const Data& data, const VecX& q);

/// "the loop closed by joint 'J' (between links A and B)" or "gear mesh 'M'", and how far it
/// stays open: for error messages.
std::string describeLoopGap(const Model& model, const LoopGap& gap);

/// Numerical rank of a matrix by SVD: singular values above rel_tol · max(1, σ_max).
int numericalRank(const MatX& A, double rel_tol = 1e-9);

}  // namespace rs
