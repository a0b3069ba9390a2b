// Closed kinematic loops (DESIGN.md §4): each cut joint c between links a and b demands
//   X_a(q) = T_a · P_a · exp([S_c] q_c)  equal to  X_b(q) = T_b · P_b.
// In spatial (ground) coordinates the velocity constraint is Φ_q q̇ = 0 with
//   Φ_q = Σ_{j ∈ a-side} ξ_j e_jᵀ − Σ_{j ∈ b-side} ξ_j e_jᵀ + ξ_c e_cᵀ,   ξ = Ad_{T_0j} S_j,
// the loop's error twist is e = Ad_{X_a} log(X_a⁻¹ X_b), and the geometric Newton–Raphson
// step on the dependent coordinates q_v solves Φ_v Δq_v = e in the least-squares,
// minimum-norm sense (rank-revealing, so a planar loop's 6 rows of rank 3 are fine).
// Velocities: q̇_v = Γ q̇_u, Γ = −Φ_v⁺ Φ_u. Accelerations: q̈_v = Γ q̈_u + γ, γ = −Φ_v⁺ b with
// b = Φ̇_q q̇ the loop's bias acceleration from a forward pass with q̈ = 0.
#pragma once

#include "engine/format/model.hpp"

namespace rs {

/// Outcome of a loop-closure solve.
struct LoopSolveResult {
  bool converged = false;  ///< every loop closed to tolerance
  int iterations = 0;      ///< Newton steps taken
  double residual = 0.0;   ///< largest |log(X_a⁻¹ X_b)| over the loops (m and rad mixed)
};

/// Loop-closure errors as spatial twists (data.constraint_error) and the largest body-error
/// norm, for coordinates q. Runs forward kinematics.
double loopResidual(const Model& model, Data& data, const VecX& q);

/// The nc × nq spatial constraint Jacobian Φ_q (data.constraint_jacobian) at the poses in
/// data.link_pose (call forwardKinematics or loopResidual first) and coordinates q.
void loopJacobian(const Model& model, Data& data, const VecX& q);

/// Solves the dependent coordinates of q so that every loop closes, starting from q (warm
/// start); the independent coordinates are not changed.
LoopSolveResult solveLoops(const Model& model, Data& data, VecX& q, double tol = 1e-12, int max_iterations = 50);

/// Γ (data.gamma, nv × nu) at a closed configuration q: q̇_v = Γ q̇_u.
void loopVelocityMap(const Model& model, Data& data, const VecX& q);

/// Full q̇ from q̇_u at a closed q: writes the dependent rates; needs loopVelocityMap first.
void completeVelocity(const Model& model, const Data& data, VecX& qd);

/// γ (data.gamma_bias, nv) at (q, q̇) with q̇ satisfying the loops: q̈_v = Γ q̈_u + γ.
/// Needs loopVelocityMap at q first (it reuses Φ_v⁺ from data.dependent_pinv).
void loopAccelerationBias(const Model& model, Data& data, const VecX& q, const VecX& qd);

/// Numerical rank of a matrix by SVD: singular values above rel_tol · max(1, σ_max).
int numericalRank(const MatX& A, double rel_tol = 1e-9);

}  // namespace rs
