// Inverse dynamics by the recursive Newton–Euler algorithm in Lie-group form
// (Park, Bobrow & Ploen 1995; the paper's eqs. 8–12), on the spanning tree of a Model.
//
// Forward pass, for each link k with parent p (T_pk = M_k exp([S_k] q_k)):
//   V_k = Ad_{T_pk⁻¹} V_p + S_k q̇_k
//   V̇_k = Ad_{T_pk⁻¹} V̇_p + ad_{V_k} S_k q̇_k + S_k q̈_k,     V̇_0 = (0, −g)  (gravity)
// Backward pass, children before parents:
//   F_k = J_k V̇_k − ad*_{V_k}(J_k V_k) − F_ext,k + Σ_{c child of k} Ad*_{T_kc⁻¹} F_c
//   τ_k = S_kᵀ F_k
// Both passes run in each link's joint frame (Model::link_joint_frame: z along the joint's
// screw axis), where S_k = (0, 0, w, 0, 0, v) and every product with it is a few scalars.
// They walk the bodies of the dynamics tree (Data::tree, engine/format/dynamics_tree.hpp): fixed
// links are folded into their carriers, and a rotor (a gear, shaft or motor rotor whose inertia
// does not change as it turns) adds its wrench and torque in closed form in its carrier's frame,
// gyroscopic terms included. The HR120's low level walks 10 bodies and 17 rotors, not 40 links.
// Closed chains (DESIGN.md §4): the tree's τ_r projected by d'Alembert,
//   τ_u = τ_ru + Γᵀ τ_rv.
#pragma once

#include "engine/format/model.hpp"

#include <vector>

namespace rs {

/// Tree inverse dynamics: writes data.tau (size nq; zero for cut joints) for the motion
/// (q, q̇, q̈) of every coordinate, with gravity model.gravity. f_ext, when given, holds one
/// wrench per link (nlinks) acting on the link, in the link's frame. The payload data.payload
/// names (−1: none) adds its inertia to its link's. Writes data.body_wrench and data.joint_rel
/// for the tree's bodies only. Allocation-free.
void rnea(const Model& model, Data& data, const VecX& q, const VecX& qd, const VecX& qdd,
          const std::vector<Vec6>* f_ext = nullptr);

/// τ_u = τ_ru + Γᵀ τ_rv from the tree forces in data.tau (size nq) and data.gamma; writes
/// tau_u (size nu). The projection step of closedChainInverseDynamics. With more actuators
/// than degrees of freedom (Actuated::Redundant) the minimum-norm τ_u = (N_uᵀ)⁺ Nᵀ τ_r, N the
/// null space of Φ_q (needs data.constraint_jacobian at q, as loopVelocityMap leaves it).
void projectTreeForces(const Model& model, const Data& data, VecX& tau_u);

/// The exact-actuation projection τ_u = τ_r,u + Γᵀ τ_r,v of tree forces tau (nq) through Γ
/// (nv × nu, for model's independent and dependent sets), into tau_u (sized nu).
void projectThroughGamma(const Model& model, const MatX& gamma, const VecX& tau, VecX& tau_u);

/// Generalized forces on the independent coordinates of a closed chain,
/// τ_u = τ_ru + Γᵀ τ_rv, for a motion that satisfies the loops (q̇, q̈ complete, e.g. from
/// loopVelocityMap, completeVelocity and γ). Writes tau_u (size nu). Needs data.gamma at q.
void closedChainInverseDynamics(const Model& model, Data& data, const VecX& q, const VecX& qd, const VecX& qdd,
                                VecX& tau_u, const std::vector<Vec6>* f_ext = nullptr);

}  // namespace rs
