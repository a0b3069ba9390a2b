// Closed loops: dependent coordinates against the closed-form four-bar, Γ and γ against
// finite differences, degrees of freedom from the rank of the constraint Jacobian.
#include "engine/solve/loops.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rs {
namespace {

Model loadModel(const std::string& name, const LevelOverrides& levels = {}) {
  return compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name), levels));
}

double wrapped(double angle) { return std::remainder(angle, 2.0 * M_PI); }

// The four-bar of scenes/fourbar.yaml: ground d, crank a, coupler b, rocker c.
constexpr double d = 0.40, a = 0.10, b = 0.35, c = 0.30;

/// Absolute coupler and rocker angles (θ3, θ4) for crank angle θ2 on the open circuit, by
/// triangle geometry: C is at distance c from D and b from B, on the upper side.
void fourbarClosedForm(double t2, double& t3, double& t4) {
  const double bx = a * std::cos(t2), by = a * std::sin(t2);
  const double f = std::hypot(d - bx, by);                          // |BD|
  const double phi = std::atan2(by, bx - d);                        // direction D→B
  const double psi = std::acos((c * c + f * f - b * b) / (2 * c * f));  // angle BDC
  t4 = phi - psi;
  t3 = std::atan2(c * std::sin(t4) - by, d + c * std::cos(t4) - bx);
}

int coordinate(const Model& m, const std::string& name) {
  const int i = m.findCoordinate(name);
  EXPECT_GE(i, 0) << name;
  return i;
}

TEST(FourBar, HasOneLoopAndOneDegreeOfFreedomFromTheRankOfAPlanarLoop) {
  const Model m = loadModel("fourbar.yaml");
  EXPECT_EQ(m.ncut, 1);
  EXPECT_EQ(m.nq, 4);
  EXPECT_EQ(m.rank, 3);  // a planar loop in space: 6 equations of rank 3
  EXPECT_EQ(m.dof, 1);
  EXPECT_EQ(m.actuated, Actuated::Exact);
  ASSERT_EQ(m.independent.size(), 1u);
  EXPECT_EQ(m.q_name[m.independent[0]], "crank");
}

TEST(FourBar, TurningTheCutJointAloneOpensTheLoopByThatAngleAndTheErrorNamesTheJoint) {
  // The cut joint's own coordinate turned by δ from a closed pose, the rest unchanged: its two
  // frames part by the rotation exp([S] δ) about the joint axis, which passes through them, so
  // the loop stays exactly δ open in angle and 0 m apart; the message names that joint.
  const Model m = loadModel("fourbar.yaml");
  ASSERT_EQ(m.ncut, 1);
  ASSERT_GE(m.cuts[0].q, 0);
  Data data(m);
  VecX q = m.q_init;
  ASSERT_TRUE(solveLoops(m, data, q).converged);
  const double delta = 0.25;
  q[m.cuts[0].q] += delta;
  loopResidual(m, data, q);
  const LoopGap gap = largestLoopGap(m, data, q);
  EXPECT_EQ(gap.loop, 0);
  EXPECT_NEAR(gap.angle, delta, 1e-12);
  EXPECT_NEAR(gap.distance, 0.0, 1e-12);
  const std::string text = describeLoopGap(m, gap);
  EXPECT_NE(text.find("joint '" + m.q_name[m.cuts[0].q] + "'"), std::string::npos) << text;
  EXPECT_NE(text.find("14.3°"), std::string::npos) << text;  // 0.25 rad
}

TEST(FourBar, DependentAnglesMatchTheClosedFormOverAFullCrankTurn) {
  const Model m = loadModel("fourbar.yaml");
  Data data(m);
  VecX q = m.q_init;
  const int crank = coordinate(m, "crank"), B = coordinate(m, "B"), C = coordinate(m, "C"), D = coordinate(m, "D");
  for (int step = 0; step <= 720; ++step) {
    const double t2 = 2.0 * M_PI * step / 720.0;
    q[crank] = t2;  // warm start: the dependent coordinates keep the last solution
    const LoopSolveResult r = solveLoops(m, data, q);
    ASSERT_TRUE(r.converged) << "crank " << t2;
    double t3, t4;
    fourbarClosedForm(t2, t3, t4);
    EXPECT_NEAR(wrapped(q[B] - (t3 - t2)), 0.0, 1e-10) << "crank " << t2;
    EXPECT_NEAR(wrapped(q[C] - (t4 - t3)), 0.0, 1e-10) << "crank " << t2;
    EXPECT_NEAR(wrapped(q[D] - t4), 0.0, 1e-10) << "crank " << t2;
  }
}

/// Solves the loops with the independent coordinates at qu, warm-started from q.
VecX closedAt(const Model& m, Data& data, VecX q, const VecX& qu) {
  for (size_t c = 0; c < m.independent.size(); ++c) q[m.independent[c]] = qu[c];
  EXPECT_TRUE(solveLoops(m, data, q, 1e-14, 100).converged);
  return q;
}

