// The singular set of a frame's positional Jacobian: refinement of singular points by Newton on
// the augmented system G(q, η) = 0 and continuation of curves on it (see singular_set.hpp).
#include "engine/solve/singular_set.hpp"

#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

namespace rs {

// ---- sin and cos

void sinCos(double x, double& s, double& c) {
  // x = k π/2 + r, |r| ≤ π/4: π/2 in three parts, the first two of 27 bits, so that k · part
  // is exact for |k| < 2^26 (Cody & Waite).
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;  // 2/π
  constexpr double kP1 = 0x1.921fb54p+0, kP2 = 0x1.10b461p-30, kP3 = 0x1.a62633145c06ep-58;  // P1 + P2 + P3 = π/2
  constexpr double kRound = 0x1.8p52;  // adding and taking it off rounds to the nearest integer (IEEE arithmetic: no -ffast-math)
  const double kf = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - kf * kP1) - kf * kP2) - kf * kP3;
  const double r2 = r * r;
  // sin r = r (1 − r²/3! + r⁴/5! − … − r¹⁶/17!),  cos r = 1 − r²/2! + r⁴/4! − … + r¹⁸/18!
  const double sr =
      r + r * r2 *
              (-1.0 / 6 +
               r2 * (1.0 / 120 +
                     r2 * (-1.0 / 5040 +
                           r2 * (1.0 / 362880 +
                                 r2 * (-1.0 / 39916800 +
                                       r2 * (1.0 / 6227020800.0 +
                                             r2 * (-1.0 / 1307674368000.0 + r2 * (1.0 / 355687428096000.0))))))));
  const double cr =
      1.0 + r2 * (-0.5 +
                  r2 * (1.0 / 24 +
                        r2 * (-1.0 / 720 +
                              r2 * (1.0 / 40320 +
                                    r2 * (-1.0 / 3628800 +
                                          r2 * (1.0 / 479001600.0 +
                                                r2 * (-1.0 / 87178291200.0 +
                                                      r2 * (1.0 / 20922789888000.0 + r2 * (-1.0 / 6402373705728000.0)))))))));
  // Quadrant k mod 4: (sin, cos) = (s, c), (c, −s), (−s, −c), (−c, s), without a branch (the
  // quadrant of a random angle is random: a branch on it would be mispredicted half the time).
  const long long k = static_cast<long long>(kf);
  const double v[2] = {sr, cr}, sign[2] = {1.0, -1.0};
  s = v[k & 1] * sign[(k >> 1) & 1];
  c = v[(k & 1) ^ 1] * sign[((k + 1) >> 1) & 1];
}

// ---- ChainKinematics

bool ChainKinematics::applies(const Model& m, int frame) {
  if (m.nc > 0) return false;
  std::vector<int> seen;
  for (int k = m.frame_link[frame]; k > 0; k = m.link_parent[k]) {
    if (m.link_q[k] < 0) continue;
    if (std::find(seen.begin(), seen.end(), m.link_q[k]) != seen.end()) return false;
    seen.push_back(m.link_q[k]);
  }
  return true;
}

