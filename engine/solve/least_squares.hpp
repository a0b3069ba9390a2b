// A rank-revealing, minimum-norm least-squares solve x = A⁺ b whose storage is allocated once.
//
// A P = Q [T 0; 0 0] Z (Eigen's CompleteOrthogonalDecomposition: column-pivoted Householder QR,
// then Householder reflections from the right that zero R₁₂), so that
//   x = P Zᵀ [T⁻¹ (Qᵀ b)_{1..r}; 0],      r the numerical rank,
// is the least-squares solution of A x ≈ b of least norm, without forming A⁺. Eigen's own
// solve() allocates temporaries on every call; this one applies the same reflections in place
// on preallocated vectors, so factor() and solve() allocate nothing once sized.
// The loops' systems are a few rows and columns (the HR120's: 6 × 3 to 6 × 8), where Eigen's
// general code costs several times its arithmetic (its ColPivHouseholderQR 2.8 k instructions on
// a 6 × 3 matrix). So a matrix of full column rank, the usual case, is factored by the same
// column-pivoted Householder QR written as plain loops (then Z = 1 and T = R); only a
// rank-deficient one goes on to Eigen's decomposition, for its Z.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>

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
    qr_.setZero(rows, cols);
    tau_.setZero(cols);
    perm_.setZero(cols);
    threshold_ = threshold;
    rows_ = rows;
    cols_ = cols;
  }

  /// Factors A (rows × cols as sized). Allocation-free.
  void factor(const Matrix& A) {
    own_ = false;
    if (rows_ == 0 || cols_ == 0) return;
    own_ = pivotedQr(A) == cols_;
    if (!own_) cod_.compute(A);
  }

  /// Numerical rank of the last factored matrix.
  Eigen::Index rank() const { return cols_ == 0 || rows_ == 0 ? 0 : own_ ? cols_ : cod_.rank(); }

  /// x = A⁺ b for the last factored A; b has `rows` entries, x gets `cols`. Allocation-free
  /// when x is already sized (b and x may be blocks of larger vectors).
  template <typename Rhs, typename Dst>
  void solve(const Eigen::MatrixBase<Rhs>& b, Eigen::MatrixBase<Dst>& x) {
    const Eigen::Index r = rank();
    if (r == 0) {
      x.setZero();
      return;
    }
    const Matrix& qtz = own_ ? qr_ : cod_.matrixQTZ();
    // c = Qᵀ b: the first r Householder reflections of the QR step, H_k = 1 − τ_k v_k v_kᵀ with
    // v_k = (0, …, 0, 1, qtz(k+1.., k)).
    for (Eigen::Index i = 0; i < rows_; ++i) qtb_[i] = b[i];
    const Vector& h = own_ ? tau_ : cod_.hCoeffs();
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
    const Eigen::VectorXi& perm = own_ ? perm_ : cod_.colsPermutation().indices();
    for (Eigen::Index i = 0; i < cols_; ++i) x(perm(i)) = y_(i);
  }

 private:
  /// Column-pivoted Householder QR of A (Businger–Golub, as LAPACK's dgeqp3 without blocking) into
  /// qr_ (R above the diagonal, the reflections' vectors below), tau_ and perm_, in Eigen's layout
  /// and with its conventions: H = 1 − τ v vᵀ, v = (1, qr_(k+1.., k)), H x = (β, 0, …),
  /// β = −sign(x₀)|x|. Returns the numerical rank, |R_kk| > threshold · max |R_jj|.
  Eigen::Index pivotedQr(const Matrix& A) {
    const Eigen::Index m = rows_, n = cols_, steps = std::min(m, n);
    double* const F = qr_.data();
    for (Eigen::Index j = 0; j < n; ++j) {
      perm_[j] = static_cast<int>(j);
      for (Eigen::Index i = 0; i < m; ++i) F[i + j * m] = A(i, j);
    }
    double biggest = 0.0;
    for (Eigen::Index k = 0; k < steps; ++k) {
      // The remaining column of largest norm below row k goes to column k.
      Eigen::Index p = k;
      double largest = -1.0;
      for (Eigen::Index j = k; j < n; ++j) {
        double norm = 0.0;
        for (Eigen::Index i = k; i < m; ++i) norm += F[i + j * m] * F[i + j * m];
        if (norm > largest) {
          largest = norm;
          p = j;
        }
      }
      if (p != k) {
        for (Eigen::Index i = 0; i < m; ++i) std::swap(F[i + k * m], F[i + p * m]);
        std::swap(perm_[k], perm_[p]);
      }
      // The reflection that maps x = F(k.., k) onto (β, 0, …).
      double* const x = F + k * m;
      double tail = 0.0;
      for (Eigen::Index i = k + 1; i < m; ++i) tail += x[i] * x[i];
      double tau = 0.0, beta = x[k];
      if (tail > 0.0) {
        beta = -std::copysign(std::sqrt(x[k] * x[k] + tail), x[k]);
        const double scale = 1.0 / (x[k] - beta);
        for (Eigen::Index i = k + 1; i < m; ++i) x[i] *= scale;
        tau = (beta - x[k]) / beta;
      }
      x[k] = beta;
      tau_[k] = tau;
      biggest = std::max(biggest, std::abs(beta));
      // H applied to the columns right of k.
      for (Eigen::Index j = k + 1; j < n; ++j) {
        double* const y = F + j * m;
        double d = y[k];
        for (Eigen::Index i = k + 1; i < m; ++i) d += x[i] * y[i];
        d *= tau;
        y[k] -= d;
        for (Eigen::Index i = k + 1; i < m; ++i) y[i] -= d * x[i];
      }
    }
    Eigen::Index r = 0;
    for (Eigen::Index k = 0; k < steps; ++k) r += std::abs(F[k + k * m]) > threshold_ * biggest;
    return r;
  }

  Eigen::CompleteOrthogonalDecomposition<Matrix> cod_;
  Vector qtb_, y_, work_;
  Matrix qr_;                 // pivotedQr's factors
  Vector tau_;
  Eigen::VectorXi perm_;
  double threshold_ = 1e-10;
  bool own_ = false;          // the last factor() is pivotedQr's (full column rank)
  Eigen::Index rows_ = 0, cols_ = 0;
};

}  // namespace rs
