// Forward dynamics of a tree by the articulated-body algorithm (Featherstone 2008, §7.3), every
// spatial quantity in the ground frame (Featherstone's "base coordinates"; Pinocchio's WORLD
// convention): the articulated inertias then add into their parents without a congruence, and a
// link's twist and acceleration are its parent's plus its joint's. X_k = T_0k is link k's joint
// frame (Model::link_joint_frame) in the ground frame and S_k = Ad_{X_k} S', S' = (0, 0, w, 0, 0, v):
//   outward:  X_k = X_p M' exp([S'] q_k),   V_k = V_p + S_k q̇_k,   c_k = ad_{V_k} S_k q̇_k,
//             I^A_k = J⁰_k = Ad_{X_k⁻¹}ᵀ J_k Ad_{X_k⁻¹},   p^A_k = −ad*_{V_k}(J⁰_k V_k) − F_ext,k
//   inward:   U = I^A S,  D = Sᵀ U + a_kk,  u = τ_k − Sᵀ p^A,
//             I^A_p += I^A − U Uᵀ / D,   p^A_p += p^A + I^a c + U u / D
//   outward:  a' = a_p + c,   q̈_k = (u − Uᵀ a') / D,   a_k = a' + S q̈_k,
// with a_0 = (0, −g) (gravity as an upward acceleration of the ground) and a_kk the reflected
// rotor inertia of joint k (a diagonal Model::armature). O(n) in the links, no mass matrix.
#pragma once

#include "engine/format/model.hpp"

#include <vector>

namespace rs {

/// Scratch of the articulated-body algorithm: each link's rigid body and its state, ground frame.
struct ArticulatedBodyScratch {
  /// One link's body (model constants) and the algorithm's quantities for it (ground frame).
  struct Link {
    Mat6 inertia = Mat6::Zero();  ///< I^A_k
    Vec6 bias = Vec6::Zero();     ///< p^A_k
    Vec6 S = Vec6::Zero();        ///< S_k = Ad_{X_k} S', the joint's screw
    Vec6 twist = Vec6::Zero();    ///< V_k
    Vec6 c = Vec6::Zero();        ///< c_k = ad_{V_k} S_k q̇_k
    Vec6 U = Vec6::Zero();        ///< I^A_k S_k
    Vec6 accel = Vec6::Zero();    ///< a_k = V̇_k (gravity included as the ground's acceleration)
    SE3 pose;                     ///< X_k = T_0k of the joint frame
    double D_inv = 0.0, u = 0.0;  ///< 1 / D = 1 / (Sᵀ I^A S + a_kk), τ_k − Sᵀ p^A_k
    Mat3 inertia_com = Mat3::Zero();  ///< the link's rotational inertia about its centre of mass, joint-frame axes
    Vec3 com = Vec3::Zero();      ///< its centre of mass in the joint frame
    double mass = 0.0;            ///< its mass
  };
  std::vector<Link> link;  ///< one per link, the ground's first
  /// Sized for the model's links, their bodies read from Model::link_joint_frame.
  explicit ArticulatedBodyScratch(const Model& model = Model());
};

/// Mass m, centre of mass r and rotational inertia I_c about r of a rigid body's generalized
/// inertia J = [I_c + m[r][r]ᵀ, m[r]; m[r]ᵀ, m 1] (the upper-right block is [h], h = m r).
void rigidBodyOf(const Mat6& J, double& m, Vec3& r, Mat3& I_c);

/// True when the articulated-body algorithm applies: a tree (no cut joints, no gear rows) whose
/// reflected rotor inertia, if any, is diagonal.
bool articulatedBodyApplies(const Model& model);

/// q̈ (nq) of a tree under joint forces tau (nq) and link wrenches f_ext (one per link, in the
/// link's frame; may be null); the payload data.payload names rides on its link. Needs
/// articulatedBodyApplies(model) and scratch built for the model. Writes nothing in data (the
/// links' poses, twists and accelerations stay in scratch, ground frame). Allocation-free once
/// qdd is sized.
void articulatedBodyAccelerations(const Model& model, const Data& data, const VecX& q, const VecX& qd, const VecX& tau,
                                  const std::vector<Vec6>* f_ext, VecX& qdd, ArticulatedBodyScratch& scratch);

}  // namespace rs
