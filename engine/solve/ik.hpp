// Inverse kinematics of a frame to a target pose by the geometric Newton–Raphson step
// (the paper's eq. 7, DESIGN.md §2):
//   e = log(T(q)⁻¹ T_target)            body error twist
//   Δq_u = J_uᵀ (J_u J_uᵀ + λ² 1)⁻¹ e     damped least squares on the independent coordinates
//   q_u ← clamp(q_u + Δq_u)              joint limits respected
// with λ² = μ |e|² (Yamashita–Fukushima), so damping vanishes at the solution and the
// convergence stays quadratic there while steps stay bounded near singularities. With loops,
// J_u = J_u + J_v Γ and the dependent coordinates are re-closed after every step.
// Position only (a chain of fewer than 6 degrees of freedom, whose orientation follows from
// its position): the translational rows alone,
//   e_p = R(q)ᵀ (p_target − p(q)),  J_p = the body Jacobian's linear rows,
//   Δq_u = J_pᵀ (J_p J_pᵀ + λ² 1)⁻¹ e_p,  λ² = μ |e_p|²,
// and the orientation is left free (error_rotation reported, not required).
#pragma once

#include "engine/format/model.hpp"

#include <cstdint>
#include <vector>

namespace rs {

/// Settings of an IK solve.
struct IkOptions {
  int max_iterations = 40;          ///< Newton steps per attempt
  int restarts = 0;                 ///< extra attempts from random configurations within limits
  double tolerance_position = 1e-10;///< m
  double tolerance_rotation = 1e-10;///< rad
  double damping = 1e-2;            ///< μ in λ² = μ |e|²
  double max_step = 1.0;            ///< largest change of one coordinate per step [rad or m]
  std::uint64_t seed = 1;           ///< random restarts are repeatable for a given seed
  bool record_history = false;      ///< keep |e| after every step
  bool position_only = false;       ///< reach the target's position; leave the orientation free
};

/// Outcome of an IK solve.
struct IkResult {
  bool converged = false;           ///< within both tolerances (position only: the position one) and within joint limits
  int iterations = 0;               ///< Newton steps taken, all attempts together
  int attempts = 0;                 ///< 1 + restarts used
  double error_position = 0.0;      ///< |p − p_target| [m]
  double error_rotation = 0.0;      ///< angle of R⁻¹ R_target [rad]
  std::vector<double> history;      ///< |e| per step of the last attempt (when asked)
};

/// Moves q (in: seed, out: result) so that frame reaches target. Only the independent
/// coordinates are free; dependent ones follow the loops. Allocation-free unless record_history
/// or loops are present.
IkResult solveIk(const Model& model, Data& data, int frame, const SE3& target, VecX& q, const IkOptions& options = {});

/// Degrees of freedom of the chain to a frame: the largest rank of its 6 × nu Jacobian in the
/// independent coordinates (J_u + J_v Γ with loops) over q_init and `samples` random
/// configurations within limits (a singular pose can lower the rank, a generic one does not).
int chainDegreesOfFreedom(const Model& model, Data& data, int frame, int samples = 8);

/// A uniformly random configuration within the limits (±π for an unlimited revolute,
/// ±1 m for an unlimited prismatic); state advances a splitmix64 generator.
void randomConfiguration(const Model& model, std::uint64_t& state, VecX& q);

}  // namespace rs
