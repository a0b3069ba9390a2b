// Tests of engine/lie/se3: the identities of SE(3), se(3), dse(3) and the generalized inertia,
// each over many random samples from a fixed-seed generator, plus the numerically delicate
// angles (θ → 0, θ → π, the branch thresholds of exp and log, gimbal lock).
//
// Tolerances are set from measurement, a few times above the largest error seen: exp/log
// round trips are ~3e-15 over every θ in (0, π] (checked at 1e-14·(1 + |V|)); finite
// differences with h = 1e-6 are ~1e-9 (checked at 1e-8).
#include "engine/lie/se3.hpp"

#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace rs {
namespace {

constexpr double kPi = M_PI;

// ---------------------------------------------------------------------------------------
// Sampling and helpers
// ---------------------------------------------------------------------------------------

class Sampler {
 public:
  explicit Sampler(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  double normal() { return normal_(rng_); }
  Vec3 vec3() { return Vec3(normal(), normal(), normal()); }
  Vec6 vec6() {
    Vec6 x;
    for (int i = 0; i < 6; ++i) x(i) = normal();
    return x;
  }
  Vec3 unit() {
    Vec3 u;
    do u = vec3();
    while (u.norm() < 1e-3);
    return u.normalized();
  }
  /// A uniformly distributed rotation, drawn independently of expSO3 (unit quaternion).
  Mat3 rotation() {
    Eigen::Vector4d q(normal(), normal(), normal(), normal());
    while (q.norm() < 1e-3) q = Eigen::Vector4d(normal(), normal(), normal(), normal());
    q.normalize();
    return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).toRotationMatrix();
  }
  SE3 pose() { return SE3(rotation(), 2.0 * vec3()); }
  /// A twist whose angular part has exactly the norm theta (up to rounding), v ~ N(0, 1).
  Vec6 twistWithAngle(double theta) {
    Vec6 V;
    V.head<3>() = theta * unit();
    V.tail<3>() = vec3();
    return V;
  }
  /// A physical rigid body: mass in [0.1, 10] kg, com within ~1 m, I_com = R diag R^T with
  /// principal moments from second moments a, b, c > 0 (so the triangle inequality holds).
  RigidInertia body() {
    RigidInertia b;
    b.mass = uniform(0.1, 10.0);
    b.com = 0.5 * vec3();
    const double sa = uniform(0.01, 1.0), sb = uniform(0.01, 1.0), sc = uniform(0.01, 1.0);
    const Vec3 moments(sb + sc, sa + sc, sa + sb);
    const Mat3 R = rotation();
    b.I_com = R * moments.asDiagonal() * R.transpose();
    b.I_com = 0.5 * (b.I_com + b.I_com.transpose()).eval();
    return b;
  }

 private:
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

/// [V] in se(3) as a 4×4 matrix.
Mat4 hat(const Vec6& V) {
  Mat4 M = Mat4::Zero();
  M.topLeftCorner<3, 3>() = skew(V.head<3>());
  M.topRightCorner<3, 1>() = V.tail<3>();
  return M;
}

double maxAbs(const Eigen::MatrixXd& M) { return M.cwiseAbs().maxCoeff(); }
double poseError(const SE3& A, const SE3& B) { return std::max(maxAbs(A.R - B.R), maxAbs(A.p - B.p)); }

constexpr int kSamples = 2000;

// ---------------------------------------------------------------------------------------
// skew / vee, group operations
// ---------------------------------------------------------------------------------------

TEST(SkewVee, SkewIsTheCrossProductAndVeeItsInverse) {
  Sampler s(11);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 w = s.vec3(), x = s.vec3();
    EXPECT_LE(maxAbs(skew(w) * x - w.cross(x)), 1e-14);
    EXPECT_EQ(skew(w).transpose(), -skew(w));
    EXPECT_EQ(vee(skew(w)), w);
  }
}

TEST(SE3Group, InverseComposesToIdentityAndInverseTimesMatchesIt) {
  Sampler s(12);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 A = s.pose(), B = s.pose();
    EXPECT_LE(poseError(A * A.inverse(), SE3::Identity()), 1e-14);
    EXPECT_LE(poseError(A.inverse() * A, SE3::Identity()), 1e-14);
    EXPECT_LE(poseError(A.inverseTimes(B), A.inverse() * B), 1e-14);
    EXPECT_LE(maxAbs((A * B).matrix() - A.matrix() * B.matrix()), 1e-14);
    const Vec3 x = s.vec3();
    EXPECT_LE(maxAbs(A.act(B.act(x)) - (A * B).act(x)), 1e-13);
  }
}

