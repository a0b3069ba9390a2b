// Lie group core: SE(3), its Lie algebra se(3) (twists) and dual dse(3) (wrenches).
//
// Conventions (shared DESIGN.md §2, Park, Bobrow & Ploen 1995):
//   T = (R, p) in SE(3) maps coordinates of frame b into frame a (T = T_ab).
//   A twist   V = (ω, v) in se(3): angular part first.
//   A wrench  F = (m, f) in dse(3): moment first; the pairing <F, V> = m·ω + f·v is power.
//   Ad_T  = [R 0; [p]R R]            acts on twists:  V_a = Ad_T V_b
//   ad_V  = [[ω] 0; [v] [ω]]          the Lie bracket:  ad_V1 V2 = [V1, V2]
//   Ad*_T = Ad_Tᵀ, ad*_V = ad_Vᵀ      their duals, acting on wrenches.
// Every hot function is inline and allocation-free; 6×6 matrices are formed only when asked.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace rs {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat4 = Eigen::Matrix4d;

/// Skew-symmetric matrix [w] with [w] x = w × x.
inline Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

/// The vector w of a skew-symmetric matrix [w] (vee operator, uses the antisymmetric part).
inline Vec3 vee(const Mat3& S) {
  return 0.5 * Vec3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

/// A rigid-body transformation T_ab = (R, p): the pose of frame b seen from frame a.
struct SE3 {
  Mat3 R = Mat3::Identity();  ///< rotation of b in a
  Vec3 p = Vec3::Zero();      ///< origin of b in a

  SE3() = default;
  /// Builds T from its rotation and translation.
  SE3(const Mat3& rot, const Vec3& pos) : R(rot), p(pos) {}

  /// The identity transformation.
  static SE3 Identity() { return SE3(); }
  /// A pure translation.
  static SE3 Translation(const Vec3& t) { return SE3(Mat3::Identity(), t); }
  /// A pure rotation.
  static SE3 Rotation(const Mat3& r) { return SE3(r, Vec3::Zero()); }

  /// Composition T_ac = T_ab · T_bc.
  SE3 operator*(const SE3& o) const { return SE3(R * o.R, R * o.p + p); }
  /// Inverse T_ba = T_ab⁻¹ = (Rᵀ, −Rᵀp).
  SE3 inverse() const { return SE3(R.transpose(), -(R.transpose() * p)); }
  /// T⁻¹ · o without forming the inverse.
  SE3 inverseTimes(const SE3& o) const { return SE3(R.transpose() * o.R, R.transpose() * (o.p - p)); }
  /// Maps a point given in b to a: x_a = R x_b + p.
  Vec3 act(const Vec3& x) const { return R * x + p; }
  /// 4×4 homogeneous matrix.
  Mat4 matrix() const {
    Mat4 M = Mat4::Identity();
    M.topLeftCorner<3, 3>() = R;
    M.topRightCorner<3, 1>() = p;
    return M;
  }
  /// True when rotation and translation agree with o to tol (max-norm).
  bool isApprox(const SE3& o, double tol) const {
    return (R - o.R).cwiseAbs().maxCoeff() <= tol && (p - o.p).cwiseAbs().maxCoeff() <= tol;
  }
};

// ----------------------------------------------------------------------------------------
// Exponential and logarithm
// ----------------------------------------------------------------------------------------

/// exp([w]) in SO(3) by Rodrigues: R = I + sinθ/θ [w] + (1−cosθ)/θ² [w]², θ = |w|.
Mat3 expSO3(const Vec3& w);
/// log(R) in so(3), the rotation vector w with |w| = θ in [0, π]; accurate near 0 and π.
Vec3 logSO3(const Mat3& R);
/// exp([V]) in SE(3) for V = (ω, v): R = exp([ω]), p = (I θ + (1−cosθ)[ŵ] + (θ−sinθ)[ŵ]²) v/θ.
SE3 expSE3(const Vec6& V);
/// log(T) in se(3): ω = log R, v = G⁻¹(ω) p with G⁻¹ = I − ½[ω] + (1/θ² − cot(θ/2)/(2θ))[ω]².
Vec6 logSE3(const SE3& T);

/// exp of a unit screw S times q, the joint motion of a revolute, prismatic or screw joint.
inline SE3 expScrew(const Vec6& S, double q) { return expSE3(S * q); }

/// exp([S] q) for a joint screw whose ω is a unit vector or zero (every compiled joint's):
///   R = cos q·1 + sin q·[ω] + (1 − cos q) ωωᵀ,
///   p = q v + (1 − cos q) ω × v + (q − sin q)(ω(ω·v) − v);   ω = 0: R = 1, p = q v.
/// The fast path of forward kinematics; equal to expScrew for such screws.
inline SE3 expUnitScrew(const Vec6& S, double q) {
  const Vec3 w = S.head<3>();
  const Vec3 v = S.tail<3>();
  SE3 T;
  if (w.squaredNorm() == 0.0) {
    T.p = q * v;
    return T;
  }
  const double s = std::sin(q), c = std::cos(q), k = 1.0 - c;
  T.R.noalias() = k * (w * w.transpose());
  T.R.diagonal().array() += c;
  T.R(0, 1) -= s * w.z();
  T.R(1, 0) += s * w.z();
  T.R(0, 2) += s * w.y();
  T.R(2, 0) -= s * w.y();
  T.R(1, 2) -= s * w.x();
  T.R(2, 1) += s * w.x();
  T.p = q * v + k * w.cross(v) + (q - s) * (w * w.dot(v) - v);
  return T;
}

// ----------------------------------------------------------------------------------------
// Adjoint maps (matrix form and allocation-free application)
// ----------------------------------------------------------------------------------------

/// Ad_T = [R 0; [p]R R] as a 6×6 matrix.
Mat6 adjointMatrix(const SE3& T);
/// ad_V = [[ω] 0; [v] [ω]] as a 6×6 matrix.
Mat6 adMatrix(const Vec6& V);

/// Ad_T V = (Rω, Rv + p × Rω): a twist of frame b re-expressed in frame a.
inline Vec6 Ad(const SE3& T, const Vec6& V) {
  Vec6 out;
  const Vec3 w = T.R * V.head<3>();
  out.head<3>() = w;
  out.tail<3>() = T.R * V.tail<3>() + T.p.cross(w);
  return out;
}

/// Ad_{T⁻¹} V = (Rᵀω, Rᵀ(v − p × ω)): a twist of frame a re-expressed in frame b.
inline Vec6 AdInv(const SE3& T, const Vec6& V) {
  Vec6 out;
  out.head<3>() = T.R.transpose() * V.head<3>();
  out.tail<3>() = T.R.transpose() * (V.tail<3>() - T.p.cross(V.head<3>()));
  return out;
}

/// ad_V1 V2 = [V1, V2] = (ω1 × ω2, ω1 × v2 + v1 × ω2).
inline Vec6 ad(const Vec6& V1, const Vec6& V2) {
  Vec6 out;
  out.head<3>() = V1.head<3>().cross(V2.head<3>());
  out.tail<3>() = V1.head<3>().cross(V2.tail<3>()) + V1.tail<3>().cross(V2.head<3>());
  return out;
}

/// Ad*_T F = Ad_Tᵀ F = (Rᵀ(m − p × f), Rᵀ f): a wrench given in frame a re-expressed in b.
inline Vec6 dAd(const SE3& T, const Vec6& F) {
  Vec6 out;
  out.head<3>() = T.R.transpose() * (F.head<3>() - T.p.cross(F.tail<3>()));
  out.tail<3>() = T.R.transpose() * F.tail<3>();
  return out;
}

/// Ad*_{T⁻¹} F = (R m + p × R f, R f): a wrench given in frame b re-expressed in a.
inline Vec6 dAdInv(const SE3& T, const Vec6& F) {
  Vec6 out;
  const Vec3 f = T.R * F.tail<3>();
  out.head<3>() = T.R * F.head<3>() + T.p.cross(f);
  out.tail<3>() = f;
  return out;
}

/// ad*_V F = ad_Vᵀ F = (−ω × m − v × f, −ω × f).
inline Vec6 dad(const Vec6& V, const Vec6& F) {
  Vec6 out;
  out.head<3>() = -V.head<3>().cross(F.head<3>()) - V.tail<3>().cross(F.tail<3>());
  out.tail<3>() = -V.head<3>().cross(F.tail<3>());
  return out;
}

// ----------------------------------------------------------------------------------------
// Poses from parameters
// ----------------------------------------------------------------------------------------

/// Rotation from roll, pitch, yaw about fixed x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll).
Mat3 rotationFromRpy(const Vec3& rpy);
/// Roll, pitch, yaw of R (inverse of rotationFromRpy; pitch in [−π/2, π/2]). At pitch ±π/2
/// (gimbal lock) yaw is 0 and roll carries the combined angle; rotationFromRpy rebuilds R.
Vec3 rpyFromRotation(const Mat3& R);
/// Pose from a translation and fixed-axis roll, pitch, yaw.
inline SE3 poseFromXyzRpy(const Vec3& xyz, const Vec3& rpy) { return SE3(rotationFromRpy(rpy), xyz); }

// ----------------------------------------------------------------------------------------
// Generalized inertia
// ----------------------------------------------------------------------------------------

/// The inertial parameters of a rigid body in its link frame.
struct RigidInertia {
  double mass = 0.0;             ///< m [kg]
  Vec3 com = Vec3::Zero();       ///< centre of mass r in the link frame [m]
  Mat3 I_com = Mat3::Zero();     ///< rotational inertia about the centre of mass, link axes [kg·m²]
};

/// 6×6 generalized inertia about the frame origin, for twists (ω, v):
///   J = [I_c + m[r][r]ᵀ, m[r]; m[r]ᵀ, m·1], so that the momentum is P = J V and the
///   kinetic energy ½ Vᵀ J V.
Mat6 spatialInertia(const RigidInertia& body);

/// Re-expresses a generalized inertia J_b (about frame b) in frame a, with T = T_ab:
///   J_a = Ad_{T⁻¹}ᵀ J_b Ad_{T⁻¹}.
Mat6 transformInertia(const SE3& T_ab, const Mat6& J_b);

/// Why an inertia is not physical, or an empty string when it is: positive mass, symmetric
/// positive-definite tensor about the centre of mass, principal moments obeying the
/// triangle inequality (each no larger than the sum of the other two).
std::string inertiaProblem(const RigidInertia& body, double rel_tol = 1e-9);

}  // namespace rs
