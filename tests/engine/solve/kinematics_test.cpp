// Forward kinematics and frame Jacobians of the PUMA 560 (scenes/puma560.yaml), checked
// against references that share no code with the engine's product of exponentials:
//   - an independent standard-DH chain typed in from the published table (Armstrong, Khatib &
//     Burdick 1986, as in Corke's Robotics Toolbox Puma560): T_{i-1,i} = Rz Tz Tx Rx as plain
//     4×4 products;
//   - central finite differences of that DH pose for the body and space Jacobians;
//   - the adjoint identity J_space = Ad_T J_body.
#include "engine/format/model.hpp"
#include "engine/lie/se3.hpp"
#include "engine/model/graph.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/kinematics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <iomanip>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <string>

namespace {

using rs::Mat4;
using rs::Mat6X;
using rs::SE3;
using rs::Vec6;
using rs::VecX;

constexpr double kPi = std::numbers::pi;
constexpr int kJoints = 6;
constexpr int kSamples = 1000;

// ---- The published table, typed in (REFERENCES.md), independent of the scene file --------
constexpr std::array<double, kJoints> kD = {0.67183, 0.0, 0.15005, 0.4318, 0.0, 0.0};
constexpr std::array<double, kJoints> kA = {0.0, 0.4318, 0.0203, 0.0, 0.0, 0.0};
constexpr std::array<double, kJoints> kAlpha = {kPi / 2, 0.0, -kPi / 2, kPi / 2, -kPi / 2, 0.0};
constexpr std::array<double, kJoints> kLimitDeg = {160, 110, 135, 266, 100, 266};

Mat4 rotZ(double t) {
  Mat4 M = Mat4::Identity();
  M(0, 0) = std::cos(t);
  M(0, 1) = -std::sin(t);
  M(1, 0) = std::sin(t);
  M(1, 1) = std::cos(t);
  return M;
}
Mat4 rotX(double t) {
  Mat4 M = Mat4::Identity();
  M(1, 1) = std::cos(t);
  M(1, 2) = -std::sin(t);
  M(2, 1) = std::sin(t);
  M(2, 2) = std::cos(t);
  return M;
}
Mat4 transZ(double d) {
  Mat4 M = Mat4::Identity();
  M(2, 3) = d;
  return M;
}
Mat4 transX(double a) {
  Mat4 M = Mat4::Identity();
  M(0, 3) = a;
  return M;
}

/// T_0k by standard DH, k = 0..6 (k = 0: identity), for DH joint angles theta.
Mat4 dhPose(const std::array<double, kJoints>& theta, int k) {
  Mat4 T = Mat4::Identity();
  for (int i = 0; i < k; ++i) T = T * rotZ(theta[i]) * transZ(kD[i]) * transX(kA[i]) * rotX(kAlpha[i]);
  return T;
}

/// "L3", "j2", ...: built by appending (GCC 12 gives a false -Wrestrict on "L" + to_string).
std::string numbered(const char* prefix, int k) {
  std::string name(prefix);
  name += std::to_string(k);
  return name;
}

/// A small error in scientific notation, for RecordProperty.
std::string sci(double x) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << x;
  return out.str();
}

SE3 toSE3(const Mat4& M) { return SE3(M.topLeftCorner<3, 3>(), M.topRightCorner<3, 1>()); }

double maxAbsDiff(const Mat4& A, const Mat4& B) { return (A - B).cwiseAbs().maxCoeff(); }

// ---- The scene, loaded once ----------------------------------------------------------------
struct Puma {
  rs::Model model;
  std::array<int, kJoints> coord{};  // coordinate of DH joint i ("j1".."j6")
};

const Puma& puma() {
  static const std::unique_ptr<Puma> loaded = [] {
    auto p = std::make_unique<Puma>();
    const rs::Scene scene = rs::loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/puma560.yaml");
    p->model = rs::compile(rs::flatten(scene));
    for (int i = 0; i < kJoints; ++i) p->coord[i] = p->model.findCoordinate(numbered("j", i + 1));
    return p;
  }();
  return *loaded;
}

/// Uniformly random DH angles within the published limits.
std::array<double, kJoints> randomTheta(std::mt19937_64& rng) {
  std::array<double, kJoints> theta{};
  for (int i = 0; i < kJoints; ++i) {
    const double lim = kLimitDeg[i] * kPi / 180.0;
    theta[i] = std::uniform_real_distribution<double>(-lim, lim)(rng);
  }
  return theta;
}

/// The model's coordinate vector for DH angles theta.
VecX toModelQ(const Puma& p, const std::array<double, kJoints>& theta) {
  VecX q = VecX::Zero(p.model.nq);
  for (int i = 0; i < kJoints; ++i) q[p.coord[i]] = theta[i];
  return q;
}

int frameOrFail(const rs::Model& model, const std::string& name) {
  const int f = model.findFrame(name);
  EXPECT_GE(f, 0) << "no frame named " << name;
  return f;
}

