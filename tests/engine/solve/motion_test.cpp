// A motion against its joints' limits: a quintic move of Δq over T peaks at 1.875 Δq/T at T/2;
// a velocity limit below that is passed first where ṡ(τ) = 30τ²(1−τ)² first exceeds it.
#include "engine/solve/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rs {
namespace {

Motion oneQuinticMove(double dq, double T) {
  Eigen::VectorXd start = Eigen::VectorXd::Zero(2), target(2);
  target << dq, 0.1;
  return Motion::fromSegments({"fast", "slow"}, start, {MotionSegment{target, T}});
}

TEST(MotionLimits, AQuinticMoveTooFastForItsJointIsFoundWithItsPeakAndFirstTime) {
  const double dq = 2.0, T = 1.0;  // peak 1.875 · 2 / 1 = 3.75 rad/s at t = 0.5 s
  JointLimits fast, slow;
  fast.velocity = 3.0;
  slow.velocity = 3.0;
  const std::vector<LimitExcess> found = limitExcesses(oneQuinticMove(dq, T), {fast, slow}, 2001);
  ASSERT_EQ(found.size(), 1u);
  const LimitExcess& e = found.front();
  EXPECT_EQ(e.joint, 0u);
  EXPECT_EQ(e.kind, LimitKind::Velocity);
  EXPECT_DOUBLE_EQ(e.limit, 3.0);
  EXPECT_NEAR(e.peak, 1.875 * dq / T, 1e-9);  // t = 0.5 is a sample
  EXPECT_NEAR(e.peak_time, 0.5, 1e-12);
  // First sample where 30τ²(1−τ)²·Δq/T > 3: τ²(1−τ)² > 0.05, τ(1−τ) > √0.05, τ > 0.2763932.
  const double tau = 0.5 - std::sqrt(0.25 - std::sqrt(0.05));
  EXPECT_GT(e.first_time, tau * T);
  EXPECT_LE(e.first_time, tau * T + T / 2000);
}

TEST(MotionLimits, PositionPastTheUpperLimitAndAMotionWithinItsLimits) {
  JointLimits fast, slow;
  fast.upper = 1.5;  // the move ends at 2.0
  const std::vector<LimitExcess> found = limitExcesses(oneQuinticMove(2.0, 1.0), {fast, slow}, 101);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found.front().kind, LimitKind::Upper);
  EXPECT_NEAR(found.front().peak, 2.0, 1e-12);
  EXPECT_NEAR(found.front().peak_time, 1.0, 1e-12);
  fast.upper = 2.0;  // reached, not passed
  fast.velocity = 3.75;
  EXPECT_TRUE(limitExcesses(oneQuinticMove(2.0, 1.0), {fast, slow}, 101).empty());
}

}  // namespace
}  // namespace rs