ChainKinematics::ChainKinematics(const Model& m, int frame) {
  // The point in its link's frame, carried inwards over fixed links and over the outermost
  // joints that do not move it (v + ω × x = 0: a revolute whose axis passes through x).
  Vec3 x = m.frame_pose[frame].p;
  int k = m.frame_link[frame];
  for (; k > 0; k = m.link_parent[k]) {
    if (m.link_q[k] >= 0) {
      const Vec3 w = m.link_S[k].head<3>(), v = m.link_S[k].tail<3>();
      if (w.squaredNorm() == 0.0 || (v + w.cross(x)).norm() > 1e-12 * std::max(1.0, x.norm())) break;
    }
    x = m.link_M[k].act(x);
  }
  // The joints ground → k, each with the fixed links before it folded into its M'.
  std::vector<int> path;
  for (int j = k; j > 0; j = m.link_parent[j]) path.push_back(j);
  std::reverse(path.begin(), path.end());
  SE3 F;  // fixed transforms since the last joint
  for (int j : path) {
    F = F * m.link_M[j];
    if (m.link_q[j] < 0) continue;
    const JointMotion jm = JointMotion::of(F, m.link_S[j]);
    Joint J;
    J.rotates = jm.rotates;
    J.R0 = jm.R0, J.Rc = jm.Rc, J.Rs = jm.Rs;
    J.p0 = jm.p0, J.a = jm.a;
    J.b = jm.rotates ? jm.b : Vec3::Zero();  // a slide: p = p0 + q a
    J.d = jm.rotates ? jm.d : Vec3::Zero();
    const Vec6 S = Ad(F, m.link_S[j]);
    J.w = S.head<3>(), J.v = S.tail<3>();
    joint_.push_back(J);
    q_.push_back(m.link_q[j]);
    F = SE3();
  }
  // T_n x = R(q) x + p(q) = (R0 x + p0 + b) + cos q (Rc x − b) + sin q (Rs x − d) + q (a + d).
  if (!joint_.empty()) {
    const Joint& J = joint_.back();
    X0_ = J.R0 * x + J.p0 + J.b;
    Xc_ = J.Rc * x - J.b;
    Xs_ = J.Rs * x - J.d;
    Xq_ = J.a + J.d;
  } else {
    X0_ = F.act(x), Xc_ = Xs_ = Xq_ = Vec3::Zero();
  }
  col_.resize(joint_.size());
  w_.resize(joint_.size());
  o_.resize(joint_.size());
}

Vec3 ChainKinematics::evaluate(const VecX& q) {
  const std::size_t n = joint_.size();
  if (n == 0) return X0_;
  Mat3 R = Mat3::Identity();  // T_{j−1}: the ground's for j = 1
  Vec3 o = Vec3::Zero(), p;
  Vec3* col = col_.data();
  Vec3* w = w_.data();
  Vec3* org = o_.data();
  for (std::size_t j = 0; j < n; ++j) {
    const Joint& J = joint_[j];
    const double qj = q[q_[j]];
    double s = 0.0, c = 1.0;
    if (J.rotates) sinCos(qj, s, c);
    w[j] = j == 0 ? J.w : Vec3(R * J.w);
    org[j] = o;
    col[j] = j == 0 ? J.v : Vec3(R * J.v);  // R_{j−1} v', completed below
    if (j + 1 < n) {
      const Mat3 Rl = J.R0 + c * J.Rc + s * J.Rs;
      const Vec3 pl = J.p0 + qj * J.a + (1.0 - c) * J.b + (qj - s) * J.d;
      if (j == 0) {
        R = Rl, o = pl;
      } else {
        o += R * pl;
        R = R * Rl;
      }
    } else {
      const Vec3 xl = X0_ + c * Xc_ + s * Xs_ + qj * Xq_;
      p = j == 0 ? xl : Vec3(R * xl + o);
    }
  }
  for (std::size_t j = 0; j < n; ++j) col[j] += w[j].cross(p - org[j]);
  return p;
}

// ---- PositionEvaluator

PositionEvaluator::PositionEvaluator(const SingularSetProblem& p)
    : m_(*p.model), data_(*p.model), frame_(p.frame), cols_(p.cols), loops_(p.model->nc > 0),
      use_chain_(ChainKinematics::applies(*p.model, p.frame)), chain_(*p.model, p.frame), J_(6, p.model->nq),
      Jp_(3, p.cols.size()), Jplus_(3, p.cols.size()), Jminus_(3, p.cols.size()), q_(p.model->nq) {
  for (int i : chain_.coordinates()) {
    const auto it = std::find(cols_.begin(), cols_.end(), i);
    if (it == cols_.end()) use_chain_ = false;  // a coordinate not sampled (not on an open tree)
    chain_col_.push_back(static_cast<int>(it - cols_.begin()));
  }
}

PositionEvaluator::Closure PositionEvaluator::close(VecX& q, bool warm) {
  if (!loops_) return Closure::Ok;
  if (!warm || !solveLoops(m_, data_, q, 1e-10, 30).converged) {
    for (int v : m_.dependent) q[v] = m_.q_init[v];
    if (!solveLoops(m_, data_, q, 1e-10, 30).converged) {
      // Far from the assembly configuration Newton may not converge in one go: move the
      // sampled coordinates there from it in eight steps, closing the loops at each.
      VecX path = m_.q_init;
      constexpr int kSteps = 8;
      for (int step = 1; step <= kSteps; ++step) {
        for (int u : m_.independent) path[u] = m_.q_init[u] + (q[u] - m_.q_init[u]) * step / kSteps;
        if (!solveLoops(m_, data_, path, 1e-10, 30).converged) return Closure::NoClose;
      }
      q = path;
    }
  }
  for (int v : m_.dependent)
    if (q[v] < m_.q_lower[v] - 1e-9 || q[v] > m_.q_upper[v] + 1e-9) return Closure::Limits;
  return Closure::Ok;
}

