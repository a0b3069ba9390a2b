// Forward dynamics of a tree by the articulated-body algorithm (Featherstone 2008, §7.3), in each
// link's joint frame (Model::link_joint_frame, S' = (0, 0, w, 0, 0, v)) like the RNEA:
//   outward:  V_k = Ad_{T_pk⁻¹} V_p + S' q̇_k,   c_k = ad_{V_k} S' q̇_k,
//             I^A_k = J_k,   p^A_k = −ad*_{V_k}(J_k V_k) − F_ext,k           (bias wrench)
//   inward:   U = I^A S',  D = S'ᵀ U + a_kk,  u = τ_k − S'ᵀ p^A,
//             I^a = I^A − U Uᵀ / D,   p^a = p^A + I^a c + U u / D,
//             I^A_p += Ad_{T⁻¹}ᵀ I^a Ad_{T⁻¹},   p^A_p += Ad_{T⁻¹}ᵀ p^a
//   outward:  a' = Ad_{T⁻¹} a_p + c,   q̈_k = (u − Uᵀ a') / D,   a_k = a' + S' q̈_k,
// with a_0 = (0, −g) (gravity as an upward acceleration of the ground) and a_kk the reflected
// rotor inertia of joint k (a diagonal Model::armature). O(n) in the links, no mass matrix.
#pragma once

#include "engine/format/model.hpp"

#include <vector>

namespace rs {

/// Scratch of the articulated-body algorithm: one articulated inertia and bias per link.
struct ArticulatedBodyScratch {
  std::vector<Mat6> inertia;      ///< I^A_k, joint frame
  std::vector<Vec6> bias;         ///< p^A_k, joint frame
  std::vector<Vec6> U;            ///< I^A_k S'_k
  std::vector<Vec6> velocity_acc; ///< c_k = ad_{V_k} S'_k q̇_k
  std::vector<double> D, u;       ///< S'ᵀ I^A S' (+ a_kk), τ_k − S'ᵀ p^A_k
  /// Sized for the model's links.
  explicit ArticulatedBodyScratch(const Model& model = Model());
};

/// True when the articulated-body algorithm applies: a tree (no cut joints, no gear rows) whose
/// reflected rotor inertia, if any, is diagonal.
bool articulatedBodyApplies(const Model& model);

/// q̈ (nq) of a tree under joint forces tau (nq) and link wrenches f_ext (one per link, in the
/// link's frame; may be null); the payload data.payload names rides on its link. Needs
/// articulatedBodyApplies(model). Writes data.joint_rel, body_twist and body_accel (the links'
/// accelerations). Allocation-free once qdd is sized.
void articulatedBodyAccelerations(const Model& model, Data& data, const VecX& q, const VecX& qd, const VecX& tau,
                                  const std::vector<Vec6>* f_ext, VecX& qdd, ArticulatedBodyScratch& scratch);

}  // namespace rs
