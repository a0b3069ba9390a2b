// Forward kinematics by the product of exponentials, and frame Jacobians.
//
//   T_0k = T_0,parent(k) · M_k · exp([S_k] q_k)
//   body Jacobian of frame F on link k:  column j = Ad_{T_jF⁻¹} S_j  for each tree joint j on
//   the path ground→k (T_jF: pose of F in link j's frame), zero elsewhere;
//   space Jacobian: column j = Ad_{T_0j} S_j.
// All functions are allocation-free on a Data built for the Model.
#pragma once

#include "engine/format/model.hpp"

namespace rs {

/// Poses of every link in the ground frame for coordinates q (size nq); cut-joint
/// coordinates are ignored here. Writes data.link_pose.
void forwardKinematics(const Model& model, Data& data, const VecX& q);

/// Poses of the listed links only (ascending, each one's parent listed before it or already
/// posed at q): the rest of data.link_pose is left as it was.
void forwardKinematicsOf(const Model& model, Data& data, const VecX& q, const std::vector<int>& links);

/// Pose of a frame in the ground frame, from data.link_pose (call forwardKinematics first).
SE3 framePose(const Model& model, const Data& data, int frame);

/// Body Jacobian (6 × nq) of a frame: V_body = J q̇, twist in the frame's own axes.
/// Needs data.link_pose from forwardKinematics.
void frameJacobianBody(const Model& model, const Data& data, int frame, Mat6X& J);

/// Space Jacobian (6 × nq) of a frame's link: V_space = J q̇, twist in ground axes.
/// Needs data.link_pose from forwardKinematics.
void frameJacobianSpace(const Model& model, const Data& data, int frame, Mat6X& J);

/// Spatial twists and bias accelerations of every link for (q, q̇), with q̈ = 0:
///   V_k = V_parent + ξ_k q̇_k,   A_k = A_parent + ad_{V_k} ξ_k q̇_k,   ξ_k = Ad_{T_0k} S_k.
/// Writes data.link_pose, data.link_twist and data.link_bias.
void forwardVelocity(const Model& model, Data& data, const VecX& q, const VecX& qd);

/// The same velocity pass at the poses already in data.link_pose (forwardKinematics at q run
/// before): writes data.link_twist and data.link_bias only.
void linkVelocities(const Model& model, Data& data, const VecX& qd);

/// The velocity pass of the listed links only (ascending, closed under ancestors, posed at q).
void linkVelocitiesOf(const Model& model, Data& data, const VecX& qd, const std::vector<int>& links);

}  // namespace rs