/// Γ and γ against central differences of closed configurations along q_u(t) = q_u0 + ω t + ½ α t².
void checkVelocityAndAccelerationMaps(const Model& m) {
  Data data(m);
  const int nu = static_cast<int>(m.independent.size());
  VecX qu0(nu), w(nu), alpha(nu);
  for (int c = 0; c < nu; ++c) {
    qu0[c] = m.q_init[m.independent[c]] + 0.1 * (c + 1);
    w[c] = 0.7 - 0.3 * c;
    alpha[c] = -1.1 + 0.5 * c;
  }
  const VecX q0 = closedAt(m, data, m.q_init, qu0);
  const double h = 1e-4;
  const VecX qp = closedAt(m, data, q0, qu0 + h * w + 0.5 * h * h * alpha);
  const VecX qm = closedAt(m, data, q0, qu0 - h * w + 0.5 * h * h * alpha);
  const VecX qd_fd = (qp - qm) / (2 * h);
  const VecX qdd_fd = (qp - 2 * q0 + qm) / (h * h);

  loopVelocityMap(m, data, q0);
  VecX qd = VecX::Zero(m.nq);
  for (int c = 0; c < nu; ++c) qd[m.independent[c]] = w[c];
  completeVelocity(m, data, qd);
  loopAccelerationBias(m, data, q0, qd);
  const VecX qdd_v = data.gamma * alpha + data.gamma_bias;
  for (size_t r = 0; r < m.dependent.size(); ++r) {
    const int i = m.dependent[r];
    EXPECT_NEAR(qd[i], qd_fd[i], 1e-7) << m.q_name[i];
    EXPECT_NEAR(qdd_v[r], qdd_fd[i], 2e-4 * std::max(1.0, std::abs(qdd_fd[i]))) << m.q_name[i];
  }
  // q̇ from Γ keeps every loop closed to first order: Φ_q q̇ = 0.
  loopJacobian(m, data, q0);
  EXPECT_LT((data.constraint_jacobian * qd).norm(), 1e-12);
}

TEST(FourBar, GammaAndGammaBiasMatchFiniteDifferences) { checkVelocityAndAccelerationMaps(loadModel("fourbar.yaml")); }

TEST(ParallelogramArm, GammaAndGammaBiasMatchFiniteDifferencesAtTheLowLevel) {
  checkVelocityAndAccelerationMaps(loadModel("parallelogram_arm.yaml", {{"", Level::Low}}));
}

TEST(ParallelogramArm, ElbowFollowsCrankMinusShoulderAtTheLowLevel) {
  const Model m = loadModel("parallelogram_arm.yaml", {{"", Level::Low}});
  EXPECT_EQ(m.ncut, 1);
  EXPECT_EQ(m.dof, 2);
  EXPECT_EQ(m.actuated, Actuated::Exact);
  Data data(m);
  VecX q = m.q_init;
  const int s = coordinate(m, "shoulder"), e = coordinate(m, "elbow"), k = coordinate(m, "crank");
  for (double qs : {-0.4, 0.0, 0.3}) {
    for (double qc : {-0.2, 0.4, 0.9}) {
      q[s] = qs;
      q[k] = qc;
      ASSERT_TRUE(solveLoops(m, data, q).converged);
      EXPECT_NEAR(q[e], qc - qs, 1e-10);  // parallelogram: the upper arm keeps the crank's angle
    }
  }
}

TEST(ParallelogramArm, HighLevelDropsTheTransmissionAndDrivesTheElbowDirectly) {
  const Model m = loadModel("parallelogram_arm.yaml");
  EXPECT_EQ(m.ncut, 0);
  EXPECT_EQ(m.nq, 2);
  EXPECT_EQ(m.dof, 2);
  EXPECT_GT(m.dropped_links, 0);
  EXPECT_GE(m.findCoordinate("elbow"), 0);
  EXPECT_EQ(m.findCoordinate("crank"), -1);
}

TEST(Loops, NewtonClosureConvergesQuadratically) {
  const Model m = loadModel("fourbar.yaml");
  Data data(m);
  VecX q = m.q_init;
  q[coordinate(m, "crank")] = 0.8;  // move the input: the guess is now off by tens of degrees
  std::vector<double> residuals{loopResidual(m, data, q)};
  for (int it = 0; it < 8 && residuals.back() > 1e-13; ++it) {
    solveLoops(m, data, q, 0.0, 1);
    residuals.push_back(loopResidual(m, data, q));
  }
  ASSERT_LT(residuals.back(), 1e-12);
  // Once the error is small, each step squares it: e_{k+1} ≤ C e_k² with a modest C.
  for (size_t k = 1; k + 1 < residuals.size(); ++k) {
    if (residuals[k] < 1e-2 && residuals[k + 1] > 1e-14) {
      EXPECT_LT(residuals[k + 1], 50.0 * residuals[k] * residuals[k]);
    }
  }
}

}  // namespace
}  // namespace rs
