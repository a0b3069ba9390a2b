// Workspace by dense sampling: chunks of samples on worker threads, voxel accumulators merged
// at the end; the samples with small σ_m handed to the singular set's refinement and
// continuation (engine/solve/singular_set.cpp; see workspace.hpp).
#include "engine/solve/workspace.hpp"

#include "engine/solve/kinematics.hpp"
#include "engine/solve/singular_set.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

namespace rs {

namespace {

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

/// Voxel key → Cell: open addressing with linear probing in a power-of-two table (a key has
/// 63 bits; ~0 marks an empty slot), grown at half full. No allocation per voxel.
class CellMap {
 public:
  /// The cell of a key, inserted empty when new.
  Cell& operator[](std::uint64_t key) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    std::size_t i = slot(key);
    while (slots_[i].key != kEmpty && slots_[i].key != key) i = (i + 1) & (slots_.size() - 1);
    if (slots_[i].key == kEmpty) slots_[i].key = key, ++size_;
    return slots_[i].cell;
  }
  /// Occupied cells.
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  /// Room for n cells without growing.
  void reserve(std::size_t n) {
    while (slots_.size() < 2 * n) grow();
  }
  /// f(key, cell) for every cell, in table order.
  template <class F>
  void forEach(F&& f) const {
    for (const Slot& s : slots_)
      if (s.key != kEmpty) f(s.key, s.cell);
  }
  void swap(CellMap& o) {
    slots_.swap(o.slots_);
    std::swap(size_, o.size_);
    std::swap(shift_, o.shift_);
  }
  void clear() { slots_.clear(), size_ = 0, shift_ = 64; }

 private:
  static constexpr std::uint64_t kEmpty = ~0ULL;
  struct Slot {
    std::uint64_t key = kEmpty;
    Cell cell;
  };
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ULL) >> shift_);  // Fibonacci hashing: the top bits
  }
  void grow() {
    std::vector<Slot> old(std::max<std::size_t>(64, 2 * slots_.size()));
    old.swap(slots_);
    shift_ = 64 - std::countr_zero(slots_.size());
    size_ = 0;
    for (const Slot& s : old)
      if (s.key != kEmpty) (*this)[s.key] = s.cell;
  }
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  int shift_ = 64;  // 64 − log2(slots)
};

/// Everything one thread accumulates.
struct Accumulator {
  CellMap cells;
  long long accepted = 0, rejected_loops = 0, rejected_limits = 0, rejected_filter = 0, candidates = 0;
  double reach = 0.0, reach_origin = 0.0, w_max = 0.0;
};

/// Distance of p from the first joint's axis (or its point when the axis is zero).
double axisDistance(const Vec3& p, const Vec3& point, const Vec3& axis) {
  const Vec3 d = p - point;
  return (d - d.dot(axis) * axis).norm();
}

/// The frame's position and J_p J_pᵀ on an open tree in one pass along the path ground → frame
/// (the links off the path do not move the frame, and their columns of J_p are zero): no 6 × n
/// Jacobian, no frame transform of it, no FK of the rest of the tree.
class ChainSampler {
 public:
  /// For the frame of an open tree.
  ChainSampler(const Model& m, int frame) : m_(m), frame_pose_(m.frame_pose[frame]) {
    for (int k = m.frame_link[frame]; k > 0; k = m.link_parent[k]) path_.push_back(k);
    std::reverse(path_.begin(), path_.end());
    pose_.resize(path_.size());
  }

  /// True when no two links on the path share a coordinate (each column of J_p is one joint's).
  static bool applies(const Model& m, int frame) {
    std::vector<int> seen;
    for (int k = m.frame_link[frame]; k > 0; k = m.link_parent[k]) {
      if (m.link_q[k] < 0) continue;
      if (std::find(seen.begin(), seen.end(), m.link_q[k]) != seen.end()) return false;
      seen.push_back(m.link_q[k]);
    }
    return true;
  }

