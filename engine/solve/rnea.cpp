// Recursive Newton–Euler inverse dynamics in Lie-group form, and its closed-chain projection.
#include "engine/solve/rnea.hpp"

#include "engine/solve/loops.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

namespace rs {

void rnea(const Model& model, Data& data, const VecX& q, const VecX& qd, const VecX& qdd,
          const std::vector<Vec6>* f_ext) {
  // Gravity enters as an upward acceleration of the ground: V̇_0 = (0, −g).
  data.body_twist[0].setZero();
  data.body_accel[0].head<3>().setZero();
  data.body_accel[0].tail<3>() = -model.gravity;

  // Forward pass: twists and accelerations from the ground outwards.
  for (int k = 1; k < model.nlinks; ++k) {
    const int p = model.link_parent[k];
    const int i = model.link_q[k];
    const Vec6& S = model.link_S[k];
    if (i < 0) {
      data.link_rel[k] = model.link_M[k];
      data.body_twist[k] = AdInv(data.link_rel[k], data.body_twist[p]);
      data.body_accel[k] = AdInv(data.link_rel[k], data.body_accel[p]);
      continue;
    }
    data.link_rel[k] = model.link_motion[k].at(q[i]);
    // V_k = Ad_{T⁻¹} V_p + S q̇;  V̇_k = Ad_{T⁻¹} V̇_p + ad_{V_k} S q̇ + S q̈
    data.body_twist[k] = AdInv(data.link_rel[k], data.body_twist[p]) + S * qd[i];
    data.body_accel[k] = AdInv(data.link_rel[k], data.body_accel[p]) + ad(data.body_twist[k], S) * qd[i] + S * qdd[i];
  }

  // Backward pass: wrenches from the tips inwards; each child's wrench is carried to its parent.
  // The ground's own wrench is never used: start at link 1.
  data.body_wrench[0].setZero();
  for (int k = 1; k < model.nlinks; ++k) {
    const Mat6& J = model.link_inertia[k];
    const Vec6 momentum = J * data.body_twist[k];
    // F_k = J V̇ − ad*_V (J V) − F_ext  (Eigen's vectorized 6×6 product beats the structured one here)
    data.body_wrench[k].noalias() = J * data.body_accel[k];
    data.body_wrench[k] -= dad(data.body_twist[k], momentum);
    if (f_ext) data.body_wrench[k] -= (*f_ext)[k];
  }
  // Reflected rotor inertia (intermediate level): τ += A q̈.
  if (model.armature.size() > 0) {
    data.tau.noalias() = model.armature * qdd;
  } else {
    data.tau.setZero();
  }
  for (int k = model.nlinks - 1; k > 0; --k) {
    const int i = model.link_q[k];
    if (i >= 0) data.tau[i] += model.link_S[k].dot(data.body_wrench[k]);
    // F_p += Ad*_{T_pk⁻¹} F_k: the child's wrench re-expressed in the parent's frame (the
    // ground takes the reaction; nothing reads it).
    const int p = model.link_parent[k];
    if (p > 0) data.body_wrench[p] += dAdInv(data.link_rel[k], data.body_wrench[k]);
  }
}

void closedChainInverseDynamics(const Model& model, Data& data, const VecX& q, const VecX& qd, const VecX& qdd,
                                VecX& tau_u, const std::vector<Vec6>* f_ext) {
  rnea(model, data, q, qd, qdd, f_ext);
  projectTreeForces(model, data, tau_u);
}

void projectTreeForces(const Model& model, const Data& data, VecX& tau_u) {
  const int nu = static_cast<int>(model.independent.size());
  tau_u.resize(nu);
  if (model.actuated == Actuated::Redundant) {
    // More actuators than degrees of freedom: the admissible motions are δq = N α (N spans the
    // null space of Φ_q), so virtual work asks N_uᵀ τ_u = Nᵀ τ_r, and the minimum-norm
    // actuator forces are τ_u = (N_uᵀ)⁺ Nᵀ τ_r. Needs data.constraint_jacobian at q.
    Eigen::JacobiSVD<MatX> svd(data.constraint_jacobian, Eigen::ComputeFullV);
    const int rank = numericalRank(data.constraint_jacobian);
    const MatX N = svd.matrixV().rightCols(model.nq - rank);
    MatX Nu(nu, N.cols());
    for (int c = 0; c < nu; ++c) Nu.row(c) = N.row(model.independent[c]);
    tau_u = Nu.transpose().completeOrthogonalDecomposition().solve(N.transpose() * data.tau);
    return;
  }
  // d'Alembert: the virtual work of the tree's torques over δq = [δq_u; Γ δq_u] is that of τ_u.
  for (int c = 0; c < nu; ++c) {
    double t = data.tau[model.independent[c]];
    for (size_t r = 0; r < model.dependent.size(); ++r) t += data.gamma(r, c) * data.tau[model.dependent[r]];
    tau_u[c] = t;
  }
}

}  // namespace rs