class PumaKinematics : public ::testing::Test {
 protected:
  void SetUp() override {
    try {
      loaded_ = &puma();
    } catch (const std::exception& e) {  // SceneError: every diagnostic, file:line:col
      FAIL() << "scenes/puma560.yaml did not load and compile:\n" << e.what();
    }
    for (int i = 0; i < kJoints; ++i) ASSERT_GE(p().coord[i], 0) << "no coordinate j" << i + 1;
  }
  const Puma& p() const { return *loaded_; }

 private:
  const Puma* loaded_ = nullptr;
};

// ---- Structure -----------------------------------------------------------------------------

TEST_F(PumaKinematics, PumaIsAnOpenChainOfSixRevoluteJoints) {
  EXPECT_EQ(p().model.nq, kJoints);
  EXPECT_EQ(p().model.ncut, 0);
  EXPECT_EQ(p().model.dof, kJoints);
  for (int i = 0; i < kJoints; ++i) EXPECT_EQ(p().model.q_type[p().coord[i]], rs::JointType::Revolute);
}

TEST_F(PumaKinematics, JointLimitsAreThePublishedSymmetricRanges) {
  for (int i = 0; i < kJoints; ++i) {
    const double lim = kLimitDeg[i] * kPi / 180.0;
    EXPECT_NEAR(p().model.q_lower[p().coord[i]], -lim, 1e-12) << "j" << i + 1;
    EXPECT_NEAR(p().model.q_upper[p().coord[i]], lim, 1e-12) << "j" << i + 1;
  }
}

// ---- Forward kinematics --------------------------------------------------------------------

TEST_F(PumaKinematics, EveryLinkFrameIsItsStandardDhFrame) {
  std::array<int, kJoints + 1> frame{};
  for (int k = 1; k <= kJoints; ++k) frame[k] = frameOrFail(p().model, numbered("L", k));
  for (int k = 1; k <= kJoints; ++k) ASSERT_GE(frame[k], 0);

  rs::Data data(p().model);
  std::mt19937_64 rng(560);
  double worst = 0.0;
  for (int s = 0; s < kSamples; ++s) {
    const auto theta = randomTheta(rng);
    rs::forwardKinematics(p().model, data, toModelQ(p(), theta));
    for (int k = 1; k <= kJoints; ++k) {
      const Mat4 expected = dhPose(theta, k);
      const double err = maxAbsDiff(rs::framePose(p().model, data, frame[k]).matrix(), expected);
      worst = std::max(worst, err);
      ASSERT_LE(err, 1e-12) << "frame L" << k << " at sample " << s;
    }
  }
  RecordProperty("worst_fk_error", sci(worst));
}

TEST_F(PumaKinematics, ToolFrameIsTheFlangeAtTheOriginOfFrameSix) {
  const int tool = frameOrFail(p().model, "L6.tool");
  const int l6 = frameOrFail(p().model, "L6");
  ASSERT_GE(tool, 0);
  ASSERT_GE(l6, 0);
  rs::Data data(p().model);
  std::mt19937_64 rng(6);
  for (int s = 0; s < 100; ++s) {
    const auto theta = randomTheta(rng);
    rs::forwardKinematics(p().model, data, toModelQ(p(), theta));
    EXPECT_LE(maxAbsDiff(rs::framePose(p().model, data, tool).matrix(), dhPose(theta, 6)), 1e-12);
    EXPECT_TRUE(rs::framePose(p().model, data, tool).isApprox(rs::framePose(p().model, data, l6), 1e-15));
  }
}

TEST_F(PumaKinematics, AtZeroTheFlangeIsAtA2PlusA3AheadMinusD3AsideAndD1PlusD4Up) {
  // All θ = 0: the arm stretched along base x; frame 6 parallel to the base frame.
  const int tool = frameOrFail(p().model, "L6.tool");
  ASSERT_GE(tool, 0);
  rs::Data data(p().model);
  rs::forwardKinematics(p().model, data, VecX::Zero(p().model.nq));
  const SE3 T = rs::framePose(p().model, data, tool);
  EXPECT_TRUE(T.isApprox(SE3::Translation(rs::Vec3(0.4318 + 0.0203, -0.15005, 0.67183 + 0.4318)), 1e-12))
      << "R =\n" << T.R << "\np = " << T.p.transpose();
}

// ---- Jacobians -----------------------------------------------------------------------------

constexpr double kStep = 1e-6;      // finite-difference step [rad]
constexpr double kJacTol = 1e-7;    // central difference: O(h²) truncation, O(ε/h) rounding

