// The articulated-body algorithm on a tree, in joint frames.
#include "engine/solve/articulated_body.hpp"

#include <cmath>

namespace rs {

namespace {

/// Ad_{T⁻¹}ᵀ I Ad_{T⁻¹} for a symmetric I = [A B; Bᵀ C] (twists (ω, v), T = (R, p)): with
/// A' = R A Rᵀ, B' = R B Rᵀ, C' = R C Rᵀ and P = [p],
///   [A' + P B'ᵀ − B' P − P C' P,   B' + P C';   B'ᵀ − C' P,   C'].
/// added to `parent`. Articulated inertias are no rigid body's (C is not m·1), so the general
/// congruence, by 3×3 blocks (two 6×6 products with Ad_{T⁻¹} measured slower).
void addCongruenceToParent(const SE3& T, const Mat6& I, Mat6& parent) {
  const Mat3& R = T.R;
  const Vec3& p = T.p;
  const Mat3 A = R * I.topLeftCorner<3, 3>() * R.transpose();
  const Mat3 B = R * I.topRightCorner<3, 3>() * R.transpose();
  const Mat3 C = R * I.bottomRightCorner<3, 3>() * R.transpose();
  // The products with P = [p] column by column as cross products (P X)_j = p × X_j, and
  // (X Pᵀ) row by row, (X Pᵀ)_i = p × X_iᵀ: half the multiplications of a dense [p].
  Mat3 PC, PBt, PCPt;
  for (int j = 0; j < 3; ++j) {
    PC.col(j) = p.cross(C.col(j));
    PBt.col(j) = p.cross(B.row(j).transpose());
  }
  for (int i = 0; i < 3; ++i) PCPt.row(i) = p.cross(PC.row(i).transpose()).transpose();
  const Mat3 BPC = B + PC;
  parent.topLeftCorner<3, 3>() += A + PBt + PBt.transpose() + PCPt;  // −B'P = (P B'ᵀ)ᵀ, −P C' P = P C' Pᵀ
  parent.topRightCorner<3, 3>() += BPC;
  parent.bottomLeftCorner<3, 3>() += BPC.transpose();
  parent.bottomRightCorner<3, 3>() += C;
}

}  // namespace

ArticulatedBodyScratch::ArticulatedBodyScratch(const Model& model)
    : inertia(model.nlinks, Mat6::Zero()),
      bias(model.nlinks, Vec6::Zero()),
      U(model.nlinks, Vec6::Zero()),
      velocity_acc(model.nlinks, Vec6::Zero()),
      D(model.nlinks, 0.0),
      u(model.nlinks, 0.0) {}

bool articulatedBodyApplies(const Model& model) {
  if (model.nc != 0 || model.ncut != 0 || model.ngear != 0) return false;
  if (model.armature.size() == 0) return true;
  const MatX off = model.armature - MatX(model.armature.diagonal().asDiagonal());
  return off.cwiseAbs().maxCoeff() == 0.0;
}

void articulatedBodyAccelerations(const Model& model, Data& data, const VecX& q, const VecX& qd, const VecX& tau,
                                  const std::vector<Vec6>* f_ext, VecX& qdd, ArticulatedBodyScratch& s) {
  const int n = model.nlinks;
  const bool armature = model.armature.size() > 0;
  data.body_twist[0].setZero();
  // Outward: joint transforms (as the RNEA forms them), twists, velocity-product accelerations,
  // the rigid inertias and bias wrenches.
  for (int k = 1; k < n; ++k) {
    const int p = model.link_parent[k];
    const int i = model.link_q[k];
    const JointFrame& f = model.link_joint_frame[k];
    SE3& T = data.joint_rel[k];
    Vec6& V = data.body_twist[k];
    Vec6& c = s.velocity_acc[k];
    if (i < 0) {
      T = f.M;
      V = AdInv(T, data.body_twist[p]);
      c.setZero();
    } else {
      // T_pk = M' exp([S'] q): R = R_M Rz(w q), p = p_M + v q · (R_M ẑ)
      if (f.w != 0.0) {
        double sn, cs;
        sincos(f.w * q[i], &sn, &cs);
        T.R.col(0) = cs * f.M.R.col(0) + sn * f.M.R.col(1);
        T.R.col(1) = cs * f.M.R.col(1) - sn * f.M.R.col(0);
        T.R.col(2) = f.M.R.col(2);
      } else {
        T.R = f.M.R;
      }
      T.p = f.M.p + (f.v * q[i]) * f.M.R.col(2);
      V = AdInv(T, data.body_twist[p]);
      const double wq = f.w * qd[i], vq = f.v * qd[i];
      V[2] += wq;
      V[5] += vq;
      // c = ad_V S' q̇ = (wq V_y, −wq V_x, 0, vq V_y + wq v_y, −(vq V_x + wq v_x), 0)
      c << wq * V[1], -wq * V[0], 0.0, vq * V[1] + wq * V[4], -(vq * V[0] + wq * V[3]), 0.0;
    }
    s.inertia[k] = f.inertia;
    if (data.payload >= 0 && model.payloads[data.payload].link == k) s.inertia[k] += model.payloads[data.payload].joint_inertia;
    // p^A = −ad*_V (J V) − F_ext (F_ext given in the link frame: Ad_Xᵀ F_ext in the joint frame)
    s.bias[k] = -dad(V, s.inertia[k] * V);
    if (f_ext) s.bias[k] -= dAd(f.X, (*f_ext)[k]);
  }
  // Inward: articulated inertias and biases, children before parents.
  for (int k = n - 1; k > 0; --k) {
    const int p = model.link_parent[k];
    const int i = model.link_q[k];
    const JointFrame& f = model.link_joint_frame[k];
    Mat6& IA = s.inertia[k];
    Vec6& pA = s.bias[k];
    if (i >= 0) {
      Vec6& U = s.U[k];
      U = f.w * IA.col(2) + f.v * IA.col(5);
      s.D[k] = f.w * U[2] + f.v * U[5] + (armature ? model.armature(i, i) : 0.0);
      s.u[k] = tau[i] - (f.w * pA[2] + f.v * pA[5]);
      if (p == 0) continue;
      // I^a = I^A − U Uᵀ / D,  p^a = p^A + I^a c + U u / D
      IA.noalias() -= (U / s.D[k]) * U.transpose();
      pA.noalias() += IA * s.velocity_acc[k];
      pA += U * (s.u[k] / s.D[k]);
    } else if (p == 0) {
      continue;
    }
    addCongruenceToParent(data.joint_rel[k], IA, s.inertia[p]);
    s.bias[p] += dAdInv(data.joint_rel[k], pA);
  }
  // Outward: accelerations, gravity as the ground's upward acceleration.
  data.body_accel[0].head<3>().setZero();
  data.body_accel[0].tail<3>() = -model.gravity;
  for (int k = 1; k < n; ++k) {
    const int i = model.link_q[k];
    const JointFrame& f = model.link_joint_frame[k];
    Vec6& a = data.body_accel[k];
    a = AdInv(data.joint_rel[k], data.body_accel[model.link_parent[k]]) + s.velocity_acc[k];
    if (i < 0) continue;
    const double qddi = (s.u[k] - s.U[k].dot(a)) / s.D[k];
    qdd[i] = qddi;
    a[2] += f.w * qddi;
    a[5] += f.v * qddi;
  }
}

}  // namespace rs
