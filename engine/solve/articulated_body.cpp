// The articulated-body algorithm on a tree, in the ground frame.
#include "engine/solve/articulated_body.hpp"

#include <cmath>

namespace rs {

void rigidBodyOf(const Mat6& J, double& m, Vec3& r, Mat3& I_c) {
  m = J(3, 3);
  const Vec3 h(J(2, 4), J(0, 5), J(1, 3));
  r = m > 0.0 ? Vec3(h / m) : Vec3::Zero();
  // I_c = Ī − m [r][r]ᵀ = Ī − m (|r|² 1 − r rᵀ), its rounding made symmetric
  I_c = J.topLeftCorner<3, 3>() + m * r * r.transpose();
  I_c.diagonal().array() -= m * r.squaredNorm();
  I_c = (0.5 * (I_c + I_c.transpose())).eval();
}

namespace {

/// J = [I_c + m[r]ᵀ[r], m[r]; m[r]ᵀ, m 1], the generalized inertia of mass m with its centre
/// at r and rotational inertia I_c about it, written entry by entry (m[r]ᵀ[r] = m(|r|² 1 − r rᵀ)).
void rigidInertia(double m, const Vec3& r, const Mat3& I_c, Mat6& J) {
  const Vec3 h = m * r;
  const double xx = h.x() * r.x(), yy = h.y() * r.y(), zz = h.z() * r.z();
  J(0, 0) = I_c(0, 0) + yy + zz;
  J(1, 1) = I_c(1, 1) + xx + zz;
  J(2, 2) = I_c(2, 2) + xx + yy;
  J(1, 0) = J(0, 1) = I_c(1, 0) - h.x() * r.y();
  J(2, 0) = J(0, 2) = I_c(2, 0) - h.x() * r.z();
  J(2, 1) = J(1, 2) = I_c(2, 1) - h.y() * r.z();
  // m[r] = [h] above, m[r]ᵀ = −[h] below, m 1
  J(0, 3) = J(1, 4) = J(2, 5) = J(3, 0) = J(4, 1) = J(5, 2) = 0.0;
  J(3, 4) = J(3, 5) = J(4, 3) = J(4, 5) = J(5, 3) = J(5, 4) = 0.0;
  J(3, 3) = J(4, 4) = J(5, 5) = m;
  J(1, 3) = J(3, 1) = h.z();
  J(0, 4) = J(4, 0) = -h.z();
  J(0, 5) = J(5, 0) = h.y();
  J(2, 3) = J(3, 2) = -h.y();
  J(2, 4) = J(4, 2) = h.x();
  J(1, 5) = J(5, 1) = -h.x();
}

}  // namespace

ArticulatedBodyScratch::ArticulatedBodyScratch(const Model& model) : link(model.nlinks) {
  for (int k = 1; k < model.nlinks; ++k) {
    Link& l = link[k];
    rigidBodyOf(model.link_joint_frame[k].inertia, l.mass, l.com, l.inertia_com);
  }
}

bool articulatedBodyApplies(const Model& model) {
  if (model.nc != 0 || model.ncut != 0 || model.ngear != 0) return false;
  if (model.armature.size() == 0) return true;
  const MatX off = model.armature - MatX(model.armature.diagonal().asDiagonal());
  return off.cwiseAbs().maxCoeff() == 0.0;
}

void articulatedBodyAccelerations(const Model& model, const Data& data, const VecX& q, const VecX& qd, const VecX& tau,
                                  const std::vector<Vec6>* f_ext, VecX& qdd, ArticulatedBodyScratch& s) {
  const int n = model.nlinks;
  const bool armature = model.armature.size() > 0;
  const int payload_link = data.payload >= 0 ? model.payloads[data.payload].link : -1;
  ArticulatedBodyScratch::Link* const L = s.link.data();
  L[0].pose = SE3();
  L[0].twist.setZero();
  // Outward: poses, screws, twists, velocity-product accelerations, the rigid inertias and biases.
  for (int k = 1; k < n; ++k) {
    ArticulatedBodyScratch::Link& l = L[k];
    const ArticulatedBodyScratch::Link& parent = L[model.link_parent[k]];
    const int i = model.link_q[k];
    const JointFrame& f = model.link_joint_frame[k];
    const SE3& Xp = parent.pose;
    SE3& X = l.pose;
    if (i < 0) {
      X = Xp * f.M;
      l.twist = parent.twist;
    } else {
      // T_pk = M' exp([S'] q): R = R_M Rz(w q), p = p_M + v q (R_M ẑ); X_k = X_p T_pk
      SE3 T;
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
      const bool root = model.link_parent[k] == 0;  // the ground: X_0 = 1, V_0 = 0
      X = root ? T : Xp * T;
      // S = Ad_X S' = (w z, v z + p × w z), z = R ẑ
      const Vec3 z = X.R.col(2);
      l.S.head<3>() = f.w * z;
      l.S.tail<3>() = f.v * z + X.p.cross(l.S.head<3>());
      // V = V_p + S q̇,  c = ad_V (S q̇) = ad_{V_p} (S q̇)
      const Vec6 Sqd = l.S * qd[i];
      l.twist = parent.twist + Sqd;
      if (root) l.c.setZero();
      else l.c = ad(parent.twist, Sqd);
    }
    // The rigid body in the ground frame: centre of mass r⁰ = p + R r, I⁰_c = R I_c Rᵀ,
    //   J⁰ = [I⁰_c + m (|r⁰|² 1 − r⁰ r⁰ᵀ), m[r⁰]; m[r⁰]ᵀ, m 1]
    double m = l.mass;
    Vec3 r = l.com;
    Mat3 I_c = l.inertia_com;
    if (k == payload_link) rigidBodyOf(f.inertia + model.payloads[data.payload].joint_inertia, m, r, I_c);
    const Vec3 r0 = X.p + X.R * r;
    const Mat3 I0 = X.R * I_c * X.R.transpose();
    rigidInertia(m, r0, I0, l.inertia);
    // p^A = −ad*_V (J⁰ V) − F_ext: with the centre of mass's velocity v_c = v + ω × r⁰,
    //   −ad*_V (J⁰ V) = (r⁰ × f + ω × I⁰_c ω, f),  f = m ω × v_c
    // (F_ext is given in the link frame: Ad_{X_J}ᵀ takes it to the joint frame, X_J = f.X the
    // joint frame on the link, and Ad*_{X_k⁻¹} on to the ground frame)
    const Vec3 w = l.twist.head<3>();
    const Vec3 fc = m * w.cross(l.twist.tail<3>() + w.cross(r0));
    l.bias.head<3>() = r0.cross(fc) + w.cross(I0 * w);
    l.bias.tail<3>() = fc;
    if (f_ext) l.bias -= dAdInv(X, dAd(f.X, (*f_ext)[k]));
  }
  // Inward: articulated inertias and biases, children before parents.
  for (int k = n - 1; k > 0; --k) {
    ArticulatedBodyScratch::Link& l = L[k];
    const int p = model.link_parent[k];
    const int i = model.link_q[k];
    if (i < 0) {
      if (p == 0) continue;
      L[p].inertia += l.inertia;
      L[p].bias += l.bias;
      continue;
    }
    // U = I^A S, column by column
    const Mat6& IA = l.inertia;
    l.U = IA.col(0) * l.S[0];
    for (int j = 1; j < 6; ++j) l.U += IA.col(j) * l.S[j];
    l.D_inv = 1.0 / (l.S.dot(l.U) + (armature ? model.armature(i, i) : 0.0));
    l.u = tau[i] - l.S.dot(l.bias);
    if (p == 0) continue;
    // I^A_p += I^a = I^A − U Uᵀ / D,  p^A_p += p^a = p^A + I^a c + U u / D = p^A + I^A c + (U / D)(u − Uᵀ c)
    const Vec6 Ud = l.U * l.D_inv;
    Vec6 pa = l.bias + Ud * (l.u - l.U.dot(l.c));
    Mat6& IAp = L[p].inertia;
    for (int j = 0; j < 6; ++j) {
      pa += IA.col(j) * l.c[j];
      IAp.col(j) += IA.col(j) - Ud * l.U[j];
    }
    L[p].bias += pa;
  }
  // Outward: accelerations, gravity as the ground's upward acceleration.
  L[0].accel.head<3>().setZero();
  L[0].accel.tail<3>() = -model.gravity;
  for (int k = 1; k < n; ++k) {
    ArticulatedBodyScratch::Link& l = L[k];
    const int i = model.link_q[k];
    const Vec6& ap = L[model.link_parent[k]].accel;
    if (i < 0) {
      l.accel = ap;
      continue;
    }
    l.accel = ap + l.c;
    const double qddi = (l.u - l.U.dot(l.accel)) * l.D_inv;
    qdd[i] = qddi;
    l.accel += l.S * qddi;
  }
}

}  // namespace rs