// ---------------------------------------------------------------------------------------
// Exponential
// ---------------------------------------------------------------------------------------

TEST(SE3Exp, ExpSO3IsOrthonormalWithDeterminantOne) {
  Sampler s(21);
  std::vector<double> thetas = {0.0, 1e-12, 1e-8, 1e-5, 1e-4, 1e-3, kPi - 1e-9, kPi, 2 * kPi, 10.0};
  for (int i = 0; i < kSamples; ++i) thetas.push_back(s.uniform(0.0, 4 * kPi));
  for (double th : thetas) {
    const Mat3 R = expSO3(th * s.unit());
    EXPECT_LE(maxAbs(R.transpose() * R - Mat3::Identity()), 1e-14) << "theta " << th;
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14) << "theta " << th;
  }
}

TEST(SE3Exp, ExpSO3EqualsTheAngleAxisRotation) {
  Sampler s(22);
  for (double th : {1e-12, 1e-8, 1e-5, 0.99e-4, 1e-4, 1.01e-4, 1e-3, 0.5, 1.0, 2.0, 3.0, kPi, 5.0}) {
    for (int i = 0; i < 100; ++i) {
      const Vec3 u = s.unit();
      EXPECT_LE(maxAbs(expSO3(th * u) - Eigen::AngleAxisd(th, u).toRotationMatrix()), 1e-15 * (1 + th))
          << "theta " << th;
    }
  }
}

TEST(SE3Exp, ExpSE3EqualsTheMatrixExponentialOfTheHat) {
  // Independent reference: Eigen's Padé matrix exponential of the 4×4 [V].
  Sampler s(23);
  for (int i = 0; i < kSamples; ++i) {
    Vec6 V = s.twistWithAngle(s.uniform(0.0, 3 * kPi));
    if (i % 4 == 0) V.head<3>() *= 1e-5;  // also the small-angle series
    const Mat4 ref = hat(V).exp();
    EXPECT_LE(maxAbs(expSE3(V).matrix() - ref), 1e-13 * (1 + V.norm())) << V.transpose();
    EXPECT_LE(maxAbs(expSE3(V).R - expSO3(V.head<3>())), 1e-15);  // the same rotation
  }
}

TEST(SE3Exp, ExpOfPureTranslationIsThatTranslation) {
  Sampler s(24);
  for (int i = 0; i < 100; ++i) {
    Vec6 V = Vec6::Zero();
    V.tail<3>() = s.vec3();
    EXPECT_TRUE(expSE3(V).isApprox(SE3::Translation(V.tail<3>()), 0.0));
  }
}

TEST(SE3Exp, DerivativeOfExpCurveIsExpTimesHat) {
  // d/dt exp([V]t) = exp([V]t)[V] = [V]exp([V]t): the body (and spatial) twist of the curve
  // t ↦ exp([V]t) is the constant V. Central differences, h = 1e-6.
  Sampler s(25);
  const double h = 1e-6;
  for (int i = 0; i < kSamples; ++i) {
    const Vec6 V = s.vec6();
    const double t = s.uniform(-2.0, 2.0);
    const Mat4 dT = (expSE3((t + h) * V).matrix() - expSE3((t - h) * V).matrix()) / (2 * h);
    const Mat4 T = expSE3(t * V).matrix();
    EXPECT_LE(maxAbs(dT - T * hat(V)), 1e-8) << "t " << t << " V " << V.transpose();
    EXPECT_LE(maxAbs(dT - hat(V) * T), 1e-8) << "t " << t << " V " << V.transpose();
  }
}

TEST(SE3Exp, ExpCurveIsAOneParameterSubgroup) {
  // exp([V]t)⁻¹ exp([V](t+u)) = exp([V]u).
  Sampler s(26);
  for (int i = 0; i < kSamples; ++i) {
    const Vec6 V = s.vec6();
    const double t = s.uniform(-2.0, 2.0), u = s.uniform(-2.0, 2.0);
    EXPECT_LE(poseError(expSE3(t * V).inverseTimes(expSE3((t + u) * V)), expSE3(u * V)), 1e-13 * (1 + V.norm()));
  }
}