  /// p = p_0F(q) and JJt = J_p J_pᵀ = Σ_j c_j c_jᵀ over the joints j on the path, with
  ///   c_j = v_j + ω_j × p = R_0j v_Sj + ω_j × (p − p_0j),  ω_j = R_0j ω_Sj
  /// the joint's screw ξ_j = Ad_{T_0j} S_j taken at the frame's point (= R_0F × the linear rows
  /// of the body Jacobian's column j).
  Vec3 evaluate(const VecX& q, Mat3& JJt) {
    SE3 T;  // T_0k = T_0,parent · M_k · exp([S_k] q_k), as forwardKinematics
    for (std::size_t n = 0; n < path_.size(); ++n) {
      const int k = path_[n], i = m_.link_q[k];
      T = i < 0 ? T * m_.link_M[k] : T * m_.link_motion[k].at(q[i]);
      pose_[n] = T;
    }
    const Vec3 p = T.act(frame_pose_.p);
    JJt.setZero();
    for (std::size_t n = 0; n < path_.size(); ++n) {
      const int k = path_[n];
      if (m_.link_q[k] < 0) continue;
      const Vec3 w = pose_[n].R * m_.link_S[k].head<3>();
      const Vec3 c = pose_[n].R * m_.link_S[k].tail<3>() + w.cross(p - pose_[n].p);
      JJt.noalias() += c * c.transpose();
    }
    return p;
  }

 private:
  const Model& m_;
  SE3 frame_pose_;
  std::vector<int> path_;   // links ground → frame
  std::vector<SE3> pose_;   // T_0k along the path
};