Vec3 PositionEvaluator::evaluate(const VecX& q, Mat3X& Jp) {
  if (use_chain_) {
    const Vec3 p = chain_.evaluate(q);
    Jp.setZero();
    for (std::size_t j = 0; j < chain_col_.size(); ++j) Jp.col(chain_col_[j]) = chain_.columns()[j];
    return p;
  }
  forwardKinematics(m_, data_, q);
  const SE3 T = framePose(m_, data_, frame_);
  frameJacobianBody(m_, data_, frame_, J_);
  // ṗ = R_0F v_body: the linear rows of the body Jacobian in ground axes.
  if (!loops_) {
    Jp.noalias() = T.R * J_.bottomRows<3>();
  } else {
    loopVelocityMapAtPoses(m_, data_, q);  // the poses of q are in data_ (forwardKinematics above)
    const Mat3X Jfull = T.R * J_.bottomRows<3>();
    for (std::size_t c = 0; c < cols_.size(); ++c) {
      Jp.col(c) = Jfull.col(cols_[c]);
      for (std::size_t r = 0; r < m_.dependent.size(); ++r) Jp.col(c) += Jfull.col(m_.dependent[r]) * data_.gamma(r, c);
    }
  }
  return T.p;
}

void PositionEvaluator::derivative(int c, Mat3X& dJ) const {
  dJ.setZero(3, static_cast<Eigen::Index>(cols_.size()));
  const auto i = std::find(chain_col_.begin(), chain_col_.end(), c) - chain_col_.begin();
  if (i == static_cast<std::ptrdiff_t>(chain_col_.size())) return;  // q_i does not move the frame
  const std::vector<Vec3>& col = chain_.columns();
  const std::vector<Vec3>& w = chain_.axes();
  for (std::size_t j = 0; j < chain_col_.size(); ++j) {
    dJ.col(chain_col_[j]) = static_cast<std::ptrdiff_t>(j) > i ? w[i].cross(col[j]) : w[j].cross(col[i]);
  }
}