TEST(SE3Exp, ExpOfAdjointIsConjugation) {
  // exp(Ad_T V) = T exp(V) T⁻¹.
  Sampler s(27);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 T = s.pose();
    const Vec6 V = s.vec6();
    EXPECT_LE(poseError(expSE3(Ad(T, V)), T * expSE3(V) * T.inverse()), 1e-13 * (1 + V.norm()));
  }
}

TEST(SE3Exp, ExpScrewIsExpOfScrewTimesAngle) {
  Sampler s(28);
  for (int i = 0; i < 100; ++i) {
    Vec6 S = Vec6::Zero();
    S.head<3>() = s.unit();
    S.tail<3>() = s.vec3().cross(S.head<3>());  // a revolute joint axis through a point
    const double q = s.uniform(-kPi, kPi);
    EXPECT_TRUE(expScrew(S, q).isApprox(expSE3(S * q), 0.0));
  }
}

// ---------------------------------------------------------------------------------------
// Logarithm
// ---------------------------------------------------------------------------------------

/// max over samples of |log(exp V) − V|∞ / (1 + |V|) for twists with |ω| = theta.
double worstLogOfExp(Sampler& s, double theta, int n) {
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec6 V = s.twistWithAngle(theta);
    worst = std::max(worst, maxAbs(logSE3(expSE3(V)) - V) / (1 + V.norm()));
  }
  return worst;
}

TEST(SE3Log, LogOfExpRecoversTheTwistForAnglesInZeroPi) {
  Sampler s(31);
  for (int i = 0; i < 20 * kSamples; ++i) {
    const Vec6 V = s.twistWithAngle(s.uniform(0.0, kPi));
    EXPECT_LE(maxAbs(logSE3(expSE3(V)) - V), 1e-14 * (1 + V.norm())) << V.transpose();
  }
}

TEST(SE3Log, LogOfExpRecoversTheTwistForTinyAnglesAndAtTheSeriesThresholds) {
  // 1e-4: the series threshold of exp and logSO3; 1e-3: the series threshold of logSE3's G⁻¹.
  Sampler s(32);
  for (double th : {1e-12, 1e-8, 1e-5, 0.5e-4, 1e-4 * (1 - 1e-12), 1e-4, 1e-4 * (1 + 1e-12), 1.5e-4, 2e-4, 5e-4,
                    1e-3 * (1 - 1e-12), 1e-3, 1e-3 * (1 + 1e-12), 2e-3, 1e-2}) {
    EXPECT_LE(worstLogOfExp(s, th, kSamples), 1e-14) << "theta " << th;
  }
  // The rotation vector stays accurate relative to θ itself, however small.
  for (double th : {1e-12, 1e-8, 1e-5}) {
    for (int i = 0; i < 200; ++i) {
      const Vec3 w = th * s.unit();
      EXPECT_LE((logSO3(expSO3(w)) - w).norm(), 1e-10 * th) << "theta " << th;
    }
  }
}

TEST(SE3Log, LogOfExpRecoversTheTwistNearPi) {
  // π − 1e-3 was logSO3's former switch to the symmetric-part axis; π/2 is the present one.
  Sampler s(33);
  for (double th : {kPi / 2 - 1e-12, kPi / 2, kPi / 2 + 1e-12, 2.5, kPi - 1e-2, kPi - 1e-3 * (1 + 1e-9),
                    kPi - 1e-3, kPi - 1e-3 * (1 - 1e-9), kPi - 1e-4, kPi - 1e-6, kPi - 1e-9}) {
    EXPECT_LE(worstLogOfExp(s, th, kSamples), 1e-14) << "pi - theta " << kPi - th;
  }
}

TEST(SE3Log, ExpOfLogIsIdentityOnRandomPoses) {
  Sampler s(34);
  for (int i = 0; i < 20 * kSamples; ++i) {
    const SE3 T = s.pose();
    const Vec6 V = logSE3(T);
    EXPECT_LE(V.head<3>().norm(), kPi + 1e-15);
    EXPECT_LE(poseError(expSE3(V), T), 1e-14 * (1 + T.p.norm()));
  }
}

