// The small pivoted LU against Eigen's PartialPivLU and against the equations it solves.
#include "engine/solve/small_lu.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cstdlib>

namespace rs {
namespace {

TEST(SmallLu, SolvesAxEqualsBAndItsTransposeAsEigensPartialPivLuDoes) {
  std::srand(11);
  for (int trial = 0; trial < 64; ++trial) {
    const int n = 1 + trial % 8;
    // A well-conditioned matrix, and every fourth one with a zero leading entry so that rows are exchanged.
    Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n) + 2.0 * Eigen::MatrixXd::Identity(n, n);
    if (trial % 4 == 0 && n > 1) A(0, 0) = 0.0;
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    SmallLu lu(n);
    lu.compute(A);
    Eigen::VectorXd work(n), x = b, y = b;
    lu.solveInPlace(x, work);
    lu.solveTransposeInPlace(y, work);
    const Eigen::PartialPivLU<Eigen::MatrixXd> reference(A);
    EXPECT_LT((A * x - b).norm(), 1e-13 * b.norm()) << "trial " << trial;
    EXPECT_LT((A.transpose() * y - b).norm(), 1e-13 * b.norm()) << "trial " << trial;
    EXPECT_LT((x - reference.solve(b)).norm(), 1e-12 * x.norm()) << "trial " << trial;
    EXPECT_LT((y - Eigen::MatrixXd(A.transpose()).partialPivLu().solve(b)).norm(), 1e-12 * y.norm()) << "trial " << trial;
  }
}

TEST(SmallLu, ASingularMatrixShowsAZeroPivot) {
  Eigen::MatrixXd A(3, 3);
  A << 1, 2, 3, 2, 4, 6, 0, 1, 1;  // row 2 = 2 × row 1
  SmallLu lu(3);
  lu.compute(A);
  const auto pivots = lu.pivots().cwiseAbs();
  EXPECT_LT(pivots.minCoeff(), 1e-12 * pivots.maxCoeff());
}

}  // namespace
}  // namespace rs