double PositionEvaluator::sigmaGradient(const VecX& q, int rank, VecX& grad) {
  evaluate(q, Jp_);
  Eigen::JacobiSVD<MatX> svd(Jp_, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double sigma = svd.singularValues()[rank - 1];
  const Vec3 u = svd.matrixU().col(rank - 1);
  const VecX v = svd.matrixV().col(rank - 1);
  constexpr double h = 1e-6;
  grad.resize(cols_.size());
  for (std::size_t i = 0; i < cols_.size(); ++i) {
    q_ = q;
    q_[cols_[i]] += h;
    if (close(q_, true) == Closure::NoClose) return -1.0;
    evaluate(q_, Jplus_);
    q_ = q;
    q_[cols_[i]] -= h;
    if (close(q_, true) == Closure::NoClose) return -1.0;
    evaluate(q_, Jminus_);
    grad[i] = u.dot((Jplus_ - Jminus_) * v) / (2.0 * h);
  }
  return sigma;
}

double PositionEvaluator::sigma(const VecX& q, int rank) {
  evaluate(q, Jp_);
  return Eigen::JacobiSVD<MatX>(Jp_).singularValues()[rank - 1];
}

namespace {

/// The augmented system of the singular set on one slice (see singular_set.hpp):
///   x = (q_free, η),  G(x) = [ (Eᵀ J_p,eff)ᵀ η ; (ηᵀη − 1) / 2 ],
/// q_free the effective coordinates but the fixed one (fixed = −1: all of them; the others stay
/// at the base q).
class SingularSystem {
 public:
  SingularSystem(PositionEvaluator& ev, const SingularSetProblem& p, const VecX& base, int fixed)
      : ev_(ev), eff_(p.eff), E_(p.E), q_(base), last_(base), qh_(base), Jp_(3, p.cols.size()), Jplus_(3, p.cols.size()),
        Jminus_(3, p.cols.size()) {
    for (std::size_t k = 0; k < p.eff.size(); ++k)
      if (static_cast<int>(k) != fixed) {
        free_.push_back(p.cols[p.eff[k]]);
        free_col_.push_back(p.eff[k]);
        lo_.push_back(p.lo[p.eff[k]]);
        hi_.push_back(p.hi[p.eff[k]]);
      }
  }

  int freeCount() const { return static_cast<int>(free_.size()); }
  int unknowns() const { return freeCount() + static_cast<int>(E_.cols()); }
  int equations() const { return static_cast<int>(eff_.size()) + 1; }
  double lower(int i) const { return lo_[i]; }
  double upper(int i) const { return hi_[i]; }

  /// x of a configuration and a unit η.
  VecX state(const VecX& q, const VecX& eta) const {
    VecX x(unknowns());
    for (int i = 0; i < freeCount(); ++i) x[i] = q[free_[i]];
    x.tail(E_.cols()) = eta;
    return x;
  }

  /// The configuration of x, loops closed: from the last closed one when x is near it (the
  /// same assembly branch, a Newton step or two), else from the assembly configuration.
  PositionEvaluator::Closure configuration(const VecX& x, VecX& q) {
    constexpr double kNear = 0.1;  // rad or m per coordinate
    double far = 0.0;
    for (int i = 0; i < freeCount(); ++i) far = std::max(far, std::abs(x[i] - last_[free_[i]]));
    q = far <= kNear ? last_ : q_;
    for (int i = 0; i < freeCount(); ++i) q[free_[i]] = x[i];
    const PositionEvaluator::Closure c = ev_.close(q, far <= kNear);
    if (c != PositionEvaluator::Closure::NoClose) last_ = q;
    return c;
  }

  /// Pulls the coordinates of x back onto their limits when they are at most eps past them;
  /// false when one is further out.
  bool clampToLimits(VecX& x, double eps) const {
    for (int i = 0; i < freeCount(); ++i) {
      if (x[i] < lo_[i] - eps || x[i] > hi_[i] + eps) return false;
      x[i] = std::clamp(x[i], lo_[i], hi_[i]);
    }
    return true;
  }

  /// Projects x onto the joint limits.
  void projectToLimits(VecX& x) const {
    for (int i = 0; i < freeCount(); ++i) x[i] = std::clamp(x[i], lo_[i], hi_[i]);
  }

  /// Distance of two states in the coordinates (η left out).
  double qDistance(const VecX& a, const VecX& b) const { return (a.head(freeCount()) - b.head(freeCount())).norm(); }

  /// G(x); false when the loops do not close.
  bool residual(const VecX& x, VecX& G) {
    if (configuration(x, qh_) == PositionEvaluator::Closure::NoClose) return false;
    ev_.evaluate(qh_, Jp_);
    const auto eta = x.tail(E_.cols());
    const Vec3 w = E_ * eta;  // (Eᵀ c)·η = c·(E η)
    G.resize(equations());
    for (std::size_t k = 0; k < eff_.size(); ++k) G[k] = w.dot(Jp_.col(eff_[k]));
    G[eff_.size()] = 0.5 * (eta.squaredNorm() - 1.0);
    return true;
  }

  /// ∂G/∂x: ∂J_p/∂q_i by central differences, the η columns Eᵀ J_p,eff and the row ηᵀ exactly.
  bool jacobian(const VecX& x, MatX& A) {
    if (configuration(x, qh_) == PositionEvaluator::Closure::NoClose) return false;
    ev_.evaluate(qh_, Jp_);
    const int m = static_cast<int>(E_.cols()), ne = static_cast<int>(eff_.size());
    const auto eta = x.tail(m);
    const Vec3 w = E_ * eta;  // ∂(J_pᵀ E η)/∂q_i = (∂J_p/∂q_i)ᵀ w
    A.setZero(equations(), unknowns());
    for (int k = 0; k < ne; ++k)
      for (int c = 0; c < m; ++c) A(k, freeCount() + c) = E_.col(c).dot(Jp_.col(eff_[k]));
    A.block(ne, freeCount(), 1, m) = eta.transpose();
    if (ev_.chain()) {  // ∂J_p/∂q_i in closed form
      for (int i = 0; i < freeCount(); ++i) {
        ev_.derivative(free_col_[i], Jplus_);
        for (int k = 0; k < ne; ++k) A(k, i) = w.dot(Jplus_.col(eff_[k]));
      }
      return true;
    }
    constexpr double h = 1e-6;
    const VecX q = qh_;
    for (int i = 0; i < freeCount(); ++i) {
      qh_ = q;
      qh_[free_[i]] += h;
      if (ev_.close(qh_, true) == PositionEvaluator::Closure::NoClose) return false;
      ev_.evaluate(qh_, Jplus_);
      qh_ = q;
      qh_[free_[i]] -= h;
      if (ev_.close(qh_, true) == PositionEvaluator::Closure::NoClose) return false;
      ev_.evaluate(qh_, Jminus_);
      for (int k = 0; k < ne; ++k) A(k, i) = w.dot(Jplus_.col(eff_[k]) - Jminus_.col(eff_[k])) / (2.0 * h);
    }
    return true;
  }

  /// Position of the frame at x, and its configuration in q.
  Vec3 position(const VecX& x, VecX& q) {
    configuration(x, q);
    return ev_.evaluate(q, Jp_);
  }

 private:
  PositionEvaluator& ev_;
  const std::vector<int>& eff_;  // indices into the sampled coordinates of those that move the frame
  Mat3X E_;
  std::vector<int> free_;        // indices into q of the unknowns
  std::vector<int> free_col_;    // the same as indices into the sampled coordinates
  std::vector<double> lo_, hi_;
  VecX q_, last_, qh_;           // the base configuration, the last closed one, scratch
  Mat3X Jp_, Jplus_, Jminus_;
};

using Svd = Eigen::JacobiSVD<MatX>;

/// The null vector of a full-row-rank A with one column more than rows; false when A has lost
/// rank (the singular set meets itself there, or the slice is not transversal).
bool tangentOf(const Svd& svd, VecX& t) {
  const auto& sv = svd.singularValues();
  const Eigen::Index r = sv.size();
  if (!(sv[r - 1] > 1e-6 * sv[0])) return false;
  t = svd.matrixV().col(svd.matrixV().cols() - 1);
  return true;
}

struct TraceSettings {
  double h_max = 0.05, h_min = 1e-6, tol = 1e-10, eps = 1e-9;
  int max_points = 4000;
};

/// ∂G/∂x = A (r × (r + 1), full row rank on the regular part of the set) at a point of a
/// branch, factored once for the steps from it: Cholesky of A Aᵀ for the minimum-norm solves
///   d = A⁺ G = Aᵀ (A Aᵀ)⁻¹ G,
/// and the tangent, the unit null vector of A, as the projection of a direction e near it onto
/// the null space, t ∝ (1 − A⁺ A) e (for e the last tangent: its orientation kept). Regular when
/// σ_min(A) > 1e-6 σ_max(A): the eigenvalues of A Aᵀ, λ_min > 1e-12 λ_max (the SVD's test).
class Linearization {
 public:
  /// Factors A; false when it has lost rank (the set meets itself, or the slice is not transversal).
  bool factor(const MatX& A) {
    A_ = A;
    AAt_.noalias() = A_ * A_.transpose();
    double lambda_min, lambda_max;  // of A Aᵀ, by a fixed-size solver for the usual 3 and 4 rows
    if (AAt_.rows() == 4) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(Eigen::Matrix4d(AAt_), Eigen::EigenvaluesOnly);
      lambda_min = eig.eigenvalues()[0], lambda_max = eig.eigenvalues()[3];
    } else if (AAt_.rows() == 3) {
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(Mat3(AAt_), Eigen::EigenvaluesOnly);
      lambda_min = eig.eigenvalues()[0], lambda_max = eig.eigenvalues()[2];
    } else {
      eig_.compute(AAt_, Eigen::EigenvaluesOnly);
      lambda_min = eig_.eigenvalues()[0], lambda_max = eig_.eigenvalues()[AAt_.rows() - 1];
    }
    if (!(lambda_min > 1e-12 * lambda_max)) return false;
    llt_.compute(AAt_);
    return llt_.info() == Eigen::Success;
  }
  /// d = A⁺ G.
  void solve(const VecX& G, VecX& d) {
    y_ = llt_.solve(G);
    d.noalias() = A_.transpose() * y_;
  }
  /// The unit tangent nearest e: t = (e − A⁺ A e) / |…|.
  void tangent(const VecX& e, VecX& t) {
    Ae_.noalias() = A_ * e;
    y_ = llt_.solve(Ae_);
    t = e;
    t.noalias() -= A_.transpose() * y_;
    t.normalize();
  }

 private:
  MatX A_, AAt_;
  VecX Ae_, y_;  // scratch (no allocation once sized)
  Eigen::SelfAdjointEigenSolver<MatX> eig_;
  Eigen::LLT<MatX> llt_;
};

/// One branch of a curve, from x0 along t0 (excluded: its points after x0).
struct Branch {
  std::vector<VecX> x;
  bool closed = false, at_limit = false;
};

/// Predictor–corrector continuation from x0 along t0 (see singular_set.hpp): Euler predictor,
/// chord-Newton minimum-norm corrector with ∂G/∂x of the last accepted point.
Branch march(SingularSystem& sys, const VecX& x0, const VecX& t0, const TraceSettings& ts, long long& steps) {
  Branch b;
  MatX A;
  if (!sys.jacobian(x0, A)) return b;
  Linearization lin, lin_new;
  if (!lin.factor(A)) return b;
  VecX x = x0, t = t0, xp, G, d, t_new;
  const double cos_turn = std::cos(25.0 * M_PI / 180.0);
  double h = 0.5 * ts.h_max, arc = 0.0;
  const int nq = sys.freeCount();
  while (static_cast<int>(b.x.size()) < ts.max_points && h >= ts.h_min) {
    // The step that lands on the first limit in the way.
    double to_limit = HUGE_VAL;
    for (int i = 0; i < nq; ++i) {
      if (t[i] > 0.0) to_limit = std::min(to_limit, (sys.upper(i) + ts.eps - x[i]) / t[i]);
      else if (t[i] < 0.0) to_limit = std::min(to_limit, (sys.lower(i) - ts.eps - x[i]) / t[i]);
    }
    const bool limit = to_limit <= h;
    if (limit && to_limit < ts.h_min) {
      b.at_limit = true;
      break;
    }
    const double step = limit ? to_limit : h;
    ++steps;
    xp = x + step * t;
    bool ok = false;
    int its = 0;
    double d_prev = HUGE_VAL;
    for (; its < 10; ++its) {
      if (!sys.clampToLimits(xp, ts.eps) || !sys.residual(xp, G)) break;
      if (G.norm() <= ts.tol) {
        ok = true;
        break;
      }
      lin.solve(G, d);
      if (d.norm() > 0.5 * d_prev) break;  // not contracting
      xp -= d;
      d_prev = d.norm();
    }
    ok = ok && (xp - x - step * t).norm() <= 0.5 * step;
    bool regular = false;
    if (ok && sys.jacobian(xp, A)) {
      regular = lin_new.factor(A);
      if (regular) {
        lin_new.tangent(t, t_new);
        ok = t_new.dot(t) >= cos_turn;
      }
    } else {
      ok = false;
    }
    if (!ok) {
      h = 0.5 * step;
      continue;
    }
    arc += sys.qDistance(xp, x);
    b.x.push_back(xp);
    x = xp;
    if (!regular) break;
    t = t_new;
    std::swap(lin, lin_new);
    if (limit) {
      b.at_limit = true;
      break;
    }
    if (arc > 2.0 * ts.h_max && sys.qDistance(x, x0) < step) {
      b.closed = true;
      b.x.push_back(x0);
      break;
    }
    h = its <= 4 ? std::min(ts.h_max, 1.5 * step) : step;
  }
  return b;
}

/// The minimum-norm solution d = A⁺ G of A d = G for A with fewer rows than columns: for a
/// full row rank d = Aᵀ (A Aᵀ)⁻¹ G, by Cholesky of the small A Aᵀ; by SVD when that is
/// ill-conditioned (a pivot of L below 1e-6 of the largest: cond A above about 1e6).
void minNormSolve(const MatX& A, const VecX& G, MatX& AAt, VecX& d) {
  AAt.noalias() = A * A.transpose();
  const Eigen::LLT<MatX> llt(AAt);
  if (llt.info() == Eigen::Success) {
    const auto L = llt.matrixLLT().diagonal();
    if (L.minCoeff() > 1e-6 * L.maxCoeff()) {
      d.noalias() = A.transpose() * llt.solve(G);
      return;
    }
  }
  d = Svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV).solve(G);
}