TEST(SE3Log, ExpOfLogIsIdentityAtExactlyPiWhereTheSignIsAmbiguous) {
  // At θ = π, ω and −ω give the same rotation; log may return either, but must return
  // |ω| = π along ±axis, and exp(log T) = T (v is computed with the same ω).
  Sampler s(35);
  std::vector<Vec3> axes = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), -Vec3::UnitX(), Vec3(1, 1, 0).normalized(),
                            Vec3(1, -1, 1).normalized()};
  for (int i = 0; i < kSamples; ++i) axes.push_back(s.unit());
  for (const Vec3& u : axes) {
    // An exact half turn R = 2uuᵀ − 1 (vee(R) = 0 up to rounding), and exp(πu).
    for (const Mat3& R : {Mat3(2.0 * u * u.transpose() - Mat3::Identity()), expSO3(kPi * u)}) {
      const SE3 T(R, s.vec3());
      const Vec6 V = logSE3(T);
      EXPECT_NEAR(V.head<3>().norm(), kPi, 1e-14);
      EXPECT_NEAR(std::abs(V.head<3>().normalized().dot(u)), 1.0, 1e-14);
      EXPECT_LE(poseError(expSE3(V), T), 1e-14 * (1 + T.p.norm())) << u.transpose();
    }
  }
}

TEST(SE3Log, LogOfIdentityAndOfTranslationsIsExact) {
  EXPECT_EQ(logSE3(SE3::Identity()), Vec6::Zero());
  EXPECT_EQ(logSO3(Mat3::Identity()), Vec3::Zero());
  Sampler s(36);
  for (int i = 0; i < 100; ++i) {
    const Vec3 p = s.vec3();
    Vec6 V = Vec6::Zero();
    V.tail<3>() = p;
    EXPECT_EQ(logSE3(SE3::Translation(p)), V);
  }
}

// ---------------------------------------------------------------------------------------
// Adjoint maps
// ---------------------------------------------------------------------------------------

TEST(SE3Adjoint, AdConjugatesTheHat) {
  // The defining property, independent of the block formula: T [V] T⁻¹ = [Ad_T V].
  Sampler s(41);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 T = s.pose();
    const Vec6 V = s.vec6();
    EXPECT_LE(maxAbs(T.matrix() * hat(V) * T.inverse().matrix() - hat(Ad(T, V))), 1e-13);
  }
}

TEST(SE3Adjoint, AdIsAGroupHomomorphism) {
  Sampler s(42);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 A = s.pose(), B = s.pose();
    const Vec6 V = s.vec6();
    EXPECT_LE(maxAbs(adjointMatrix(A * B) - adjointMatrix(A) * adjointMatrix(B)), 1e-13);
    EXPECT_LE(maxAbs(Ad(A * B, V) - Ad(A, Ad(B, V))), 1e-13);
    EXPECT_LE(maxAbs(adjointMatrix(SE3::Identity()) - Mat6::Identity()), 0.0);
  }
}

TEST(SE3Adjoint, AdOfTheInverseIsTheInverseOfAd) {
  Sampler s(43);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 T = s.pose();
    const Vec6 V = s.vec6();
    EXPECT_LE(maxAbs(adjointMatrix(T.inverse()) * adjointMatrix(T) - Mat6::Identity()), 1e-14);
    EXPECT_LE(maxAbs(adjointMatrix(T.inverse()) - adjointMatrix(T).inverse()), 1e-13);
    EXPECT_LE(maxAbs(AdInv(T, Ad(T, V)) - V), 1e-13);
    EXPECT_LE(maxAbs(Ad(T, AdInv(T, V)) - V), 1e-13);
    EXPECT_LE(maxAbs(AdInv(T, V) - Ad(T.inverse(), V)), 1e-13);
  }
}

TEST(SE3Adjoint, InlineMapsEqualTheirMatrixForms) {
  Sampler s(44);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 T = s.pose();
    const Vec6 V = s.vec6(), X = s.vec6(), F = s.vec6();
    const Mat6 A = adjointMatrix(T), Ainv = adjointMatrix(T.inverse());
    const double tol = 1e-14 * (1 + T.p.norm());  // rounding differs, |p| amplifies it
    EXPECT_LE(maxAbs(Ad(T, V) - A * V), tol);
    EXPECT_LE(maxAbs(AdInv(T, V) - Ainv * V), tol);
    EXPECT_LE(maxAbs(ad(X, V) - adMatrix(X) * V), 1e-14);
    EXPECT_LE(maxAbs(dAd(T, F) - A.transpose() * F), tol);
    EXPECT_LE(maxAbs(dAdInv(T, F) - Ainv.transpose() * F), tol);
    EXPECT_LE(maxAbs(dad(X, F) - adMatrix(X).transpose() * F), 1e-14);
  }
}

