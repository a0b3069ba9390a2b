// Recursive Newton–Euler inverse dynamics in Lie-group form, and its closed-chain projection.
#include "engine/solve/rnea.hpp"

#include "engine/solve/loops.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>

namespace rs {

// Every link works in its joint frame (Model::link_joint_frame), where its screw is
// S' = (0, 0, w, 0, 0, v): exp([S'] q) = (Rz(w q), (0, 0, v q)), S' q̇ adds to two entries,
// ad_V S' = (w ω × ẑ, v ω × ẑ + w v_lin × ẑ) with a × ẑ = (a_y, −a_x, 0), and τ = w F_z + v f_z.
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
    const JointFrame& f = model.link_joint_frame[k];
    SE3& T = data.joint_rel[k];
    if (i < 0) {
      T = f.M;
      data.body_twist[k] = AdInv(T, data.body_twist[p]);
      data.body_accel[k] = AdInv(T, data.body_accel[p]);
      continue;
    }
    // T_pk = M' exp([S'] q): R = R_M Rz(w q), p = p_M + v q · (R_M ẑ)
    const double qi = q[i], qdi = qd[i], qddi = qdd[i];
    if (f.w != 0.0) {
      double s, c;
      sincos(f.w * qi, &s, &c);
      T.R.col(0) = c * f.M.R.col(0) + s * f.M.R.col(1);
      T.R.col(1) = c * f.M.R.col(1) - s * f.M.R.col(0);
      T.R.col(2) = f.M.R.col(2);
    } else {
      T.R = f.M.R;
    }
    T.p = f.M.p + (f.v * qi) * f.M.R.col(2);
    // V_k = Ad_{T⁻¹} V_p + S' q̇
    Vec6& V = data.body_twist[k];
    V = AdInv(T, data.body_twist[p]);
    V[2] += f.w * qdi;
    V[5] += f.v * qdi;
    // V̇_k = Ad_{T⁻¹} V̇_p + ad_{V_k} S' q̇ + S' q̈
    Vec6& A = data.body_accel[k];
    A = AdInv(T, data.body_accel[p]);
    const double wq = f.w * qdi, vq = f.v * qdi;
    A[0] += wq * V[1];
    A[1] -= wq * V[0];
    A[2] += f.w * qddi;
    A[3] += vq * V[1] + wq * V[4];
    A[4] -= vq * V[0] + wq * V[3];
    A[5] += f.v * qddi;
  }

  // Backward pass: wrenches from the tips inwards; each child's wrench is carried to its parent.
  // The ground's own wrench is never used: start at link 1.
  data.body_wrench[0].setZero();
  for (int k = 1; k < model.nlinks; ++k) {
    const JointFrame& f = model.link_joint_frame[k];
    const Mat6& J = f.inertia;
    const Vec6 momentum = J * data.body_twist[k];
    // F_k = J V̇ − ad*_V (J V) − F_ext  (Eigen's vectorized 6×6 product beats the structured one here)
    data.body_wrench[k].noalias() = J * data.body_accel[k];
    data.body_wrench[k] -= dad(data.body_twist[k], momentum);
    // F_ext is given in the link's frame: in the joint frame it is Ad_Xᵀ F_ext.
    if (f_ext && ((*f_ext)[k].array() != 0.0).any()) data.body_wrench[k] -= dAd(f.X, (*f_ext)[k]);
  }
  // The payload carried rides on its link: F_k += J_p V̇_k − ad*_{V_k}(J_p V_k), J_p in k's joint frame.
  if (data.payload >= 0) {
    const PayloadBody& p = model.payloads[data.payload];
    const int k = p.link;
    data.body_wrench[k].noalias() += p.joint_inertia * data.body_accel[k];
    data.body_wrench[k] -= dad(data.body_twist[k], p.joint_inertia * data.body_twist[k]);
  }
  // Reflected rotor inertia (intermediate level): τ += A q̈.
  if (model.armature.size() > 0) {
    data.tau.noalias() = model.armature * qdd;
  } else {
    data.tau.setZero();
  }
  for (int k = model.nlinks - 1; k > 0; --k) {
    const int i = model.link_q[k];
    const JointFrame& f = model.link_joint_frame[k];
    const Vec6& F = data.body_wrench[k];
    if (i >= 0) data.tau[i] += f.w * F[2] + f.v * F[5];  // τ = S'ᵀ F
    // F_p += Ad*_{T_pk⁻¹} F_k: the child's wrench re-expressed in the parent's frame (the
    // ground takes the reaction; nothing reads it).
    const int p = model.link_parent[k];
    if (p > 0) data.body_wrench[p] += dAdInv(data.joint_rel[k], F);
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
  projectThroughGamma(model, data.gamma, data.tau, tau_u);
}

void projectThroughGamma(const Model& model, const MatX& gamma, const VecX& tau, VecX& tau_u) {
  // d'Alembert: the virtual work of the tree's torques over δq = [δq_u; Γ δq_u] is that of τ_u.
  for (size_t c = 0; c < model.independent.size(); ++c) {
    double t = tau[model.independent[c]];
    for (size_t r = 0; r < model.dependent.size(); ++r) t += gamma(r, c) * tau[model.dependent[r]];
    tau_u[c] = t;
  }
}

}  // namespace rs