/// Newton (minimum-norm steps, ∂G/∂x at every iterate) from x onto G = 0, each iterate
/// projected onto the joint limits; at most `steps` steps.
bool correct(SingularSystem& sys, VecX& x, double tol, int steps) {
  VecX G, d;
  MatX A, AAt;
  for (int it = 0; it < steps; ++it) {
    sys.projectToLimits(x);
    if (!sys.residual(x, G)) return false;
    if (G.norm() <= tol) return true;
    if (!sys.jacobian(x, A)) return false;
    minNormSolve(A, G, AAt, d);
    x -= d;
  }
  sys.projectToLimits(x);
  return sys.residual(x, G) && G.norm() <= tol;
}

/// The unit η of a configuration: the left singular vector of σ_m of B = Eᵀ J_p,eff, the
/// eigenvector of the smallest eigenvalue σ_m² of B Bᵀ (m × m, in closed form; a start for
/// Newton, which makes it exact).
VecX etaOf(PositionEvaluator& ev, const SingularSetProblem& p, const VecX& q) {
  Mat3X Jp(3, p.cols.size());
  ev.evaluate(q, Jp);
  const int m = static_cast<int>(p.E.cols());
  Mat3 BBt = Mat3::Zero();
  for (std::size_t k = 0; k < p.eff.size(); ++k) {
    Vec3 b = Vec3::Zero();
    b.head(m) = p.E.transpose() * Jp.col(p.eff[k]);
    BBt.noalias() += b * b.transpose();
  }
  if (m == 1) return VecX::Ones(1);
  if (m == 2) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig;
    eig.computeDirect(BBt.topLeftCorner<2, 2>());
    return eig.eigenvectors().col(0);
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(BBt);
  return eig.eigenvectors().col(0);
}

