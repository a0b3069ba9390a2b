// Lie group core: exponential, logarithm, adjoint matrices, poses and generalized inertia.
#include "engine/lie/se3.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rs {

Mat3 expSO3(const Vec3& w) {
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  // sinθ/θ and (1−cosθ)/θ², by their Taylor series below θ = 1e-4 (error < 1e-17).
  // 1−cosθ is formed as 2sin²(θ/2): the difference 1−cosθ loses ~eps/θ² relative accuracy.
  double a, b;
  if (t < 1e-4) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    const double sh = std::sin(0.5 * t) / t;
    a = std::sin(t) / t;
    b = 2.0 * sh * sh;
  }
  const Mat3 W = skew(w);
  return Mat3::Identity() + a * W + b * W * W;
}

Vec3 logSO3(const Mat3& R) {
  // cosθ = (tr R − 1)/2, sinθ ŵ = vee(R − Rᵀ)/2; θ = atan2 is accurate over [0, π].
  const Vec3 s_axis = vee(R);
  const double s = s_axis.norm();
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);
  const double theta = std::atan2(s, c);
  if (theta < 1e-4) {
    // θ/sinθ = 1 + θ²/6 + …
    return (1.0 + theta * theta / 6.0) * s_axis;
  }
  // Up to π/2 the axis is read from vee(R) = sinθ ŵ (relative error ~eps/sinθ).
  if (theta < 0.5 * M_PI) return (theta / s) * s_axis;
  // Beyond π/2, sinθ shrinks (to 0 at π); read the axis from the symmetric part, whose
  // error is ~eps/(1 − cosθ) ≤ eps there:
  //   (R + Rᵀ)/2 − cosθ·1 = (1 − cosθ) ŵŵᵀ, and take the sign from vee(R − Rᵀ).
  const Mat3 B = (0.5 * (R + R.transpose()) - c * Mat3::Identity()) / (1.0 - c);
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vec3 axis = B.col(k) / std::sqrt(std::max(B(k, k), 1e-300));
  axis.normalize();
  if (axis.dot(s_axis) < 0) axis = -axis;
  return theta * axis;
}

SE3 expSE3(const Vec6& V) {
  const Vec3 w = V.head<3>();
  const Vec3 v = V.tail<3>();
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  // R = 1 + a[ω] + b[ω]², p = (1 + b[ω] + c[ω]²) v with
  // a = sinθ/θ, b = (1−cosθ)/θ², c = (θ−sinθ)/θ³.
  double a, b, c;
  if (t < 1e-4) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
    c = 1.0 / 6.0 - t2 / 120.0;
  } else {
    // b as 2sin²(θ/2)/θ², not (1−cosθ)/θ²: b multiplies [ω]v of size θ|v|, so the
    // cancellation in 1−cosθ would cost ~eps/θ absolute in p (1e-12 just above θ = 1e-4).
    const double st = std::sin(t), sh = std::sin(0.5 * t) / t;
    a = st / t;
    b = 2.0 * sh * sh;
    c = (t - st) / (t2 * t);
  }
  const Mat3 W = skew(w);
  const Mat3 W2 = W * W;
  SE3 T;
  T.R = Mat3::Identity() + a * W + b * W2;
  T.p = v + b * (W * v) + c * (W2 * v);
  return T;
}

Vec6 logSE3(const SE3& T) {
  const Vec3 w = logSO3(T.R);
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  // G⁻¹ = 1 − ½[ω] + k[ω]², k = 1/θ² − cot(θ/2)/(2θ) → 1/12 + θ²/720 as θ → 0.
  double k;
  if (t < 1e-3) {
    k = 1.0 / 12.0 + t2 / 720.0;
  } else {
    k = 1.0 / t2 - 1.0 / (2.0 * t * std::tan(0.5 * t));
  }
  const Mat3 W = skew(w);
  Vec6 V;
  V.head<3>() = w;
  V.tail<3>() = T.p - 0.5 * (W * T.p) + k * (W * (W * T.p));
  return V;
}

