// LU with partial pivoting of a small square matrix, its storage allocated once.
//
// P A = L R (L unit lower, R upper, P the row exchanges), by Gaussian elimination with the
// largest pivot of each column (Golub & Van Loan, alg. 3.4.1), then A x = b and Aᵀ x = b by
// triangular substitution. The dynamics sampler factors its 6 × 6 map of the motors' rates once a
// sample; there Eigen's PartialPivLU costs 2.3 k instructions, its general blocked code several
// times the arithmetic, and its transpose().solve() allocates. Plain loops on one column-major
// array do the same for a fraction.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <utility>

namespace rs {

/// P A = L R of an n × n matrix, allocation-free after resize().
class SmallLu {
 public:
  SmallLu() = default;
  /// Sized for n × n matrices.
  explicit SmallLu(Eigen::Index n) { resize(n); }

  /// Allocates the storage for n × n matrices.
  void resize(Eigen::Index n) {
    lu_.setZero(n, n);
    row_.setZero(n);
    n_ = n;
  }

  /// Factors A (n × n as sized). Allocation-free.
  template <typename Matrix>
  void compute(const Eigen::MatrixBase<Matrix>& A) {
    const Eigen::Index n = n_;
    double* const f = lu_.data();
    for (Eigen::Index j = 0; j < n; ++j)
      for (Eigen::Index i = 0; i < n; ++i) f[i + j * n] = A(i, j);
    for (Eigen::Index i = 0; i < n; ++i) row_[i] = static_cast<int>(i);
    for (Eigen::Index k = 0; k < n; ++k) {
      // The largest entry of column k at or below the diagonal is the pivot.
      Eigen::Index p = k;
      for (Eigen::Index i = k + 1; i < n; ++i)
        if (std::abs(f[i + k * n]) > std::abs(f[p + k * n])) p = i;
      if (p != k) {
        for (Eigen::Index j = 0; j < n; ++j) std::swap(f[k + j * n], f[p + j * n]);
        std::swap(row_[k], row_[p]);
      }
      const double pivot = f[k + k * n];
      if (pivot == 0.0) continue;  // singular: pivots() shows it
      // L's column k, then the Schur complement.
      for (Eigen::Index i = k + 1; i < n; ++i) f[i + k * n] /= pivot;
      for (Eigen::Index j = k + 1; j < n; ++j) {
        const double r = f[k + j * n];
        if (r == 0.0) continue;
        for (Eigen::Index i = k + 1; i < n; ++i) f[i + j * n] -= f[i + k * n] * r;
      }
    }
  }

  /// The diagonal of R, in order: its smallest and largest in size tell how well A is conditioned.
  auto pivots() const { return lu_.diagonal(); }

  /// x = A⁻¹ b in place (b of size n, work a scratch of size n): L R x = P b, L then R.
  template <typename Vector>
  void solveInPlace(Eigen::MatrixBase<Vector>& b, Eigen::VectorXd& work) const {
    const Eigen::Index n = n_;
    const double* const f = lu_.data();
    for (Eigen::Index i = 0; i < n; ++i) work[i] = b[row_[i]];
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < i; ++j) work[i] -= f[i + j * n] * work[j];
    for (Eigen::Index i = n - 1; i >= 0; --i) {
      for (Eigen::Index j = i + 1; j < n; ++j) work[i] -= f[i + j * n] * work[j];
      work[i] /= f[i + i * n];
    }
    for (Eigen::Index i = 0; i < n; ++i) b[i] = work[i];
  }

  /// x = A⁻ᵀ b in place (b of size n, work a scratch of size n): Aᵀ = Rᵀ Lᵀ P, so Rᵀ y = b,
  /// Lᵀ z = y, x = Pᵀ z.
  template <typename Vector>
  void solveTransposeInPlace(Eigen::MatrixBase<Vector>& b, Eigen::VectorXd& work) const {
    const Eigen::Index n = n_;
    const double* const f = lu_.data();
    for (Eigen::Index i = 0; i < n; ++i) {
      double t = b[i];
      for (Eigen::Index j = 0; j < i; ++j) t -= f[j + i * n] * work[j];
      work[i] = t / f[i + i * n];
    }
    for (Eigen::Index i = n - 1; i >= 0; --i)
      for (Eigen::Index j = i + 1; j < n; ++j) work[i] -= f[j + i * n] * work[j];
    for (Eigen::Index i = 0; i < n; ++i) b[row_[i]] = work[i];
  }

 private:
  Eigen::MatrixXd lu_;   // L below the diagonal (unit diagonal implied), R on and above it
  Eigen::VectorXi row_;  // row_[i]: the row of A that is row i of P A
  Eigen::Index n_ = 0;
};

}  // namespace rs