/// The scalar Newton step on σ_m, q ← q − σ_m ∇σ_m / |∇σ_m|² (limits respected), for the sets
/// that are not traced (no η space): true when q gets onto σ_m ≤ tol.
bool refineBySigma(PositionEvaluator& ev, const SingularSetProblem& p, VecX& q, int steps, double tol) {
  VecX grad;
  for (int step = 0; step < steps; ++step) {
    const double sigma = ev.sigmaGradient(q, p.rank, grad);
    if (sigma < 0.0) return false;
    if (sigma <= tol) return true;
    const double g2 = grad.squaredNorm();
    if (g2 <= 1e-30) return false;
    // A step past a limit stops at it: a singular surface may lie on a limit.
    for (std::size_t c = 0; c < p.cols.size(); ++c) {
      double& x = q[p.cols[c]];
      x = std::clamp(x - sigma * grad[c] / g2, p.lo[c], p.hi[c]);
    }
    if (ev.close(q) != PositionEvaluator::Closure::Ok) return false;
  }
  return ev.sigma(q, p.rank) <= tol;
}

}  // namespace

void runThreads(int n, const std::function<void(int)>& work) {
  std::vector<std::thread> pool;
  std::exception_ptr error;
  std::mutex error_mutex;
  for (int t = 0; t < n; ++t)
    pool.emplace_back([&, t] {
      try {
        work(t);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    });
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

std::vector<SingularPoint> refineSingularPoints(const SingularSetProblem& p, const std::vector<VecX>& candidates, int steps,
                                                int threads) {
  std::vector<SingularPoint> found(candidates.size());
  std::vector<char> ok(candidates.size(), 0);
  const double tol = 1e-10 * std::max(1.0, p.extent);  // on |G| (then σ_m ≤ |J_pᵀ E η| ≤ |G|)
  std::atomic<std::size_t> next{0};
  runThreads(std::min<int>(threads, static_cast<int>(std::max<std::size_t>(1, candidates.size()))), [&](int) {
    PositionEvaluator ev(p);
    for (std::size_t n = next++; n < candidates.size(); n = next++) {
      VecX q = candidates[n];
      if (p.E.cols() > 0) {
        SingularSystem sys(ev, p, q, -1);
        VecX x = sys.state(q, etaOf(ev, p, q));
        if (!correct(sys, x, tol, steps)) continue;
        if (sys.configuration(x, q) != PositionEvaluator::Closure::Ok) continue;
      } else if (!refineBySigma(ev, p, q, steps, 10.0 * tol)) {
        continue;
      }
      found[n] = {ev.evaluate(q), q, ev.sigma(q, p.rank)};
      ok[n] = 1;
    }
  });
  std::vector<SingularPoint> points;
  for (std::size_t n = 0; n < found.size(); ++n)
    if (ok[n]) points.push_back(std::move(found[n]));
  return points;
}

void traceSingularCurves(const SingularSetProblem& p, const WorkspaceOptions& o, WorkspaceResult& r) {
  const int rank = p.rank;
  if (o.max_singular_curves <= 0 || p.E.cols() == 0 || r.singular.empty() || static_cast<int>(p.eff.size()) < rank) return;
  TraceSettings ts;
  ts.h_max = o.trace_step;
  ts.tol = 1e-10 * std::max(1.0, p.extent);
  ts.max_points = o.max_curve_points;
  // Families: one unsliced (m = 2), or one per effective coordinate held fixed (m = 3).
  std::vector<int> families;
  if (rank == 2) families.push_back(-1);
  else for (std::size_t k = 0; k < p.eff.size(); ++k) families.push_back(static_cast<int>(k));
  std::vector<std::vector<VecX>> seen(families.size());  // traced points per family, effective coordinates
  auto effective = [&](const VecX& q) {
    VecX e(p.eff.size());
    for (std::size_t k = 0; k < p.eff.size(); ++k) e[k] = q[p.cols[p.eff[k]]];
    return e;
  };
  auto near = [&](const std::vector<VecX>& pts, const VecX& e) {
    for (const VecX& x : pts)
      if ((x - e).squaredNorm() < o.trace_spacing * o.trace_spacing) return true;
    return false;
  };
  PositionEvaluator ev(p);
  for (const SingularPoint& sp : r.singular) {
    if (static_cast<int>(r.singular_curves.size()) >= o.max_singular_curves) break;
    const VecX e0 = effective(sp.q);
    for (std::size_t f = 0; f < families.size(); ++f) {
      if (static_cast<int>(r.singular_curves.size()) >= o.max_singular_curves) break;
      if (near(seen[f], e0)) continue;
      seen[f].push_back(e0);
      SingularSystem sys(ev, p, sp.q, families[f]);
      VecX x0 = sys.state(sp.q, etaOf(ev, p, sp.q));
      if (!correct(sys, x0, ts.tol, 12)) continue;
      MatX A;
      VecX t0;
      if (!sys.jacobian(x0, A) || !tangentOf(Svd(A, Eigen::ComputeThinU | Eigen::ComputeFullV), t0)) continue;
      const Branch ahead = march(sys, x0, t0, ts, r.continuation_steps);
      Branch back;
      if (!ahead.closed) back = march(sys, x0, -t0, ts, r.continuation_steps);
      std::vector<const VecX*> path;
      for (auto it = back.x.rbegin(); it != back.x.rend(); ++it) path.push_back(&*it);
      path.push_back(&x0);
      for (const VecX& x : ahead.x) path.push_back(&x);
      if (path.size() < 2) continue;
      SingularCurve curve;
      curve.fixed = families[f] < 0 ? -1 : p.cols[p.eff[families[f]]];
      curve.closed = ahead.closed;
      curve.limit_ends = (ahead.at_limit ? 1 : 0) + (back.at_limit ? 1 : 0);
      VecX q;
      for (const VecX* x : path) {
        curve.points.push_back(sys.position(*x, q));
        curve.q.push_back(q);
        seen[f].push_back(effective(q));
      }
      r.curve_points += static_cast<long long>(curve.points.size());
      r.singular_curves.push_back(std::move(curve));
    }
  }
}

}  // namespace rs