TEST(SE3Adjoint, AdMatrixIsTheCommutatorOfHats) {
  // [X][Y] − [Y][X] = [ad_X Y]; and ad_X X = 0, ad_X Y = −ad_Y X.
  Sampler s(45);
  for (int i = 0; i < kSamples; ++i) {
    const Vec6 X = s.vec6(), Y = s.vec6();
    EXPECT_LE(maxAbs(hat(X) * hat(Y) - hat(Y) * hat(X) - hat(ad(X, Y))), 1e-14);
    EXPECT_LE(maxAbs(ad(X, X)), 1e-15);
    EXPECT_LE(maxAbs(ad(X, Y) + ad(Y, X)), 1e-15);
  }
}

TEST(SE3Adjoint, AdIsTheDerivativeOfAdAlongExp) {
  // d/dt Ad_{exp(tX)} Y at t = 0 equals ad_X Y, by central differences with h = 1e-6.
  Sampler s(46);
  const double h = 1e-6;
  for (int i = 0; i < kSamples; ++i) {
    const Vec6 X = s.vec6(), Y = s.vec6();
    const Vec6 d = (Ad(expSE3(h * X), Y) - Ad(expSE3(-h * X), Y)) / (2 * h);
    EXPECT_LE(maxAbs(d - ad(X, Y)), 1e-8) << X.transpose() << " | " << Y.transpose();
  }
}

TEST(SE3Adjoint, AdTransformsAdByConjugation) {
  // ad_{Ad_T X} = Ad_T ad_X Ad_T⁻¹.
  Sampler s(47);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 T = s.pose();
    const Vec6 X = s.vec6(), Y = s.vec6();
    EXPECT_LE(maxAbs(ad(Ad(T, X), Y) - Ad(T, ad(X, AdInv(T, Y)))), 1e-12);
  }
}

// ---------------------------------------------------------------------------------------
// Duals: wrenches and the power pairing
// ---------------------------------------------------------------------------------------

TEST(SE3Duals, PowerPairingIsInvariantUnderChangeOfFrame) {
  // <F, Ad_T V> = <Ad*_T F, V>, <F, Ad_T⁻¹ V> = <Ad*_T⁻¹ F, V>, <F, ad_X V> = <ad*_X F, V>;
  // so a wrench and a twist carried to another frame together give the same power.
  Sampler s(51);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 T = s.pose();
    const Vec6 V = s.vec6(), X = s.vec6(), F = s.vec6();
    const double scale = 1e-13 * (1 + F.norm() * V.norm() * (1 + T.p.norm()));
    EXPECT_NEAR(F.dot(Ad(T, V)), dAd(T, F).dot(V), scale);
    EXPECT_NEAR(F.dot(AdInv(T, V)), dAdInv(T, F).dot(V), scale);
    EXPECT_NEAR(F.dot(ad(X, V)), dad(X, F).dot(V), scale * (1 + X.norm()));
    EXPECT_NEAR(dAdInv(T, F).dot(Ad(T, V)), F.dot(V), scale);  // F_b, V_b → F_a, V_a
    EXPECT_NEAR(dAd(T, F).dot(AdInv(T, V)), F.dot(V), scale);  // F_a, V_a → F_b, V_b
  }
}

TEST(SE3Duals, DualAdjointsAreMutualInversesAndHomomorphic) {
  Sampler s(52);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 A = s.pose(), B = s.pose();
    const Vec6 F = s.vec6();
    EXPECT_LE(maxAbs(dAd(A, dAdInv(A, F)) - F), 1e-13);
    EXPECT_LE(maxAbs(dAdInv(A, dAd(A, F)) - F), 1e-13);
    EXPECT_LE(maxAbs(dAd(A * B, F) - dAd(B, dAd(A, F))), 1e-12);  // (Ad_A Ad_B)ᵀ = Ad_Bᵀ Ad_Aᵀ
  }
}

TEST(SE3Duals, PureForceAtAPointGivesMomentPCrossF) {
  // A force f applied at the origin of b (located at p in a) has moment p × f about a.
  Sampler s(53);
  for (int i = 0; i < 100; ++i) {
    const SE3 T = s.pose();
    Vec6 Fb = Vec6::Zero();
    Fb.tail<3>() = s.vec3();
    const Vec6 Fa = dAdInv(T, Fb);
    EXPECT_LE(maxAbs(Fa.tail<3>() - T.R * Fb.tail<3>()), 1e-14);
    EXPECT_LE(maxAbs(Fa.head<3>() - T.p.cross(T.R * Fb.tail<3>())), 1e-13);
  }
}

// ---------------------------------------------------------------------------------------
// Generalized inertia
// ---------------------------------------------------------------------------------------

