// Recursive Newton–Euler inverse dynamics in Lie-group form, and its closed-chain projection.
#include "engine/solve/rnea.hpp"

#include "engine/solve/loops.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>

namespace rs {

// Every body works in its joint frame (Model::link_joint_frame), where its screw is
// S' = (0, 0, w, 0, 0, v): exp([S'] q) = (Rz(w q), (0, 0, v q)), S' q̇ adds to two entries,
// ad_V S' = (w ω × ẑ, v ω × ẑ + w v_lin × ẑ) with a × ẑ = (a_y, −a_x, 0), and τ = w F_z + v f_z.
// The bodies are those of the dynamics tree (Data::tree): fixed links folded into their carriers,
// rotors folded in by their closed form (engine/format/dynamics_tree.hpp).
namespace {

/// An external wrench f on link k (k's frame) into its carrier: F_b −= f in body b's frame, and for
/// a link in a rotor also its joint torque τ_r −= S'ᵀ f (the rotor turned to q).
/// The ground (body 0) takes what is folded into it; nothing reads its wrench.
void applyLinkWrench(Data& data, const VecX& q, int k, const Vec6& f) {
  const DynamicsTree& tree = data.tree;
  const Vec6 F = dAd(tree.link_to_frame[k], f);  // in the body's or the rotor's joint frame
  const int r = tree.link_rotor[k];
  if (r < 0) {
    const int b = tree.link_body[k];
    if (b > 0) data.body_wrench[tree.bodies[b].link] -= F;
    return;
  }
  const TreeRotor& rotor = tree.rotors[r];
  data.tau[rotor.q] -= rotor.w * F[2] + rotor.v * F[5];
  SE3 T;  // T_{carrier, rotor}(q) = M exp([S'] q)
  zScrewMotion(rotor.M, rotor.w, rotor.v, q[rotor.q], T);
  if (rotor.body > 0) data.body_wrench[tree.bodies[rotor.body].link] -= dAdInv(T, F);
}

}  // namespace

void rnea(const Model& model, Data& data, const VecX& q, const VecX& qd, const VecX& qdd,
          const std::vector<Vec6>* f_ext) {
  const std::vector<TreeBody>& bodies = data.tree.bodies;
  const std::vector<TreeRotor>& rotors = data.tree.rotors;
  const int nb = static_cast<int>(bodies.size());
  // Gravity enters as an upward acceleration of the ground: V̇_0 = (0, −g).
  data.body_twist[0].setZero();
  data.body_accel[0].head<3>().setZero();
  data.body_accel[0].tail<3>() = -model.gravity;

  // Forward pass: twists and accelerations from the ground outwards.
  for (int n = 1; n < nb; ++n) {
    const TreeBody& b = bodies[n];
    const int k = b.link, p = bodies[b.parent].link;
    const int i = b.q;
    SE3& T = data.joint_rel[k];
    if (i < 0) {
      T = b.M;
      data.body_twist[k] = AdInv(T, data.body_twist[p]);
      data.body_accel[k] = AdInv(T, data.body_accel[p]);
      continue;
    }
    // T_pk = M exp([S'] q): R = R_M Rz(w q), p = p_M + v q · (R_M ẑ). Written out, not by
    // zScrewMotion: in this loop the call costs 4 % more instructions (callgrind).
    const double qi = q[i], qdi = qd[i], qddi = qdd[i];
    if (b.w != 0.0) {
      double s, c;
      sincos(b.w * qi, &s, &c);
      T.R.col(0) = c * b.M.R.col(0) + s * b.M.R.col(1);
      T.R.col(1) = c * b.M.R.col(1) - s * b.M.R.col(0);
      T.R.col(2) = b.M.R.col(2);
    } else {
      T.R = b.M.R;
    }
    T.p = b.M.p + (b.v * qi) * b.M.R.col(2);
    // V_k = Ad_{T⁻¹} V_p + S' q̇
    Vec6& V = data.body_twist[k];
    V = AdInv(T, data.body_twist[p]);
    V[2] += b.w * qdi;
    V[5] += b.v * qdi;
    // V̇_k = Ad_{T⁻¹} V̇_p + ad_{V_k} S' q̇ + S' q̈
    Vec6& A = data.body_accel[k];
    A = AdInv(T, data.body_accel[p]);
    const double wq = b.w * qdi, vq = b.v * qdi;
    A[0] += wq * V[1];
    A[1] -= wq * V[0];
    A[2] += b.w * qddi;
    A[3] += vq * V[1] + wq * V[4];
    A[4] -= vq * V[0] + wq * V[3];
    A[5] += b.v * qddi;
  }

  // Reflected rotor inertia (intermediate level): τ += A q̈.
  if (model.armature.size() > 0) {
    data.tau.noalias() = model.armature * qdd;
  } else {
    data.tau.setZero();
  }
  // Each body's own wrench, its rotors' included (the ground's is never used: only its rotors'
  // torques are taken):
  //   F_k = J V̇ + Σ_r b_r q̈_r − ad*_V (J V + Σ_r b_r q̇_r),
  //   τ_r = b_rᵀ V̇ + (S_rᵀ b_r) q̈_r − q̇_r (ad_V S_r)ᵀ b_r.
  for (int n = 0; n < nb; ++n) {
    const TreeBody& b = bodies[n];
    const int k = b.link;
    const Vec6& V = data.body_twist[k];
    const Vec6& A = data.body_accel[k];
    Vec6 spin_momentum = Vec6::Zero(), spin_accel = Vec6::Zero();
    for (int r = b.first_rotor; r < b.end_rotor; ++r) {
      const TreeRotor& rotor = rotors[r];
      const double rate = qd[rotor.q], accel = qdd[rotor.q];
      spin_momentum += rate * rotor.momentum;
      spin_accel += accel * rotor.momentum;
      data.tau[rotor.q] += rotor.momentum.dot(A) + rotor.inertia * accel - rate * ad(V, rotor.S).dot(rotor.momentum);
    }
    if (n == 0) continue;
    const Mat6& J = b.inertia;
    Vec6 momentum = spin_momentum;
    momentum.noalias() += J * V;
    // (Eigen's vectorized 6×6 product beats the structured one here)
    Vec6& F = data.body_wrench[k];
    F = spin_accel;
    F.noalias() += J * A;
    F -= dad(V, momentum);
  }
  // F_ext is given in its link's frame: in its body's frame (and on a rotor's torque) by applyLinkWrench.
  if (f_ext) {
    for (int k = 1; k < model.nlinks; ++k) {
      const Vec6& f = (*f_ext)[k];
      if ((f.array() != 0.0).any()) applyLinkWrench(data, q, k, f);
    }
  }
  // The payload carried rides on its link (a body of its own): F_k += J_p V̇_k − ad*_{V_k}(J_p V_k),
  // J_p in k's joint frame.
  if (data.payload >= 0) {
    const PayloadBody& p = model.payloads[data.payload];
    const int k = p.link;
    data.body_wrench[k].noalias() += p.joint_inertia * data.body_accel[k];
    data.body_wrench[k] -= dad(data.body_twist[k], p.joint_inertia * data.body_twist[k]);
  }
  // Backward pass: each body's wrench is carried to its parent body.
  for (int n = nb - 1; n > 0; --n) {
    const TreeBody& b = bodies[n];
    const int k = b.link;
    const Vec6& F = data.body_wrench[k];
    if (b.q >= 0) data.tau[b.q] += b.w * F[2] + b.v * F[5];  // τ = S'ᵀ F
    // F_p += Ad*_{T_pk⁻¹} F_k: the child's wrench re-expressed in the parent's frame (the
    // ground takes the reaction; nothing reads it).
    if (b.parent > 0) data.body_wrench[bodies[b.parent].link] += dAdInv(data.joint_rel[k], F);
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
