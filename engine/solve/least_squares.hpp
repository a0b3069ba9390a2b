// A rank-revealing, minimum-norm least-squares solve x = A⁺ b whose storage is allocated once.
//
// A P = Q [T 0; 0 0] Z (Eigen's CompleteOrthogonalDecomposition: column-pivoted Householder QR,
// then Householder reflections from the right that zero R₁₂), so that
//   x = P Zᵀ [T⁻¹ (Qᵀ b)_{1..r}; 0],      r the numerical rank,
// is the least-squares solution of A x ≈ b of least norm, without forming A⁺. Eigen's own
// solve() allocates temporaries on every call; this one applies the same reflections in place
// on preallocated vectors, so factor() and solve() allocate nothing once sized.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>

#include <algorithm>

namespace rs {

/// x = A⁺ b by a complete orthogonal decomposition, allocation-free after resize().
class MinNormLeastSquares {
 public:
  using Matrix = Eigen::MatrixXd;
  using Vector = Eigen::VectorXd;

  MinNormLeastSquares() = default;
  /// Sized for rows × cols matrices; singular values below `threshold` times the largest count as zero.
  MinNormLeastSquares(Eigen::Index rows, Eigen::Index cols, double threshold = 1e-10) { resize(rows, cols, threshold); }

  /// Allocates the storage for rows × cols matrices.
  void resize(Eigen::Index rows, Eigen::Index cols, double threshold = 1e-10) {
    cod_ = Eigen::CompleteOrthogonalDecomposition<Matrix>(rows, cols);
    cod_.setThreshold(threshold);
    qtb_.setZero(rows);
    y_.setZero(cols);
    work_.setZero(std::max<Eigen::Index>(1, std::max(rows, cols)));
    rows_ = rows;
    cols_ = cols;
  }

  /// Factors A (rows × cols as sized). Allocation-free.
  void factor(const Matrix& A) {
    if (rows_ > 0 && cols_ > 0) cod_.compute(A);
  }

  /// Numerical rank of the last factored matrix.
  Eigen::Index rank() const { return cols_ == 0 || rows_ == 0 ? 0 : cod_.rank(); }

  /// x = A⁺ b for the last factored A; b has `rows` entries, x gets `cols`. Allocation-free
  /// when x is already sized (b and x may be blocks of larger vectors).
  template <typename Rhs, typename Dst>
  void solve(const Eigen::MatrixBase<Rhs>& b, Eigen::MatrixBase<Dst>& x) {
    const Eigen::Index r = rank();
    if (r == 0) {
      x.setZero();
      return;
    }
    const Matrix& qtz = cod_.matrixQTZ();
    // The loops' systems are a few rows and columns (the HR120's: 6 × 3 to 6 × 8), where Eigen's
    // block-expression reflections and triangular solve cost several times their arithmetic: the
    // two steps below run as plain loops on the factors.
    // c = Qᵀ b: the first r Householder reflections of the QR step, H_k = 1 − τ_k v_k v_kᵀ with
    // v_k = (0, …, 0, 1, qtz(k+1.., k)).
    for (Eigen::Index i = 0; i < rows_; ++i) qtb_[i] = b[i];
    const auto& h = cod_.hCoeffs();
    const double* const f = qtz.data();
    const Eigen::Index ld = qtz.outerStride();
    double* const c = qtb_.data();
    for (Eigen::Index k = 0; k < r; ++k) {
      const double* v = f + k * ld;
      double s = c[k];
      for (Eigen::Index i = k + 1; i < rows_; ++i) s += v[i] * c[i];
      s *= h(k);
      c[k] -= s;
      for (Eigen::Index i = k + 1; i < rows_; ++i) c[i] -= s * v[i];
    }
    // T y₁ = c₁ (T upper triangular, r × r, in qtz's upper triangle) by back substitution, y₂ = 0.
    double* const y = y_.data();
    for (Eigen::Index i = r - 1; i >= 0; --i) {
      double t = c[i];
      for (Eigen::Index j = i + 1; j < r; ++j) t -= f[i + j * ld] * y[j];
      y[i] = t / f[i + i * ld];
    }
    if (r < cols_) {
      y_.tail(cols_ - r).setZero();
      // y ← Zᵀ y (Eigen's applyZAdjointOnTheLeftInPlace, with our workspace).
      const auto& z = cod_.zCoeffs();
      for (Eigen::Index k = 0; k < r; ++k) {
        if (k != r - 1) std::swap(y_(k), y_(r - 1));
        y_.segment(r - 1, cols_ - r + 1)
            .applyHouseholderOnTheLeft(qtz.row(k).tail(cols_ - r).transpose(), z(k), work_.data());
        if (k != r - 1) std::swap(y_(k), y_(r - 1));
      }
    }
    // x = P y: undo the column pivoting.
    const auto& perm = cod_.colsPermutation().indices();
    for (Eigen::Index i = 0; i < cols_; ++i) x(perm(i)) = y_(i);
  }

 private:
  Eigen::CompleteOrthogonalDecomposition<Matrix> cod_;
  Vector qtb_, y_, work_;
  Eigen::Index rows_ = 0, cols_ = 0;
};

}  // namespace rs
