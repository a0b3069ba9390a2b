// Forward kinematics (product of exponentials), frame Jacobians and the velocity pass.
#include "engine/solve/kinematics.hpp"

namespace rs {

namespace {

/// T_0k = T_0,parent · M_k · exp([S_k] q_k), the parent already posed.
inline void poseLink(const Model& model, Data& data, const VecX& q, int k) {
  const int i = model.link_q[k];
  const SE3& parent = data.link_pose[model.link_parent[k]];
  data.link_pose[k] = i < 0 ? parent * model.link_M[k] : parent * model.link_motion[k].at(q[i]);
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const VecX& q) {
  data.link_pose[0] = SE3();
  for (int k = 1; k < model.nlinks; ++k) poseLink(model, data, q, k);
}

void forwardKinematicsOf(const Model& model, Data& data, const VecX& q, const std::vector<int>& links) {
  data.link_pose[0] = SE3();
  for (int k : links) poseLink(model, data, q, k);
}

SE3 framePose(const Model& model, const Data& data, int frame) {
  return data.link_pose[model.frame_link[frame]] * model.frame_pose[frame];
}

void frameJacobianBody(const Model& model, const Data& data, int frame, Mat6X& J) {
  J.setZero(6, model.nq);
  const SE3 T_0F = framePose(model, data, frame);
  // Column j = Ad_{T_jF⁻¹} S_j with T_jF = T_0j⁻¹ T_0F: the joint screw seen from F.
  for (int k = model.frame_link[frame]; k > 0; k = model.link_parent[k]) {
    const int i = model.link_q[k];
    if (i < 0) continue;
    J.col(i) = AdInv(data.link_pose[k].inverseTimes(T_0F), model.link_S[k]);
  }
}

void frameJacobianSpace(const Model& model, const Data& data, int frame, Mat6X& J) {
  J.setZero(6, model.nq);
  // Column j = ξ_j = Ad_{T_0j} S_j: the joint screw in ground coordinates.
  for (int k = model.frame_link[frame]; k > 0; k = model.link_parent[k]) {
    const int i = model.link_q[k];
    if (i < 0) continue;
    J.col(i) = Ad(data.link_pose[k], model.link_S[k]);
  }
}

void forwardVelocity(const Model& model, Data& data, const VecX& q, const VecX& qd) {
  forwardKinematics(model, data, q);
  linkVelocities(model, data, qd);
}

namespace {

/// V_k and A_k of link k from its parent's (see linkVelocities).
inline void linkVelocity(const Model& model, Data& data, const VecX& qd, int k) {
  const int p = model.link_parent[k];
  const int i = model.link_q[k];
  if (i < 0) {
    data.link_twist[k] = data.link_twist[p];
    data.link_bias[k] = data.link_bias[p];
    return;
  }
  // ξ_k = Ad_{T_0k} S_k; V_k = V_p + ξ_k q̇_k; A_k = A_p + ad_{V_p} ξ_k q̇_k (spatial: dξ/dt = ad_V ξ).
  const Vec6 xi = Ad(data.link_pose[k], model.link_S[k]);
  data.link_twist[k] = data.link_twist[p] + xi * qd[i];
  data.link_bias[k] = data.link_bias[p] + ad(data.link_twist[p], xi) * qd[i];
}

}  // namespace

void linkVelocitiesOf(const Model& model, Data& data, const VecX& qd, const std::vector<int>& links) {
  data.link_twist[0].setZero();
  data.link_bias[0].setZero();
  for (int k : links) linkVelocity(model, data, qd, k);
}

void linkVelocities(const Model& model, Data& data, const VecX& qd) {
  data.link_twist[0].setZero();
  data.link_bias[0].setZero();
  for (int k = 1; k < model.nlinks; ++k) linkVelocity(model, data, qd, k);
}

}  // namespace rs