double kineticEnergy(const Mat6& J, const Vec6& V) { return 0.5 * V.dot(J * V); }

TEST(SpatialInertia, KineticEnergyEqualsCentreOfMassForm) {
  // ½VᵀJV = ½m|v_c|² + ½ωᵀI_cω, v_c = v + ω × r the velocity of the com (all in link axes).
  Sampler s(61);
  for (int i = 0; i < kSamples; ++i) {
    const RigidInertia b = s.body();
    const Vec6 V = s.vec6();
    const Vec3 w = V.head<3>(), vc = V.tail<3>() + w.cross(b.com);
    const double ke = 0.5 * b.mass * vc.squaredNorm() + 0.5 * w.dot(b.I_com * w);
    EXPECT_NEAR(kineticEnergy(spatialInertia(b), V), ke, 1e-13 * (1 + ke));
  }
}

TEST(SpatialInertia, MomentumIsMassTimesComVelocityAndAngularMomentumAboutOrigin) {
  // P = J V = (I_c ω + r × m v_c, m v_c).
  Sampler s(62);
  for (int i = 0; i < kSamples; ++i) {
    const RigidInertia b = s.body();
    const Vec6 V = s.vec6();
    const Vec3 w = V.head<3>(), vc = V.tail<3>() + w.cross(b.com);
    const Vec6 P = spatialInertia(b) * V;
    EXPECT_LE(maxAbs(P.tail<3>() - b.mass * vc), 1e-12);
    EXPECT_LE(maxAbs(P.head<3>() - (b.I_com * w + b.com.cross(b.mass * vc))), 1e-12);
  }
}

TEST(SpatialInertia, IsSymmetricPositiveDefinite) {
  Sampler s(63);
  for (int i = 0; i < kSamples; ++i) {
    const Mat6 J = spatialInertia(s.body());
    EXPECT_LE(maxAbs(J - J.transpose()), 1e-15 * maxAbs(J));  // to rounding: [r][r]ᵀ is a product
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat6>(J).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(TransformInertia, KineticEnergyIsInvariantUnderChangeOfFrame) {
  // V_a = Ad_T V_b ⇒ ½V_aᵀJ_aV_a = ½V_bᵀJ_bV_b, with J_a = transformInertia(T, J_b).
  Sampler s(64);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 T = s.pose();
    const Mat6 Jb = spatialInertia(s.body());
    const Vec6 Vb = s.vec6();
    const double ke = kineticEnergy(Jb, Vb);
    EXPECT_NEAR(kineticEnergy(transformInertia(T, Jb), Ad(T, Vb)), ke, 1e-12 * (1 + ke));
  }
}

TEST(TransformInertia, MomentumTransformsAsAWrench) {
  // J_a (Ad_T V_b) = Ad*_{T⁻¹} (J_b V_b).
  Sampler s(65);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 T = s.pose();
    const Mat6 Jb = spatialInertia(s.body());
    const Vec6 Vb = s.vec6();
    EXPECT_LE(maxAbs(transformInertia(T, Jb) * Ad(T, Vb) - dAdInv(T, Jb * Vb)), 1e-11);
  }
}

TEST(TransformInertia, MovingABodyEqualsBuildingItWithMovedComAndRotatedTensor) {
  // transformInertia(T, J(m, r, I_c)) = J(m, R r + p, R I_c Rᵀ).
  Sampler s(66);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 T = s.pose();
    const RigidInertia b = s.body();
    RigidInertia moved = b;
    moved.com = T.act(b.com);
    moved.I_com = T.R * b.I_com * T.R.transpose();
    const Mat6 Ja = spatialInertia(moved);
    EXPECT_LE(maxAbs(transformInertia(T, spatialInertia(b)) - Ja), 1e-13 * maxAbs(Ja));
  }
}

TEST(TransformInertia, ComposesLikeThePoses) {
  Sampler s(67);
  for (int i = 0; i < kSamples; ++i) {
    const SE3 A = s.pose(), B = s.pose();
    const Mat6 J = spatialInertia(s.body());
    const Mat6 J2 = transformInertia(A * B, J);
    EXPECT_LE(maxAbs(J2 - transformInertia(A, transformInertia(B, J))), 1e-13 * maxAbs(J2));
    EXPECT_LE(maxAbs(transformInertia(SE3::Identity(), J) - J), 1e-15 * maxAbs(J));
  }
}