Mat6 adjointMatrix(const SE3& T) {
  Mat6 A = Mat6::Zero();
  A.topLeftCorner<3, 3>() = T.R;
  A.bottomRightCorner<3, 3>() = T.R;
  A.bottomLeftCorner<3, 3>() = skew(T.p) * T.R;
  return A;
}

Mat6 adMatrix(const Vec6& V) {
  Mat6 A = Mat6::Zero();
  const Mat3 W = skew(V.head<3>());
  A.topLeftCorner<3, 3>() = W;
  A.bottomRightCorner<3, 3>() = W;
  A.bottomLeftCorner<3, 3>() = skew(V.tail<3>());
  return A;
}

Mat3 rotationFromRpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 rpyFromRotation(const Mat3& R) {
  // R = Rz(y) Ry(p) Rx(r): R20 = −sin p, R10 = sin y cos p, R00 = cos y cos p.
  // Roll is read from M = Rz(y)ᵀ R = Ry(p) Rx(r) (M11 = cos r, M12 = −sin r), not from
  // R21, R22 = cos p (sin r, cos r): those vanish at pitch ±π/2, where roll and yaw are
  // only defined together, and M keeps them consistent so that R is always reproduced.
  // At gimbal lock (cos p below rounding level) yaw is set to 0 and roll carries it all.
  const double cp = std::hypot(R(0, 0), R(1, 0));
  const double yaw = cp < 1e-14 ? 0.0 : std::atan2(R(1, 0), R(0, 0));
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double pitch = std::atan2(-R(2, 0), cp);
  const double roll = std::atan2(sy * R(0, 2) - cy * R(1, 2), cy * R(1, 1) - sy * R(0, 1));
  return Vec3(roll, pitch, yaw);
}

Mat6 spatialInertia(const RigidInertia& body) {
  const Mat3 rx = skew(body.com);
  Mat6 J;
  J.topLeftCorner<3, 3>() = body.I_com + body.mass * rx * rx.transpose();
  J.topRightCorner<3, 3>() = body.mass * rx;
  J.bottomLeftCorner<3, 3>() = body.mass * rx.transpose();
  J.bottomRightCorner<3, 3>() = body.mass * Mat3::Identity();
  return J;
}

Mat6 transformInertia(const SE3& T_ab, const Mat6& J_b) {
  // Kinetic energy is frame-independent: V_b = Ad_{T⁻¹} V_a, so J_a = Ad_{T⁻¹}ᵀ J_b Ad_{T⁻¹}.
  const Mat6 A = adjointMatrix(T_ab.inverse());
  return A.transpose() * J_b * A;
}

std::string inertiaProblem(const RigidInertia& body, double rel_tol) {
  std::ostringstream msg;
  if (!(body.mass > 0.0) || !std::isfinite(body.mass)) {
    msg << "mass must be positive, got " << body.mass;
    return msg.str();
  }
  const Mat3& I = body.I_com;
  if (!I.allFinite()) return "inertia tensor has a non-finite entry";
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > rel_tol * scale) return "inertia tensor is not symmetric";
  Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
  const Vec3 d = eig.eigenvalues();  // ascending
  if (!(d(0) > rel_tol * scale)) {
    msg << "inertia tensor is not positive definite (principal moments " << d(0) << ", " << d(1) << ", "
        << d(2) << " kg·m²)";
    return msg.str();
  }
  // Triangle inequality: the largest principal moment may not exceed the sum of the others.
  if (d(2) > d(0) + d(1) + rel_tol * scale) {
    msg << "principal moments " << d(0) << ", " << d(1) << ", " << d(2)
        << " kg·m² break the triangle inequality (" << d(2) << " > " << d(0) << " + " << d(1) << ")";
    return msg.str();
  }
  return {};
}

}  // namespace rs