/// w = σ_1 ⋯ σ_m from JJt = J_p J_pᵀ, and whether σ_m < threshold. For m = 3
///   w = sqrt(det JJt),  σ_3² = λ_min = det / (λ_2 λ_3) ≥ det / e_2,
///   e_2 = λ_1λ_2 + λ_1λ_3 + λ_2λ_3 (the sum of the principal 2 × 2 minors),
/// so det > t² e_2 says σ_3 > t without the eigenvalues; they are computed only otherwise.
void manipulability(const Mat3& JJt, int m, double threshold, double& w, bool& below) {
  if (m == 3) {
    const double det = JJt.determinant();
    w = std::sqrt(std::max(0.0, det));
    const double e2 = JJt(0, 0) * JJt(1, 1) - JJt(0, 1) * JJt(1, 0) + JJt(0, 0) * JJt(2, 2) - JJt(0, 2) * JJt(2, 0) +
                      JJt(1, 1) * JJt(2, 2) - JJt(1, 2) * JJt(2, 1);
    if (det > threshold * threshold * e2 * (1.0 + 1e-9)) {
      below = false;
      return;
    }
  }
  // Eigenvalues of J_p J_pᵀ (ascending) are σ_3², σ_2², σ_1².
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(JJt, Eigen::EigenvaluesOnly);
  const Vec3 lambda = eig.eigenvalues();
  double prod = 1.0, sigma_m = 0.0;
  for (int i = 0; i < m; ++i) {
    sigma_m = std::sqrt(std::max(0.0, lambda[2 - i]));
    prod *= sigma_m;
  }
  if (m < 3) w = m == 0 ? 0.0 : prod;
  below = sigma_m < threshold;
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

  SingularSetProblem problem;
  problem.model = &m;
  problem.frame = r.frame_index;
  problem.cols = cols;
  problem.lo = lo;
  problem.hi = hi;

  // ---- pilot: extent (voxel size), generic rank of J_p, reach (σ threshold)
  PositionEvaluator pilot(problem);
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
      if (pilot.close(q) != PositionEvaluator::Closure::Ok) continue;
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
  const bool use_chain = !loops && ChainSampler::applies(m, r.frame_index);  // open tree: one pass along the path
  runThreads(threads, [&](int t) {
    PositionEvaluator ev(problem);
    ChainSampler chain(m, r.frame_index);
    Mat3 JJt;
    Accumulator& a = acc[t];
    a.cells.reserve(1 << 16);
    VecX q = m.q_init;
    for (long long chunk = next++; chunk < nchunks; chunk = next++) {
      std::uint64_t rng = chunkState(o.seed, chunk);
      const long long n = std::min(kChunk, o.samples - chunk * kChunk);
      for (long long s = 0; s < n; ++s) {
        for (std::size_t c = 0; c < cols.size(); ++c) q[cols[c]] = lo[c] + (hi[c] - lo[c]) * uniform(rng);
        const PositionEvaluator::Closure closure = ev.close(q);
        if (closure == PositionEvaluator::Closure::NoClose) { ++a.rejected_loops; continue; }
        if (closure == PositionEvaluator::Closure::Limits) { ++a.rejected_limits; continue; }
        if (o.filter && !o.filter(q)) { ++a.rejected_filter; continue; }
        Vec3 p;
        if (use_chain) {
          p = chain.evaluate(q, JJt);
        } else {
          p = ev.evaluate(q);
          JJt.noalias() = ev.jacobian() * ev.jacobian().transpose();
        }
        double w = 0.0;
        bool below = false;
        manipulability(JJt, rank, r.singular_threshold, w, below);
        ++a.accepted;
        Cell& cell = a.cells[voxelKey(p, anchor, v)];
        ++cell.hits;
        cell.w = std::max(cell.w, static_cast<float>(w));
        a.w_max = std::max(a.w_max, w);
        a.reach = std::max(a.reach, axisDistance(p, r.axis_point, r.axis));
        a.reach_origin = std::max(a.reach_origin, p.norm());
        if (below) {
          ++a.candidates;
          if (static_cast<long long>(candidates[chunk].size()) < cap) candidates[chunk].push_back(q);
        }
      }
    }
  });

  // ---- merge
  CellMap cells;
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
    a.cells.forEach([&](std::uint64_t key, const Cell& c) {
      Cell& to = cells[key];
      to.hits += c.hits;
      to.w = std::max(to.w, c.w);
    });
    a.cells.clear();
  }
  r.samples = o.samples;
  if (cells.empty()) throw std::runtime_error("workspace: no sample closes the loops within the limits (or passes the filter)");

  VoxelGrid& g = r.grid;
  long long kmin[3], kmax[3];
  for (int a = 0; a < 3; ++a) kmin[a] = std::numeric_limits<long long>::max(), kmax[a] = std::numeric_limits<long long>::min();
  cells.forEach([&](std::uint64_t key, const Cell&) {
    for (int a = 0; a < 3; ++a) kmin[a] = std::min(kmin[a], keyAxis(key, a)), kmax[a] = std::max(kmax[a], keyAxis(key, a));
  });
  g.size = v;
  for (int a = 0; a < 3; ++a) {
    g.dims[a] = static_cast<int>(kmax[a] - kmin[a] + 1);
    g.origin[a] = anchor[a] + v * static_cast<double>(kmin[a]);
  }
  const std::size_t total = static_cast<std::size_t>(g.dims[0]) * g.dims[1] * g.dims[2];
  g.hits.assign(total, 0);
  g.manipulability.assign(total, 0.0f);
  cells.forEach([&](std::uint64_t key, const Cell& c) {
    const std::size_t n = g.index(static_cast<int>(keyAxis(key, 0) - kmin[0]), static_cast<int>(keyAxis(key, 1) - kmin[1]),
                                  static_cast<int>(keyAxis(key, 2) - kmin[2]));
    g.hits[n] = c.hits;
    g.manipulability[n] = c.w;
  });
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

  // ---- singular set: candidates refined onto it, curves traced from them (singular_set.hpp)
  std::vector<VecX> todo;
  for (auto& list : candidates)
    for (VecX& q : list) todo.push_back(std::move(q));
  problem.rank = rank;
  problem.extent = extent;
  for (std::size_t c = 0; c < cols.size(); ++c)  // the coordinates that move the frame
    if (column_norm[c] > 1e-12 * std::max(1.0, column_norm.maxCoeff())) problem.eff.push_back(static_cast<int>(c));
  if (rank == 3) {
    problem.E = Mat3::Identity();
  } else if (rank == 2) {
    Eigen::SelfAdjointEigenSolver<Mat3> eig(scatter);
    if (eig.eigenvalues()[0] <= 1e-20 * eig.eigenvalues()[2]) problem.E = eig.eigenvectors().rightCols<2>();  // a fixed plane
  }
  r.singular = refineSingularPoints(problem, todo, o.refine_steps, threads);
  const auto trace_start = std::chrono::steady_clock::now();
  traceSingularCurves(problem, o, r);
  r.continuation_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - trace_start).count();

  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.samples_per_second = r.seconds > 0.0 ? static_cast<double>(r.samples) / r.seconds : 0.0;
  return r;
}

}  // namespace rs
