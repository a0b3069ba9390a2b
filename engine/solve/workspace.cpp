// Workspace by dense sampling: chunks of samples on worker threads, voxel accumulators merged
// at the end, singular points refined by Newton steps on σ_m, the singular set traced from them
// by continuation (see workspace.hpp).
#include "engine/solve/workspace.hpp"

#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>

namespace rs {

namespace {

using Mat3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

constexpr long long kChunk = 4096;       // samples per chunk (one generator each)
constexpr long long kPilot = 4096;       // samples of the pilot run (extent, rank, threshold)
constexpr int kKeyBits = 21;             // bits per axis of a voxel key
constexpr long long kKeyBias = 1LL << (kKeyBits - 1);

/// splitmix64 step: a uniform double in [0, 1).
double uniform(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

/// The generator state of one chunk (the pilot is chunk −1).
std::uint64_t chunkState(std::uint64_t seed, long long chunk) {
  std::uint64_t s = seed ^ (0xd1b54a32d192ed03ULL * static_cast<std::uint64_t>(chunk + 2));
  uniform(s);
  return s;
}

/// What one thread needs to turn a sample into a position and singular values.
class Evaluator {
 public:
  Evaluator(const Model& m, int frame, const std::vector<int>& cols, bool loops)
      : m_(m), data_(m), frame_(frame), cols_(cols), loops_(loops), J_(6, m.nq), Jp_(3, cols.size()),
        Jplus_(3, cols.size()), Jminus_(3, cols.size()), q_(m.nq) {}

  enum class Closure { Ok, NoClose, Limits };

  /// Closes the loops of q (dependent coordinates from the assembly configuration).
  /// Far from it, Newton may not converge in one go: then the sampled coordinates are moved
  /// there from the assembly configuration in eight steps, closing the loops at each.
  Closure close(VecX& q) {
    if (!loops_) return Closure::Ok;
    for (int v : m_.dependent) q[v] = m_.q_init[v];
    if (!solveLoops(m_, data_, q, 1e-10, 30).converged) {
      VecX path = m_.q_init;
      constexpr int kSteps = 8;
      for (int step = 1; step <= kSteps; ++step) {
        for (int u : m_.independent) path[u] = m_.q_init[u] + (q[u] - m_.q_init[u]) * step / kSteps;
        if (!solveLoops(m_, data_, path, 1e-10, 30).converged) return Closure::NoClose;
      }
      q = path;
    }
    for (int v : m_.dependent)
      if (q[v] < m_.q_lower[v] - 1e-9 || q[v] > m_.q_upper[v] + 1e-9) return Closure::Limits;
    return Closure::Ok;
  }

  /// Position of the frame and its positional Jacobian on the sampled coordinates, at a closed q.
  Vec3 evaluate(const VecX& q, Mat3X& Jp) {
    forwardKinematics(m_, data_, q);
    const SE3 T = framePose(m_, data_, frame_);
    frameJacobianBody(m_, data_, frame_, J_);
    // ṗ = R_0F v_body: the linear rows of the body Jacobian in ground axes.
    if (!loops_) {
      Jp.noalias() = T.R * J_.bottomRows<3>();
    } else {
      loopVelocityMap(m_, data_, q);
      const Mat3X Jfull = T.R * J_.bottomRows<3>();
      for (std::size_t c = 0; c < cols_.size(); ++c) {
        Jp.col(c) = Jfull.col(cols_[c]);
        for (std::size_t r = 0; r < m_.dependent.size(); ++r) Jp.col(c) += Jfull.col(m_.dependent[r]) * data_.gamma(r, c);
      }
    }
    return T.p;
  }

  Vec3 evaluate(const VecX& q) { return evaluate(q, Jp_); }
  const Mat3X& jacobian() const { return Jp_; }

  /// σ_m and its gradient in the sampled coordinates at q (closed), by the singular vectors:
  /// ∂σ_m/∂q_i = u_mᵀ (∂J_p/∂q_i) v_m, with ∂J_p/∂q_i by central differences (J_p is smooth
  /// where σ_m is not, at σ_m = 0).
  double sigmaGradient(const VecX& q, int rank, VecX& grad) {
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
      if (close(q_) == Closure::NoClose) return -1.0;
      evaluate(q_, Jplus_);
      q_ = q;
      q_[cols_[i]] -= h;
      if (close(q_) == Closure::NoClose) return -1.0;
      evaluate(q_, Jminus_);
      grad[i] = u.dot((Jplus_ - Jminus_) * v) / (2.0 * h);
    }
    return sigma;
  }

  /// σ_m at q (closed), accurately (SVD).
  double sigma(const VecX& q, int rank) {
    evaluate(q, Jp_);
    return Eigen::JacobiSVD<MatX>(Jp_).singularValues()[rank - 1];
  }

 private:
  const Model& m_;
  Data data_;
  int frame_;
  const std::vector<int>& cols_;
  bool loops_;
  Mat6X J_;
  Mat3X Jp_, Jplus_, Jminus_;
  VecX q_;
};

/// The augmented system of the singular set on one slice (see workspace.hpp):
///   x = (q_free, η),  G(x) = [ (Eᵀ J_p,eff)ᵀ η ; (ηᵀη − 1) / 2 ],
/// q_free the effective coordinates but the fixed one (the others stay at the base q).
class SingularSystem {
 public:
  SingularSystem(Evaluator& ev, const std::vector<int>& cols, const std::vector<int>& eff, const Mat3X& E,
                 const std::vector<double>& lo, const std::vector<double>& hi, const VecX& base, int fixed)
      : ev_(ev), cols_(cols), eff_(eff), E_(E), q_(base), qh_(base), Jp_(3, cols.size()), Jplus_(3, cols.size()),
        Jminus_(3, cols.size()) {
    for (std::size_t k = 0; k < eff.size(); ++k)
      if (static_cast<int>(k) != fixed) {
        free_.push_back(cols[eff[k]]);
        lo_.push_back(lo[eff[k]]);
        hi_.push_back(hi[eff[k]]);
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

  /// The configuration of x (loops closed); false when they do not close.
  bool configuration(const VecX& x, VecX& q) {
    q = q_;
    for (int i = 0; i < freeCount(); ++i) q[free_[i]] = x[i];
    return ev_.close(q) != Evaluator::Closure::NoClose;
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

  /// Distance of two states in the coordinates (η left out).
  double qDistance(const VecX& a, const VecX& b) const { return (a.head(freeCount()) - b.head(freeCount())).norm(); }

  /// G(x); false when the loops do not close.
  bool residual(const VecX& x, VecX& G) {
    if (!configuration(x, qh_)) return false;
    ev_.evaluate(qh_, Jp_);
    const auto eta = x.tail(E_.cols());
    G.resize(equations());
    for (std::size_t k = 0; k < eff_.size(); ++k) G[k] = (E_.transpose() * Jp_.col(eff_[k])).dot(eta);
    G[eff_.size()] = 0.5 * (eta.squaredNorm() - 1.0);
    return true;
  }

  /// ∂G/∂x: ∂J_p/∂q_i by central differences, the η columns Eᵀ J_p,eff and the row ηᵀ exactly.
  bool jacobian(const VecX& x, MatX& A) {
    if (!configuration(x, qh_)) return false;
    ev_.evaluate(qh_, Jp_);
    const int m = static_cast<int>(E_.cols()), ne = static_cast<int>(eff_.size());
    const auto eta = x.tail(m);
    const Vec3 w = E_ * eta;  // ∂(J_pᵀ E η)/∂q_i = (∂J_p/∂q_i)ᵀ w
    A.setZero(equations(), unknowns());
    for (int k = 0; k < ne; ++k) A.block(k, freeCount(), 1, m) = (E_.transpose() * Jp_.col(eff_[k])).transpose();
    A.block(ne, freeCount(), 1, m) = eta.transpose();
    constexpr double h = 1e-6;
    const VecX q = qh_;
    for (int i = 0; i < freeCount(); ++i) {
      qh_ = q;
      qh_[free_[i]] += h;
      if (ev_.close(qh_) == Evaluator::Closure::NoClose) return false;
      ev_.evaluate(qh_, Jplus_);
      qh_ = q;
      qh_[free_[i]] -= h;
      if (ev_.close(qh_) == Evaluator::Closure::NoClose) return false;
      ev_.evaluate(qh_, Jminus_);
      for (int k = 0; k < ne; ++k) A(k, i) = w.dot(Jplus_.col(eff_[k]) - Jminus_.col(eff_[k])) / (2.0 * h);
    }
    return true;
  }

  /// Position of the frame at x.
  Vec3 position(const VecX& x, VecX& q) {
    configuration(x, q);
    return ev_.evaluate(q, Jp_);
  }

 private:
  Evaluator& ev_;
  const std::vector<int>& cols_;
  const std::vector<int>& eff_;  // indices into cols_ of the coordinates that move the frame
  Mat3X E_;
  std::vector<int> free_;        // indices into q of the unknowns
  std::vector<double> lo_, hi_;
  VecX q_, qh_;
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

/// One branch of a curve, from x0 along t0 (excluded: its points after x0).
struct Branch {
  std::vector<VecX> x;
  bool closed = false, at_limit = false;
};

/// Predictor–corrector continuation from x0 along t0 (see workspace.hpp): Euler predictor,
/// chord-Newton minimum-norm corrector with ∂G/∂x of the last accepted point.
Branch march(SingularSystem& sys, const VecX& x0, const VecX& t0, const TraceSettings& ts, long long& steps) {
  Branch b;
  MatX A;
  if (!sys.jacobian(x0, A)) return b;
  Svd svd(A, Eigen::ComputeThinU | Eigen::ComputeFullV), svd_new;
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
      d = svd.solve(G);
      if (d.norm() > 0.5 * d_prev) break;  // not contracting
      xp -= d;
      d_prev = d.norm();
    }
    ok = ok && (xp - x - step * t).norm() <= 0.5 * step;
    bool regular = false;
    if (ok && sys.jacobian(xp, A)) {
      svd_new.compute(A, Eigen::ComputeThinU | Eigen::ComputeFullV);
      regular = tangentOf(svd_new, t_new);
      if (regular) {
        if (t_new.dot(t) < 0.0) t_new = -t_new;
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
    std::swap(svd, svd_new);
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

/// Newton (minimum-norm steps, ∂G/∂x at every iterate) from x onto G = 0.
bool correct(SingularSystem& sys, VecX& x, const TraceSettings& ts) {
  VecX G;
  MatX A;
  for (int it = 0; it < 12; ++it) {
    if (!sys.clampToLimits(x, ts.eps) || !sys.residual(x, G)) return false;
    if (G.norm() <= ts.tol) return true;
    if (!sys.jacobian(x, A)) return false;
    x -= Svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV).solve(G);
  }
  return sys.clampToLimits(x, ts.eps) && sys.residual(x, G) && G.norm() <= ts.tol;
}

/// One voxel's accumulator.
struct Cell {
  std::uint32_t hits = 0;
  float w = 0.0f;
};

std::uint64_t voxelKey(const Vec3& p, const Vec3& anchor, double v) {
  std::uint64_t key = 0;
  for (int a = 0; a < 3; ++a) {
    const long long i = std::llround((p[a] - anchor[a]) / v) + kKeyBias;
    key |= static_cast<std::uint64_t>(std::clamp<long long>(i, 0, (1LL << kKeyBits) - 1)) << (kKeyBits * a);
  }
  return key;
}

long long keyAxis(std::uint64_t key, int a) {
  return static_cast<long long>((key >> (kKeyBits * a)) & ((1ULL << kKeyBits) - 1)) - kKeyBias;
}

/// Everything one thread accumulates.
struct Accumulator {
  std::unordered_map<std::uint64_t, Cell> cells;
  long long accepted = 0, rejected_loops = 0, rejected_limits = 0, rejected_filter = 0, candidates = 0;
  double reach = 0.0, reach_origin = 0.0, w_max = 0.0;
};

/// Distance of p from the first joint's axis (or its point when the axis is zero).
double axisDistance(const Vec3& p, const Vec3& point, const Vec3& axis) {
  const Vec3 d = p - point;
  return (d - d.dot(axis) * axis).norm();
}

/// Runs `work(thread_index)` on n threads and rethrows the first exception.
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

}  // namespace

Vec3 VoxelGrid::center(std::size_t n) const {
  const int i = static_cast<int>(n % dims[0]);
  const int j = static_cast<int>((n / dims[0]) % dims[1]);
  const int k = static_cast<int>(n / (static_cast<std::size_t>(dims[0]) * dims[1]));
  return center(i, j, k);
}

bool VoxelGrid::occupied(int i, int j, int k) const {
  if (i < 0 || j < 0 || k < 0 || i >= dims[0] || j >= dims[1] || k >= dims[2]) return false;
  return hits[index(i, j, k)] > 0;
}

void positionalSingularValues(const Mat3X& Jp, int m, double& w, double& sigma_m) {
  // Eigenvalues of J_p J_pᵀ (ascending) are σ_3², σ_2², σ_1².
  const Mat3 JJt = Jp * Jp.transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(JJt, Eigen::EigenvaluesOnly);
  const Vec3 lambda = eig.eigenvalues();
  w = 1.0;
  sigma_m = 0.0;
  for (int i = 0; i < m; ++i) {
    const double s = std::sqrt(std::max(0.0, lambda[2 - i]));
    w *= s;
    sigma_m = s;
  }
  if (m == 0) w = 0.0;
}

/// The model to sample: itself, or, when motors drive it (a module at the low level), a copy
/// whose independent coordinates are the driven main joints, as the designer's joint space,
/// with the motors and the rest of the transmission following through the gear loops (and
/// held to their own limits where they have any).
Model samplingModel(const Model& m) {
  const bool motors = std::any_of(m.independent.begin(), m.independent.end(),
                                  [&](int i) { return m.q_actuation[i] == Actuation::Motor; });
  if (!motors) return m;
  Model driven = m;
  driven.independent.clear();
  driven.dependent.clear();
  for (int i = 0; i < m.nq; ++i) {
    const bool main = m.q_role[i] == Role::Main &&
                      (m.q_actuation[i] == Actuation::Direct || m.q_actuation[i] == Actuation::Transmission);
    (main ? driven.independent : driven.dependent).push_back(i);
  }
  return driven;
}

WorkspaceResult computeWorkspace(const Model& model, const WorkspaceOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  WorkspaceResult r;
  const Model m = samplingModel(model);

  // ---- inputs
  if (o.samples <= 0) throw std::invalid_argument("workspace: samples must be positive, got " + std::to_string(o.samples));
  if (!(o.voxel >= 0.0) || !std::isfinite(o.voxel))
    throw std::invalid_argument("workspace: the voxel size must be positive (or 0 for the default)");
  if (o.frame.empty()) {
    // On the link with the most joints between it and the ground, the frame farthest from
    // the link origin (a tool port), else the link origin.
    int best = 0, best_depth = -1;
    for (int k = 1; k < m.nlinks; ++k) {
      if (m.link_role[k] != Role::Main) continue;  // not a gear, shaft or rotor
      int depth = 0;
      for (int j = k; j > 0; j = m.link_parent[j]) depth += m.link_q[j] >= 0 ? 1 : 0;
      if (depth >= best_depth) best = k, best_depth = depth;
    }
    r.frame = m.link_name[best];
    double farthest = 0.0;
    for (std::size_t f = 0; f < m.frame_name.size(); ++f)
      if (m.frame_link[f] == best && m.frame_pose[f].p.norm() > farthest + 1e-12)
        farthest = m.frame_pose[f].p.norm(), r.frame = m.frame_name[f];
  } else {
    r.frame = o.frame;
  }
  r.frame_index = m.findFrame(r.frame);
  if (r.frame_index < 0) {
    const std::string hint = didYouMean(r.frame, m.frame_name);
    throw std::invalid_argument("workspace: no frame '" + r.frame + "' in the model" +
                                (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  const int link = m.frame_link[r.frame_index];

  // Coordinates sampled: all of them for an open tree, the independent ones with loops.
  const bool loops = m.nc > 0;
  std::vector<int> cols;
  if (loops) cols = m.independent;
  else for (int i = 0; i < m.nq; ++i) cols.push_back(i);
  std::vector<double> lo(cols.size()), hi(cols.size());
  for (std::size_t c = 0; c < cols.size(); ++c) {
    const int i = cols[c];
    lo[c] = m.q_lower[i];
    hi[c] = m.q_upper[i];
    if (std::isfinite(lo[c]) && std::isfinite(hi[c]) && hi[c] >= lo[c]) continue;
    if (m.q_type[i] == JointType::Prismatic)
      throw std::invalid_argument("workspace: prismatic joint '" + m.q_name[i] +
                                  "' has no finite limits; its stroke must be given to sample it");
    r.warnings.push_back("joint '" + m.q_name[i] + "' has no finite limits: sampled over ±π");
    lo[c] = -M_PI;
    hi[c] = M_PI;
  }

  // The first joint on the path ground → frame: its axis is fixed in the ground.
  Data data(m);
  forwardKinematics(m, data, m.q_init);
  int first = -1;
  for (int k = link; k > 0; k = m.link_parent[k])
    if (m.link_q[k] >= 0) first = k;
  if (first < 0) throw std::invalid_argument("workspace: frame '" + r.frame + "' does not move (no joint between it and the ground)");
  {
    const Vec6 xi = Ad(data.link_pose[first], m.link_S[first]);
    const Vec3 w = xi.head<3>(), v = xi.tail<3>();
    if (w.norm() > 1e-12) {
      r.axis = w.normalized();
      r.axis_point = w.cross(v) / w.squaredNorm();  // v = −ω × r  ⇒  r = ω × v / |ω|²
    } else {
      r.axis = Vec3::Zero();
      r.axis_point = data.link_pose[first].p;
    }
  }
  const Vec3 anchor = framePose(m, data, r.frame_index).p;

  // ---- pilot: extent (voxel size), generic rank of J_p, reach (σ threshold)
  Evaluator pilot(m, r.frame_index, cols, loops);
  Vec3 lo_p = Vec3::Constant(HUGE_VAL), hi_p = Vec3::Constant(-HUGE_VAL);
  double pilot_reach = 0.0;
  int rank = 0;
  VecX column_norm = VecX::Zero(cols.size());  // largest |J_p column| over the pilot
  Mat3 scatter = Mat3::Zero();                 // Σ J_p J_pᵀ: its null space is the normal of a plane of motion
  {
    std::uint64_t rng = chunkState(o.seed, -1);
    VecX q = m.q_init;
    const long long n = std::min(o.samples, kPilot);
    for (long long s = 0; s < n; ++s) {
      for (std::size_t c = 0; c < cols.size(); ++c) q[cols[c]] = lo[c] + (hi[c] - lo[c]) * uniform(rng);
      if (pilot.close(q) != Evaluator::Closure::Ok) continue;
      const Vec3 p = pilot.evaluate(q);
      lo_p = lo_p.cwiseMin(p);
      hi_p = hi_p.cwiseMax(p);
      pilot_reach = std::max(pilot_reach, axisDistance(p, r.axis_point, r.axis));
      Eigen::JacobiSVD<MatX> svd(pilot.jacobian());
      const auto sv = svd.singularValues();
      int rk = 0;
      for (int i = 0; i < sv.size(); ++i) rk += sv[i] > 1e-9 * std::max(1.0, sv[0]) ? 1 : 0;
      rank = std::max(rank, std::min(rk, 3));
      column_norm = column_norm.cwiseMax(pilot.jacobian().colwise().norm().transpose());
      scatter += pilot.jacobian() * pilot.jacobian().transpose();
    }
  }
  if (!(hi_p.x() >= lo_p.x())) throw std::runtime_error("workspace: no sample of the pilot run closes the loops");
  const double extent = (hi_p - lo_p).maxCoeff();
  if (rank == 0 || extent <= 0.0) throw std::invalid_argument("workspace: frame '" + r.frame + "' does not move");
  r.rank = rank;
  if (o.voxel <= 0.0 && o.voxel_divisions < 1)
    throw std::invalid_argument("workspace: voxel_divisions must be positive, got " + std::to_string(o.voxel_divisions));
  const double v = o.voxel > 0.0 ? o.voxel : extent / o.voxel_divisions;
  r.singular_threshold = o.singular_threshold > 0.0 ? o.singular_threshold : 0.02 * std::max(pilot_reach, 0.5 * extent);

  // ---- sampling, in chunks
  const long long nchunks = (o.samples + kChunk - 1) / kChunk;
  const long long cap = (o.max_singular_points + nchunks - 1) / nchunks;  // refinements per chunk
  int threads = o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = static_cast<int>(std::clamp<long long>(threads, 1, nchunks));
  r.threads = threads;
  std::vector<Accumulator> acc(threads);
  std::vector<std::vector<VecX>> candidates(nchunks);
  std::atomic<long long> next{0};
  runThreads(threads, [&](int t) {
    Evaluator ev(m, r.frame_index, cols, loops);
    Accumulator& a = acc[t];
    a.cells.reserve(1 << 16);
    VecX q = m.q_init;
    for (long long chunk = next++; chunk < nchunks; chunk = next++) {
      std::uint64_t rng = chunkState(o.seed, chunk);
      const long long n = std::min(kChunk, o.samples - chunk * kChunk);
      for (long long s = 0; s < n; ++s) {
        for (std::size_t c = 0; c < cols.size(); ++c) q[cols[c]] = lo[c] + (hi[c] - lo[c]) * uniform(rng);
        const Evaluator::Closure closure = ev.close(q);
        if (closure == Evaluator::Closure::NoClose) { ++a.rejected_loops; continue; }
        if (closure == Evaluator::Closure::Limits) { ++a.rejected_limits; continue; }
        if (o.filter && !o.filter(q)) { ++a.rejected_filter; continue; }
        const Vec3 p = ev.evaluate(q);
        double w = 0.0, sigma = 0.0;
        positionalSingularValues(ev.jacobian(), rank, w, sigma);
        ++a.accepted;
        Cell& cell = a.cells[voxelKey(p, anchor, v)];
        ++cell.hits;
        cell.w = std::max(cell.w, static_cast<float>(w));
        a.w_max = std::max(a.w_max, w);
        a.reach = std::max(a.reach, axisDistance(p, r.axis_point, r.axis));
        a.reach_origin = std::max(a.reach_origin, p.norm());
        if (sigma < r.singular_threshold) {
          ++a.candidates;
          if (static_cast<long long>(candidates[chunk].size()) < cap) candidates[chunk].push_back(q);
        }
      }
    }
  });

  // ---- merge
  std::unordered_map<std::uint64_t, Cell> cells;
  for (Accumulator& a : acc) {
    r.accepted += a.accepted;
    r.rejected_loops += a.rejected_loops;
    r.rejected_limits += a.rejected_limits;
    r.rejected_filter += a.rejected_filter;
    r.singular_candidates += a.candidates;
    r.reach = std::max(r.reach, a.reach);
    r.reach_origin = std::max(r.reach_origin, a.reach_origin);
    r.max_manipulability = std::max(r.max_manipulability, a.w_max);
    if (cells.empty()) {
      cells.swap(a.cells);
      continue;
    }
    for (const auto& [key, c] : a.cells) {
      Cell& to = cells[key];
      to.hits += c.hits;
      to.w = std::max(to.w, c.w);
    }
    a.cells.clear();
  }
  r.samples = o.samples;
  if (cells.empty()) throw std::runtime_error("workspace: no sample closes the loops within the limits (or passes the filter)");

  VoxelGrid& g = r.grid;
  long long kmin[3], kmax[3];
  for (int a = 0; a < 3; ++a) kmin[a] = std::numeric_limits<long long>::max(), kmax[a] = std::numeric_limits<long long>::min();
  for (const auto& [key, c] : cells)
    for (int a = 0; a < 3; ++a) kmin[a] = std::min(kmin[a], keyAxis(key, a)), kmax[a] = std::max(kmax[a], keyAxis(key, a));
  g.size = v;
  for (int a = 0; a < 3; ++a) {
    g.dims[a] = static_cast<int>(kmax[a] - kmin[a] + 1);
    g.origin[a] = anchor[a] + v * static_cast<double>(kmin[a]);
  }
  const std::size_t total = static_cast<std::size_t>(g.dims[0]) * g.dims[1] * g.dims[2];
  g.hits.assign(total, 0);
  g.manipulability.assign(total, 0.0f);
  for (const auto& [key, c] : cells) {
    const std::size_t n = g.index(static_cast<int>(keyAxis(key, 0) - kmin[0]), static_cast<int>(keyAxis(key, 1) - kmin[1]),
                                  static_cast<int>(keyAxis(key, 2) - kmin[2]));
    g.hits[n] = c.hits;
    g.manipulability[n] = c.w;
  }
  r.occupied = static_cast<long long>(cells.size());

  // Boundary: an occupied voxel with an empty face neighbour; an axis one voxel thick is the
  // plane of a planar workspace and does not count.
  int thin = 0;
  for (int a = 0; a < 3; ++a) thin += g.dims[a] == 1 ? 1 : 0;
  r.dimension = std::min(3 - thin, rank);  // a 1-dof mechanism traces a curve
  r.volume = static_cast<double>(r.occupied) * std::pow(v, r.dimension);
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j)
      for (int i = 0; i < g.dims[0]; ++i) {
        if (!g.hits[g.index(i, j, k)]) continue;
        bool edge = false;
        if (g.dims[0] > 1) edge = edge || !g.occupied(i - 1, j, k) || !g.occupied(i + 1, j, k);
        if (g.dims[1] > 1) edge = edge || !g.occupied(i, j - 1, k) || !g.occupied(i, j + 1, k);
        if (g.dims[2] > 1) edge = edge || !g.occupied(i, j, k - 1) || !g.occupied(i, j, k + 1);
        if (edge) r.boundary.push_back(g.index(i, j, k));
      }

  // ---- singular surfaces: Newton steps onto σ_m = 0, q ← q − σ ∇σ / |∇σ|², in parallel
  std::vector<VecX> todo;
  for (auto& list : candidates)
    for (VecX& q : list) todo.push_back(std::move(q));
  std::vector<SingularPoint> found(todo.size());
  std::vector<char> ok(todo.size(), 0);
  const double tol = 1e-9 * std::max(1.0, extent);
  std::atomic<std::size_t> next_point{0};
  runThreads(std::min<int>(threads, std::max<std::size_t>(1, todo.size())), [&](int) {
    Evaluator ev(m, r.frame_index, cols, loops);
    VecX grad;
    for (std::size_t n = next_point++; n < todo.size(); n = next_point++) {
      VecX q = todo[n];
      for (int step = 0; step < o.refine_steps; ++step) {
        const double sigma = ev.sigmaGradient(q, rank, grad);
        if (sigma < 0.0) break;
        if (sigma <= tol) {
          found[n] = {ev.evaluate(q), q, sigma};
          ok[n] = 1;
          break;
        }
        const double g2 = grad.squaredNorm();
        if (g2 <= 1e-30) break;
        // A step past a limit stops at it: a singular surface may lie on a limit (the folded
        // two-link arm at q2 = ±π); one that does not is left after refine_steps.
        for (std::size_t c = 0; c < cols.size(); ++c) {
          double& x = q[cols[c]];
          x = std::clamp(x - sigma * grad[c] / g2, lo[c], hi[c]);
        }
        if (ev.close(q) != Evaluator::Closure::Ok) break;
      }
      if (!ok[n]) {
        // The last step may have landed: check once more.
        if (ev.close(q) == Evaluator::Closure::Ok) {
          bool inside = true;
          for (std::size_t c = 0; c < cols.size(); ++c) inside = inside && q[cols[c]] >= lo[c] && q[cols[c]] <= hi[c];
          const double sigma = inside ? ev.sigma(q, rank) : HUGE_VAL;
          if (sigma <= tol) {
            found[n] = {ev.evaluate(q), q, sigma};
            ok[n] = 1;
          }
        }
      }
    }
  });
  for (std::size_t n = 0; n < found.size(); ++n)
    if (ok[n]) r.singular.push_back(std::move(found[n]));

  // ---- singular curves: continuation on G(q, η) = 0 from the singular points (workspace.hpp)
  const auto trace_start = std::chrono::steady_clock::now();
  std::vector<int> eff;  // the coordinates that move the frame (indices into cols)
  for (std::size_t c = 0; c < cols.size(); ++c)
    if (column_norm[c] > 1e-12 * std::max(1.0, column_norm.maxCoeff())) eff.push_back(static_cast<int>(c));
  Mat3X E;  // basis of the space η lives in
  if (rank == 3) {
    E = Mat3::Identity();
  } else if (rank == 2) {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(scatter);
    if (eig.eigenvalues()[0] <= 1e-20 * eig.eigenvalues()[2]) E = eig.eigenvectors().rightCols<2>();  // a fixed plane
  }
  if (o.max_singular_curves > 0 && E.cols() > 0 && !r.singular.empty() && static_cast<int>(eff.size()) >= rank) {
    TraceSettings ts;
    ts.h_max = o.trace_step;
    ts.tol = 1e-10 * std::max(1.0, extent);
    ts.max_points = o.max_curve_points;
    // Families: one unsliced (m = 2), or one per effective coordinate held fixed (m = 3).
    std::vector<int> families;
    if (rank == 2) families.push_back(-1);
    else for (std::size_t k = 0; k < eff.size(); ++k) families.push_back(static_cast<int>(k));
    std::vector<std::vector<VecX>> seen(families.size());  // traced points per family, effective coordinates
    auto effective = [&](const VecX& q) {
      VecX e(eff.size());
      for (std::size_t k = 0; k < eff.size(); ++k) e[k] = q[cols[eff[k]]];
      return e;
    };
    auto near = [&](const std::vector<VecX>& pts, const VecX& e) {
      for (const VecX& p : pts)
        if ((p - e).squaredNorm() < o.trace_spacing * o.trace_spacing) return true;
      return false;
    };
    Evaluator ev(m, r.frame_index, cols, loops);
    Mat3X Jp(3, cols.size());
    MatX B(E.cols(), eff.size());
    for (const SingularPoint& sp : r.singular) {
      if (static_cast<int>(r.singular_curves.size()) >= o.max_singular_curves) break;
      const VecX e0 = effective(sp.q);
      for (std::size_t f = 0; f < families.size(); ++f) {
        if (static_cast<int>(r.singular_curves.size()) >= o.max_singular_curves) break;
        if (near(seen[f], e0)) continue;
        seen[f].push_back(e0);
        SingularSystem sys(ev, cols, eff, E, lo, hi, sp.q, families[f]);
        // η: the left singular vector of σ_m of Eᵀ J_p,eff.
        ev.evaluate(sp.q, Jp);
        for (std::size_t k = 0; k < eff.size(); ++k) B.col(k) = E.transpose() * Jp.col(eff[k]);
        const Eigen::JacobiSVD<MatX> svd(B, Eigen::ComputeFullU);
        VecX x0 = sys.state(sp.q, svd.matrixU().col(E.cols() - 1));
        if (!correct(sys, x0, ts)) continue;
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
        curve.fixed = families[f] < 0 ? -1 : cols[eff[families[f]]];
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
  r.continuation_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - trace_start).count();

  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.samples_per_second = r.seconds > 0.0 ? static_cast<double>(r.samples) / r.seconds : 0.0;
  return r;
}

}  // namespace rs