// ---------------------------------------------------------------------------------------
// Physical validity of inertial parameters
// ---------------------------------------------------------------------------------------

RigidInertia diagonalBody(double m, double ixx, double iyy, double izz) {
  RigidInertia b;
  b.mass = m;
  b.I_com = Vec3(ixx, iyy, izz).asDiagonal();
  return b;
}

void expectProblemContains(const RigidInertia& b, const std::string& phrase) {
  const std::string msg = inertiaProblem(b);
  EXPECT_NE(msg.find(phrase), std::string::npos) << "message: \"" << msg << "\", expected \"" << phrase << "\"";
}

TEST(InertiaProblem, AcceptsPhysicalBodies) {
  Sampler s(71);
  for (int i = 0; i < kSamples; ++i) EXPECT_EQ(inertiaProblem(s.body()), "");
  // Solid box 0.2 × 0.3 × 0.4 m of 2 kg; a thin plate, on the triangle equality Izz = Ixx + Iyy.
  const double m = 2.0, x = 0.2, y = 0.3, z = 0.4;
  EXPECT_EQ(inertiaProblem(diagonalBody(m, m * (y * y + z * z) / 12, m * (x * x + z * z) / 12, m * (x * x + y * y) / 12)),
            "");
  EXPECT_EQ(inertiaProblem(diagonalBody(1.0, 0.01, 0.02, 0.03)), "");
  // PUMA 560 link 2 (Armstrong, Khatib, Burdick 1986): 17.4 kg, Ixx .130 Iyy .524 Izz .539.
  EXPECT_EQ(inertiaProblem(diagonalBody(17.4, 0.130, 0.524, 0.539)), "");
}

TEST(InertiaProblem, RejectsZeroNegativeOrNonFiniteMass) {
  for (double m : {0.0, -1.0, -1e-12, std::nan(""), HUGE_VAL}) {
    expectProblemContains(diagonalBody(m, 1, 1, 1), "mass must be positive");
  }
}

TEST(InertiaProblem, RejectsANonSymmetricTensor) {
  RigidInertia b = diagonalBody(1.0, 1, 1, 1);
  b.I_com(0, 1) = 0.1;
  expectProblemContains(b, "not symmetric");
}

TEST(InertiaProblem, RejectsANonFiniteTensor) {
  RigidInertia b = diagonalBody(1.0, 1, 1, 1);
  b.I_com(2, 2) = std::nan("");
  expectProblemContains(b, "non-finite");
}

TEST(InertiaProblem, RejectsANonPositiveDefiniteTensor) {
  expectProblemContains(diagonalBody(1.0, 1, 1, -0.5), "not positive definite");
  expectProblemContains(diagonalBody(1.0, 0, 0, 0), "not positive definite");
  expectProblemContains(diagonalBody(1.0, 1, 1, 0), "not positive definite");  // a point-mass line
  // Indefinite but with a positive diagonal: only the eigenvalues tell.
  RigidInertia b = diagonalBody(1.0, 1, 1, 1);
  b.I_com(0, 1) = b.I_com(1, 0) = 2.0;
  expectProblemContains(b, "not positive definite");
}

TEST(InertiaProblem, RejectsTriangleInequalityViolation) {
  // PUMA 560 link 3 as published: Ixx .066, Iyy .086, Izz .0125; .086 > .066 + .0125.
  expectProblemContains(diagonalBody(4.8, 0.066, 0.086, 0.0125), "triangle inequality");
  // The same tensor in rotated axes: the test is on principal moments.
  Sampler s(72);
  for (int i = 0; i < 100; ++i) {
    RigidInertia b = diagonalBody(4.8, 0.066, 0.086, 0.0125);
    const Mat3 R = s.rotation();
    b.I_com = R * b.I_com * R.transpose();
    b.I_com = 0.5 * (b.I_com + b.I_com.transpose()).eval();
    expectProblemContains(b, "triangle inequality");
  }
  expectProblemContains(diagonalBody(1.0, 0.01, 0.02, 0.0301), "triangle inequality");
}

// ---------------------------------------------------------------------------------------
// Roll, pitch, yaw
// ---------------------------------------------------------------------------------------