TEST_F(PumaKinematics, BodyJacobianColumnsAreToolTwistsPerUnitJointRateInToolAxes) {
  const int tool = frameOrFail(p().model, "L6.tool");
  ASSERT_GE(tool, 0);
  rs::Data data(p().model);
  Mat6X J = Mat6X::Zero(6, p().model.nq);
  std::mt19937_64 rng(1986);
  double worst = 0.0;
  for (int s = 0; s < kSamples; ++s) {
    const auto theta = randomTheta(rng);
    rs::forwardKinematics(p().model, data, toModelQ(p(), theta));
    rs::frameJacobianBody(p().model, data, tool, J);
    ASSERT_EQ(J.cols(), p().model.nq);
    const SE3 T = toSE3(dhPose(theta, 6));
    for (int i = 0; i < kJoints; ++i) {
      auto plus = theta, minus = theta;
      plus[i] += kStep;
      minus[i] -= kStep;
      // body twist: [V_b] = T⁻¹ Ṫ
      const Vec6 fd = (rs::logSE3(T.inverseTimes(toSE3(dhPose(plus, 6)))) -
                       rs::logSE3(T.inverseTimes(toSE3(dhPose(minus, 6))))) /
                      (2.0 * kStep);
      const double err = (J.col(p().coord[i]) - fd).cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      ASSERT_LE(err, kJacTol) << "column j" << i + 1 << " at sample " << s << "\nJ_b col = "
                              << J.col(p().coord[i]).transpose() << "\nfd      = " << fd.transpose();
    }
  }
  RecordProperty("worst_body_jacobian_error", sci(worst));
}

TEST_F(PumaKinematics, SpaceJacobianColumnsAreToolTwistsPerUnitJointRateInBaseAxes) {
  const int tool = frameOrFail(p().model, "L6.tool");
  ASSERT_GE(tool, 0);
  rs::Data data(p().model);
  Mat6X J = Mat6X::Zero(6, p().model.nq);
  std::mt19937_64 rng(1995);
  double worst = 0.0;
  for (int s = 0; s < kSamples; ++s) {
    const auto theta = randomTheta(rng);
    rs::forwardKinematics(p().model, data, toModelQ(p(), theta));
    rs::frameJacobianSpace(p().model, data, tool, J);
    ASSERT_EQ(J.cols(), p().model.nq);
    const SE3 Tinv = toSE3(dhPose(theta, 6)).inverse();
    for (int i = 0; i < kJoints; ++i) {
      auto plus = theta, minus = theta;
      plus[i] += kStep;
      minus[i] -= kStep;
      // space twist: [V_s] = Ṫ T⁻¹
      const Vec6 fd = (rs::logSE3(toSE3(dhPose(plus, 6)) * Tinv) - rs::logSE3(toSE3(dhPose(minus, 6)) * Tinv)) /
                      (2.0 * kStep);
      const double err = (J.col(p().coord[i]) - fd).cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      ASSERT_LE(err, kJacTol) << "column j" << i + 1 << " at sample " << s << "\nJ_s col = "
                              << J.col(p().coord[i]).transpose() << "\nfd      = " << fd.transpose();
    }
  }
  RecordProperty("worst_space_jacobian_error", sci(worst));
}

TEST_F(PumaKinematics, SpaceJacobianIsTheBodyJacobianCarriedToTheBaseByTheToolPoseAdjoint) {
  const int tool = frameOrFail(p().model, "L6.tool");
  ASSERT_GE(tool, 0);
  rs::Data data(p().model);
  Mat6X Jb = Mat6X::Zero(6, p().model.nq);
  Mat6X Js = Mat6X::Zero(6, p().model.nq);
  std::mt19937_64 rng(2017);
  for (int s = 0; s < kSamples; ++s) {
    const auto theta = randomTheta(rng);
    rs::forwardKinematics(p().model, data, toModelQ(p(), theta));
    rs::frameJacobianBody(p().model, data, tool, Jb);
    rs::frameJacobianSpace(p().model, data, tool, Js);
    const Mat6X AdJb = rs::adjointMatrix(rs::framePose(p().model, data, tool)) * Jb;
    ASSERT_LE((Js - AdJb).cwiseAbs().maxCoeff(), 1e-12) << "sample " << s << "\nJ_s =\n"
                                                        << Js << "\nAd_T J_b =\n" << AdJb;
  }
}

TEST_F(PumaKinematics, FirstJointTurnsTheWholeArmAboutTheBaseVerticalThroughTheOrigin) {
  // Joint 1's space screw is (ω, v) = (z, 0) at every configuration: it is fixed in the base.
  const int tool = frameOrFail(p().model, "L6.tool");
  ASSERT_GE(tool, 0);
  rs::Data data(p().model);
  Mat6X J = Mat6X::Zero(6, p().model.nq);
  std::mt19937_64 rng(1);
  Vec6 expected;
  expected << 0, 0, 1, 0, 0, 0;
  for (int s = 0; s < 100; ++s) {
    rs::forwardKinematics(p().model, data, toModelQ(p(), randomTheta(rng)));
    rs::frameJacobianSpace(p().model, data, tool, J);
    EXPECT_LE((J.col(p().coord[0]) - expected).cwiseAbs().maxCoeff(), 1e-12) << J.col(p().coord[0]).transpose();
  }
}

}  // namespace
