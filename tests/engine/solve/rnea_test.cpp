// Recursive Newton–Euler against references it does not share code with: the Lagrangian
// built from kinetic and potential energy, statics through the Jacobian, and closed-chain
// dynamics by Lagrange multipliers.
#include "engine/solve/rnea.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "tests/engine/solve/lagrangian.hpp"
#include "tests/test_util.hpp"

#include <Eigen/SVD>
#include <gtest/gtest.h>

namespace rs {
namespace {

using Vec2 = Eigen::Vector2d;

Model loadModel(const std::string& name, const LevelOverrides& levels = {}) {
  return compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name), levels));
}

using test::randomVector;

TEST(PumaRnea, EqualsTheLagrangianFromKineticAndPotentialEnergyAtRandomStates) {
  const Model m = loadModel("puma560.yaml");
  Data data(m);
  std::uint64_t rng = 42;
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    VecX q(m.nq);
    randomConfiguration(m, rng, q);
    const VecX qd = randomVector(m.nq, rng, 2.0), qdd = randomVector(m.nq, rng, 5.0);
    rnea(m, data, q, qd, qdd);
    const VecX reference = testing::lagrangianTorque(m, data, q, qd, qdd);
    const double rel = (data.tau - reference).norm() / std::max(1.0, reference.norm());
    worst = std::max(worst, rel);
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(PumaRnea, AtRestGivesTheGradientOfThePotentialEnergy) {
  const Model m = loadModel("puma560.yaml");
  Data data(m);
  std::uint64_t rng = 5;
  const VecX zero = VecX::Zero(m.nq);
  for (int trial = 0; trial < 100; ++trial) {
    VecX q(m.nq);
    randomConfiguration(m, rng, q);
    rnea(m, data, q, zero, zero);
    const VecX reference = testing::lagrangianTorque(m, data, q, zero, zero);
    EXPECT_LT((data.tau - reference).norm(), 1e-8 * std::max(1.0, reference.norm()));
  }
}

TEST(PumaRnea, AStaticWrenchAtTheToolIsHeldByMinusJacobianTransposeTimesTheWrench) {
  Model m = loadModel("puma560.yaml");
  m.gravity.setZero();
  Data data(m);
  const int tool = m.findFrame("L6.tool");
  std::uint64_t rng = 9;
  const VecX zero = VecX::Zero(m.nq);
  for (int trial = 0; trial < 100; ++trial) {
    VecX q(m.nq);
    randomConfiguration(m, rng, q);
    const Vec6 F_tool = randomVector(6, rng, 20.0);  // wrench on the tool, in the tool frame
    std::vector<Vec6> f_ext(m.nlinks, Vec6::Zero());
    // The tool sits on L6 at pose P: the same wrench in L6's frame is Ad*_{P⁻¹} F.
    f_ext[m.frame_link[tool]] = dAdInv(m.frame_pose[tool], F_tool);
    rnea(m, data, q, zero, zero, &f_ext);
    forwardKinematics(m, data, q);
    frameJacobianBody(m, data, tool, data.jacobian);
    // Virtual work: τ·δq + F·(J δq) = 0 at equilibrium.
    const VecX expected = -(data.jacobian.transpose() * F_tool);
    EXPECT_LT((data.tau - expected).norm(), 1e-10 * std::max(1.0, expected.norm()));
  }
}

/// A consistent state of a closed chain: q closed, q̇ = [q̇_u; Γ q̇_u], q̈ = [q̈_u; Γ q̈_u + γ].
struct ClosedState {
  VecX q, qd, qdd;
};

ClosedState closedState(const Model& m, Data& data, std::uint64_t& rng) {
  ClosedState s{m.q_init, VecX::Zero(m.nq), VecX::Zero(m.nq)};
  const VecX du = randomVector(static_cast<int>(m.independent.size()), rng, 0.4);
  for (size_t c = 0; c < m.independent.size(); ++c) s.q[m.independent[c]] += du[c];
  EXPECT_TRUE(solveLoops(m, data, s.q, 1e-14, 100).converged);
  loopVelocityMap(m, data, s.q);
  const VecX qd_u = randomVector(static_cast<int>(m.independent.size()), rng, 2.0);
  const VecX qdd_u = randomVector(static_cast<int>(m.independent.size()), rng, 5.0);
  for (size_t c = 0; c < m.independent.size(); ++c) s.qd[m.independent[c]] = qd_u[c];
  completeVelocity(m, data, s.qd);
  loopAccelerationBias(m, data, s.q, s.qd);
  const VecX qdd_v = data.gamma * qdd_u + data.gamma_bias;
  for (size_t c = 0; c < m.independent.size(); ++c) s.qdd[m.independent[c]] = qdd_u[c];
  for (size_t r = 0; r < m.dependent.size(); ++r) s.qdd[m.dependent[r]] = qdd_v[r];
  return s;
}

/// Forward dynamics of the closed chain by Lagrange multipliers, for actuator forces τ_u:
///   [M  Φᵀ; Φ 0] [q̈; −λ] = [E_u τ_u − h; −Φ̇ q̇]
/// with M and h = C q̇ + ∂U/∂q from energy, Φ reduced to its independent rows, Φ̇ q̇ by
/// central differences of Φ along q̇. Returns q̈.
VecX lagrangeMultiplierAcceleration(const Model& m, Data& data, const ClosedState& s, const VecX& tau_u) {
  const MatX M = testing::massMatrix(m, data, s.q);
  const VecX h = testing::lagrangianTorque(m, data, s.q, s.qd, VecX::Zero(m.nq));
  forwardKinematics(m, data, s.q);
  loopJacobian(m, data, s.q);
  const MatX Phi = data.constraint_jacobian;
  const double dt = 1e-6;
  auto phiAt = [&](const VecX& q) {
    forwardKinematics(m, data, q);
    loopJacobian(m, data, q);
    return MatX(data.constraint_jacobian);
  };
  const VecX bias = (phiAt(s.q + dt * s.qd) - phiAt(s.q - dt * s.qd)) / (2 * dt) * s.qd;
  // Keep the independent rows of Φ (a planar loop gives 6 rows of rank 3).
  Eigen::JacobiSVD<MatX> svd(Phi, Eigen::ComputeFullU);
  int rank = 0;
  for (int i = 0; i < svd.singularValues().size(); ++i) rank += svd.singularValues()[i] > 1e-9 ? 1 : 0;
  const MatX U = svd.matrixU().leftCols(rank);
  const MatX Phi_r = U.transpose() * Phi;
  const VecX bias_r = U.transpose() * bias;
  const int n = m.nq;
  MatX K = MatX::Zero(n + rank, n + rank);
  K.topLeftCorner(n, n) = M;
  K.topRightCorner(n, rank) = Phi_r.transpose();
  K.bottomLeftCorner(rank, n) = Phi_r;
  VecX rhs(n + rank);
  VecX tau = VecX::Zero(n);
  for (size_t c = 0; c < m.independent.size(); ++c) tau[m.independent[c]] = tau_u[c];
  rhs.head(n) = tau - h;
  rhs.tail(rank) = -bias_r;
  // M is singular on the cut coordinate (it carries no body): solve by least squares.
  return K.completeOrthogonalDecomposition().solve(rhs).head(n);
}

void checkClosedChain(const Model& m) {
  Data data(m);
  std::uint64_t rng = 77;
  for (int trial = 0; trial < 50; ++trial) {
    const ClosedState s = closedState(m, data, rng);
    VecX tau_u;
    closedChainInverseDynamics(m, data, s.q, s.qd, s.qdd, tau_u);
    const VecX qdd = lagrangeMultiplierAcceleration(m, data, s, tau_u);
    // The actuator forces from RNEA + d'Alembert reproduce the prescribed accelerations.
    EXPECT_LT((qdd - s.qdd).norm(), 1e-6 * std::max(1.0, s.qdd.norm())) << "trial " << trial;
  }
}

TEST(ClosedChainDynamics, FourBarActuatorTorqueEqualsTheLagrangeMultiplierSolution) {
  checkClosedChain(loadModel("fourbar.yaml"));
}

TEST(ClosedChainDynamics, ParallelogramArmTorquesEqualTheLagrangeMultiplierSolution) {
  checkClosedChain(loadModel("parallelogram_arm.yaml", {{"", Level::Low}}));
}

TEST(ClosedChainDynamics, RedundantActuatorsGetTheMinimumNormTorquesThatStillProduceTheMotion) {
  const Model exact = loadModel("fourbar.yaml");
  // Drive the rocker too: two actuators for one degree of freedom.
  Model m = exact;
  const int D = m.findCoordinate("D");
  m.independent.push_back(D);
  m.dependent.erase(std::find(m.dependent.begin(), m.dependent.end(), D));
  m.actuated = Actuated::Redundant;
  Data data(m), exact_data(exact);
  std::uint64_t rng = 31;
  for (int trial = 0; trial < 20; ++trial) {
    const ClosedState s = closedState(exact, exact_data, rng);
    loopVelocityMap(m, data, s.q);
    VecX tau_u;
    closedChainInverseDynamics(m, data, s.q, s.qd, s.qdd, tau_u);
    ASSERT_EQ(tau_u.size(), 2);
    // The Lagrange-multiplier dynamics driven by both actuators reproduce the motion...
    const VecX qdd = lagrangeMultiplierAcceleration(m, data, s, tau_u);
    EXPECT_LT((qdd - s.qdd).norm(), 1e-6 * std::max(1.0, s.qdd.norm())) << "trial " << trial;
    // ...and no smaller pair does: moving along the actuators' internal fight (the pair that
    // does no work on any admissible motion, δq_u ∝ (1, dD/dcrank)) would only add norm.
    loopVelocityMap(exact, exact_data, s.q);
    const double ratio = exact_data.gamma(std::find(exact.dependent.begin(), exact.dependent.end(), D) -
                                              exact.dependent.begin(),
                                          0);
    const Vec2 fight(-ratio, 1.0);  // τ along this does no virtual work
    EXPECT_NEAR(Vec2(tau_u[0], tau_u[1]).dot(fight), 0.0, 1e-9 * std::max(1.0, tau_u.norm()));
  }
}

}  // namespace
}  // namespace rs