Mat3 Rx(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

TEST(Rpy, RotationFromRpyIsYawPitchRollAboutFixedAxes) {
  Sampler s(81);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 rpy(s.uniform(-kPi, kPi), s.uniform(-kPi, kPi), s.uniform(-kPi, kPi));
    EXPECT_LE(maxAbs(rotationFromRpy(rpy) - Rz(rpy.z()) * Ry(rpy.y()) * Rx(rpy.x())), 4e-15);
  }
  EXPECT_LE(maxAbs(rotationFromRpy(Vec3(0, 0, kPi / 2)) * Vec3::UnitX() - Vec3::UnitY()), 1e-15);
  EXPECT_TRUE(poseFromXyzRpy(Vec3(1, 2, 3), Vec3(0.1, 0.2, 0.3))
                  .isApprox(SE3(rotationFromRpy(Vec3(0.1, 0.2, 0.3)), Vec3(1, 2, 3)), 0.0));
}

TEST(Rpy, RpyFromRotationInvertsRotationFromRpyForPitchInsideHalfPi) {
  // Away from gimbal lock the angles come back; their conditioning is ~eps/cos(pitch).
  Sampler s(82);
  for (int i = 0; i < 10 * kSamples; ++i) {
    const Vec3 rpy(s.uniform(-kPi, kPi), s.uniform(-kPi / 2 + 1e-3, kPi / 2 - 1e-3), s.uniform(-kPi, kPi));
    EXPECT_LE(maxAbs(rpyFromRotation(rotationFromRpy(rpy)) - rpy), 1e-12) << rpy.transpose();
  }
}

TEST(Rpy, RotationFromRpyOfRpyFromRotationReproducesEveryRotation) {
  // For every R, including gimbal lock (pitch ±π/2, e.g. "90deg" in a scene file), where only
  // roll ∓ yaw is defined: the returned angles must rebuild R, with pitch in [−π/2, π/2].
  Sampler s(83);
  std::vector<Mat3> Rs;
  for (int i = 0; i < 10 * kSamples; ++i) Rs.push_back(s.rotation());
  for (double p : {kPi / 2, -kPi / 2, 90.0 * kPi / 180.0, kPi / 2 - 1e-12, kPi / 2 - 1e-9, -kPi / 2 + 1e-9, kPi / 2 - 1e-6}) {
    for (int i = 0; i < 200; ++i) Rs.push_back(rotationFromRpy(Vec3(s.uniform(-kPi, kPi), p, s.uniform(-kPi, kPi))));
  }
  Mat3 lock;  // exactly Ry(π/2): R00 = R10 = 0
  lock << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  Rs.push_back(lock);
  Rs.push_back(lock.transpose());
  for (const Mat3& R : Rs) {
    const Vec3 rpy = rpyFromRotation(R);
    EXPECT_LE(std::abs(rpy.y()), kPi / 2);
    EXPECT_LE(maxAbs(rotationFromRpy(rpy) - R), 1e-14) << rpy.transpose();
  }
}

TEST(Rpy, GimbalLockPutsTheCombinedAngleInRoll) {
  // At pitch +π/2 only roll − yaw is defined, at −π/2 only roll + yaw; yaw is reported as 0.
  const Vec3 up = rpyFromRotation(rotationFromRpy(Vec3(0.3, kPi / 2, 0.7)));
  EXPECT_NEAR(up.x(), 0.3 - 0.7, 1e-12);
  EXPECT_NEAR(up.y(), kPi / 2, 1e-12);
  EXPECT_EQ(up.z(), 0.0);
  const Vec3 down = rpyFromRotation(rotationFromRpy(Vec3(0.3, -kPi / 2, 0.7)));
  EXPECT_NEAR(down.x(), 0.3 + 0.7, 1e-12);
  EXPECT_NEAR(down.y(), -kPi / 2, 1e-12);
  EXPECT_EQ(down.z(), 0.0);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

TEST(ExpUnitScrew, EqualsTheGeneralExponentialForRevolutePrismaticAndScrewJoints) {
  std::mt19937 gen(2024);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 w = Vec3(n(gen), n(gen), n(gen)).normalized();
    const Vec3 point(n(gen), n(gen), n(gen));
    const double pitch = trial % 3 == 0 ? 0.0 : 0.1 * n(gen);
    Vec6 S;
    if (trial % 5 == 4) {
      S << Vec3::Zero(), w;  // prismatic
    } else {
      S << w, -w.cross(point) + pitch * w;  // revolute (pitch 0) or screw through `point`
    }
    const double q = 4.0 * n(gen);
    EXPECT_TRUE(expUnitScrew(S, q).isApprox(expSE3(S * q), 1e-13 * (1.0 + point.norm() * std::abs(q))));
  }
}

}  // namespace
}  // namespace rs
