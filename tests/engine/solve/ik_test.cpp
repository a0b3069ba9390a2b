// Inverse kinematics of the PUMA 560: convergence from near and random seeds, quadratic
// convergence near the solution, joint limits, unreachable targets.
#include "engine/solve/ik.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/kinematics.hpp"

#include <Eigen/SVD>
#include <gtest/gtest.h>

namespace rs {
namespace {

Model puma() { return compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/puma560.yaml"))); }

bool withinLimits(const Model& m, const VecX& q) {
  for (int i = 0; i < m.nq; ++i)
    if (q[i] < m.q_lower[i] || q[i] > m.q_upper[i]) return false;
  return true;
}

/// Smallest singular value of the tool's body Jacobian at q: how far q is from a singularity.
double smallestSingularValue(const Model& m, Data& data, int frame, const VecX& q) {
  forwardKinematics(m, data, q);
  frameJacobianBody(m, data, frame, data.jacobian);
  return Eigen::JacobiSVD<MatX>(data.jacobian).singularValues().minCoeff();
}

// Away from singularities (σ_min(J) ≥ 0.02 at the answer, three quarters of the joint space) Newton's quadratic convergence
// takes at most six steps from 0.05 rad per joint off; near them the quadratic region
// shrinks with σ_min and more steps are needed, but the solve still converges.
TEST(PumaIk, ConvergesWithinSixIterationsFromASeedOffByFiveHundredthsOfARadian) {
  const Model m = puma();
  Data data(m);
  const int tool = m.findFrame("L6.tool");
  ASSERT_GE(tool, 0);
  std::uint64_t rng = 7;
  int worst = 0, regular = 0, within_six = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    VecX answer(m.nq);
    randomConfiguration(m, rng, answer);
    const bool near_singular = smallestSingularValue(m, data, tool, answer) < 0.02;
    forwardKinematics(m, data, answer);
    const SE3 target = framePose(m, data, tool);
    VecX q = answer;
    for (int i = 0; i < m.nq; ++i) q[i] += (i % 2 ? -0.05 : 0.05);
    q = q.cwiseMax(m.q_lower).cwiseMin(m.q_upper);
    const IkResult r = solveIk(m, data, tool, target, q);
    if (!r.converged) {
      EXPECT_TRUE(near_singular) << "trial " << trial << " failed away from any singularity";
      continue;
    }
    EXPECT_LE(r.error_position, 1e-9);
    EXPECT_LE(r.error_rotation, 1e-9);
    within_six += r.iterations <= 6 ? 1 : 0;
    if (near_singular) continue;
    worst = std::max(worst, r.iterations);
    ++regular;
  }
  EXPECT_GT(regular, 1000);
  EXPECT_LE(worst, 6);
  EXPECT_GE(within_six, 1900);  // near singularities too, nearly every solve takes six steps or fewer
}

TEST(PumaIk, ConvergesQuadraticallyNearTheSolution) {
  const Model m = puma();
  Data data(m);
  const int tool = m.findFrame("L6.tool");
  VecX answer(m.nq);
  answer << 0.3, -0.5, 0.8, 0.4, 0.9, -0.6;
  forwardKinematics(m, data, answer);
  const SE3 target = framePose(m, data, tool);
  VecX q = answer + VecX::Constant(m.nq, 0.3);
  IkOptions options;
  options.record_history = true;
  options.tolerance_position = options.tolerance_rotation = 1e-14;
  const IkResult r = solveIk(m, data, tool, target, q, options);
  ASSERT_GE(r.history.size(), 3u);
  // The error ratio e_{k+1}/e_k² stays bounded while e_{k+1}/e_k falls towards zero.
  int quadratic_steps = 0;
  for (size_t k = 0; k + 1 < r.history.size(); ++k) {
    const double ek = r.history[k], ek1 = r.history[k + 1];
    if (ek > 1e-2 || ek1 < 1e-13) continue;
    EXPECT_LT(ek1 / (ek * ek), 20.0) << "step " << k;
    EXPECT_LT(ek1 / ek, 0.1) << "step " << k;
    ++quadratic_steps;
  }
  EXPECT_GE(quadratic_steps, 1);
}

TEST(PumaIk, ReachesNearlyEveryRandomReachableTargetFromARandomSeedWithinLimits) {
  const Model m = puma();
  Data data(m);
  const int tool = m.findFrame("L6.tool");
  std::uint64_t rng = 12345;
  IkOptions options;
  options.restarts = 50;
  const int trials = 10000;
  int solved = 0;
  for (int trial = 0; trial < trials; ++trial) {
    VecX answer(m.nq), q(m.nq);
    randomConfiguration(m, rng, answer);
    randomConfiguration(m, rng, q);
    forwardKinematics(m, data, answer);
    const SE3 target = framePose(m, data, tool);
    options.seed = rng;
    const IkResult r = solveIk(m, data, tool, target, q, options);
    if (!r.converged) continue;
    ASSERT_TRUE(withinLimits(m, q));
    // Check the reported errors against an independent forward kinematics call.
    forwardKinematics(m, data, q);
    const SE3 reached = framePose(m, data, tool);
    ASSERT_LE((reached.p - target.p).norm(), 1e-9);
    ASSERT_LE(logSO3(reached.R.transpose() * target.R).norm(), 1e-9);
    ++solved;
  }
  EXPECT_GE(solved, static_cast<int>(0.999 * trials)) << solved << " of " << trials;
}

TEST(PumaIk, ReportsFailureForATargetOutOfReach) {
  const Model m = puma();
  Data data(m);
  const int tool = m.findFrame("L6.tool");
  VecX q = VecX::Zero(m.nq);
  IkOptions options;
  options.restarts = 3;
  const IkResult r = solveIk(m, data, tool, SE3::Translation(Vec3(3.0, 0.0, 0.5)), q, options);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.error_position, 1.0);  // the PUMA reaches under one metre
  EXPECT_TRUE(withinLimits(m, q));
}

}  // namespace
}  // namespace rs
