// Workspace by dense sampling: chunks of samples on worker threads into one shared voxel box
// (and per-thread maps of the voxels outside it, merged at the end); the samples with small σ_m
// handed to the singular set's refinement and continuation (engine/solve/singular_set.cpp; see
// workspace.hpp).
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
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

namespace rs {

namespace {

constexpr long long kChunk = 4096;       // samples per chunk (one generator each)
constexpr long long kPilot = 4096;       // samples of the pilot run (extent, rank, threshold)
constexpr int kPilotRank = 256;          // pilot samples whose J_p's rank is taken (by SVD) at most
constexpr int kKeyBits = 21;             // bits per axis of a voxel key
constexpr long long kKeyBias = 1LL << (kKeyBits - 1);
constexpr std::size_t kDenseCells = std::size_t(1) << 23;  // voxels of the dense box at most (64 MB)

/// splitmix64 output of a counter: a uniform double in [0, 1).
double splitmix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

/// splitmix64 step: a uniform double in [0, 1).
double uniform(std::uint64_t& state) { return splitmix(state += 0x9e3779b97f4a7c15ULL); }

/// Draw t (from 0) of the generator started at state: splitmix64 is a counter, state + (t + 1) γ
/// mixed, so a sample's coordinates can be drawn in any order, and only those needed.
double uniformAt(std::uint64_t state, std::uint64_t t) { return splitmix(state + (t + 1) * 0x9e3779b97f4a7c15ULL); }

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

/// The lattice index of p along axis a: round((p_a − anchor_a) / v) (by adding and taking off
/// 1.5 · 2^52: to the nearest, ties to even; IEEE arithmetic, no -ffast-math), clamped to 21 bits,
/// [−2^20, 2^20).
long long latticeIndex(const Vec3& p, const Vec3& anchor, double v, int a) {
  constexpr double kRound = 0x1.8p52, kFar = 0x1p30;
  const double x = std::clamp((p[a] - anchor[a]) / v, -kFar, kFar);
  return std::clamp<long long>(static_cast<long long>((x + kRound) - kRound), -kKeyBias, kKeyBias - 1);
}

/// The key of a voxel: its lattice indices, biased by 2^20, 21 bits each.
std::uint64_t voxelKey(const long long (&i)[3]) {
  std::uint64_t key = 0;
  for (int a = 0; a < 3; ++a) key |= static_cast<std::uint64_t>(i[a] + kKeyBias) << (kKeyBits * a);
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

/// The voxels of the box the pilot run saw, padded, in one array that all threads share: a
/// sample adds one to its voxel's count and raises its largest w, atomically when several
/// threads run (a sum and a maximum do not depend on the order: nor does the result). A sample
/// outside the box goes to its thread's CellMap. Calloc'd: the pages are zero until touched.
class DenseCells {
 public:
  /// The lattice box [lo, hi] (indices per axis); empty when it has more than `max_cells`.
  DenseCells(const long long (&lo)[3], const long long (&hi)[3], std::size_t max_cells) {
    std::size_t n = 1;
    for (int a = 0; a < 3; ++a) {
      base_[a] = lo[a];
      dims_[a] = hi[a] - lo[a] + 1;
      n *= static_cast<std::size_t>(std::max(0LL, dims_[a]));
      if (n > max_cells) return;
    }
    cells_.reset(static_cast<Cell*>(std::calloc(n, sizeof(Cell))));
  }
  /// The cell of lattice indices i, or null outside the box.
  Cell* at(const long long (&i)[3]) const {
    if (!cells_) return nullptr;
    long long n = 0;
    for (int a = 2; a >= 0; --a) {
      const long long l = i[a] - base_[a];
      if (l < 0 || l >= dims_[a]) return nullptr;
      n = n * dims_[a] + l;
    }
    return cells_.get() + n;
  }
  /// One more hit with manipulability w in cell c, atomically or not.
  static void add(Cell& c, float w, bool atomic) {
    if (!atomic) {
      ++c.hits;
      c.w = std::max(c.w, w);
      return;
    }
    std::atomic_ref<std::uint32_t>(c.hits).fetch_add(1, std::memory_order_relaxed);
    std::atomic_ref<float> cw(c.w);
    for (float cur = cw.load(std::memory_order_relaxed); cur < w && !cw.compare_exchange_weak(cur, w, std::memory_order_relaxed);) {
    }
  }
  bool empty() const { return !cells_; }
  long long base(int a) const { return base_[a]; }
  long long dim(int a) const { return dims_[a]; }
  const Cell* data() const { return cells_.get(); }

 private:
  struct Free {
    void operator()(Cell* c) const { std::free(c); }
  };
  long long base_[3] = {0, 0, 0}, dims_[3] = {0, 0, 0};
  std::unique_ptr<Cell[], Free> cells_;
};

/// Everything one thread accumulates.
struct Accumulator {
  CellMap cells;  // voxels outside the dense box
  long long accepted = 0, rejected_loops = 0, rejected_limits = 0, rejected_filter = 0, candidates = 0;
  double reach = 0.0, reach_origin = 0.0, w_max = 0.0;
  long long kmin[3] = {kKeyBias, kKeyBias, kKeyBias}, kmax[3] = {-kKeyBias, -kKeyBias, -kKeyBias};  // lattice box of the hits
};

/// Distance of p from the first joint's axis (or its point when the axis is zero).
double axisDistance(const Vec3& p, const Vec3& point, const Vec3& axis) {
  const Vec3 d = p - point;
  return (d - d.dot(axis) * axis).norm();
}

/// J_p J_pᵀ = Σ_j c_j c_jᵀ of the columns c_j of a chain (the zero columns left out).
Mat3 outerSum(const std::vector<Vec3>& columns) {
  double xx = 0.0, xy = 0.0, xz = 0.0, yy = 0.0, yz = 0.0, zz = 0.0;
  for (const Vec3& c : columns) {
    xx += c.x() * c.x(), xy += c.x() * c.y(), xz += c.x() * c.z();
    yy += c.y() * c.y(), yz += c.y() * c.z(), zz += c.z() * c.z();
  }
  Mat3 S;
  S << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return S;
}

/// w = σ_1 ⋯ σ_m from JJt = J_p J_pᵀ, and whether σ_m < threshold. For m = 3
///   w = sqrt(det JJt),  σ_3² = λ_min = det / (λ_2 λ_3) ≥ det / e_2,
///   e_2 = λ_1λ_2 + λ_1λ_3 + λ_2λ_3 (the sum of the principal 2 × 2 minors),
/// so det > t² e_2 says σ_3 > t without the eigenvalues; and as e_2 ≤ 3 λ_2λ_3 (λ_1 smallest),
/// σ_3² ≤ 3 det / e_2: 3 det < t² e_2 says σ_3 < t. The eigenvalues are computed only between.
void manipulability(const Mat3& JJt, int m, double threshold, double& w, bool& below) {
  if (m == 3) {
    const double det = JJt.determinant();
    w = std::sqrt(std::max(0.0, det));
    const double e2 = JJt(0, 0) * JJt(1, 1) - JJt(0, 1) * JJt(1, 0) + JJt(0, 0) * JJt(2, 2) - JJt(0, 2) * JJt(2, 0) +
                      JJt(1, 1) * JJt(2, 2) - JJt(1, 2) * JJt(2, 1);
    const double t2e2 = threshold * threshold * e2;
    if (det > t2e2 * (1.0 + 1e-9)) {
      below = false;
      return;
    }
    if (3.0 * det < t2e2 * (1.0 - 1e-9)) {
      below = true;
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
    int ranked = 0;
    for (long long s = 0; s < n; ++s) {
      for (std::size_t c = 0; c < cols.size(); ++c) q[cols[c]] = lo[c] + (hi[c] - lo[c]) * uniform(rng);
      if (pilot.close(q) != PositionEvaluator::Closure::Ok) continue;
      const Vec3 p = pilot.evaluate(q);
      lo_p = lo_p.cwiseMin(p);
      hi_p = hi_p.cwiseMax(p);
      pilot_reach = std::max(pilot_reach, axisDistance(p, r.axis_point, r.axis));
      if (ranked < kPilotRank && rank < 3) {  // the generic rank, almost surely at the first sample already
        ++ranked;
        Eigen::JacobiSVD<Mat3X> svd(pilot.jacobian());
        const auto sv = svd.singularValues();
        int rk = 0;
        for (int i = 0; i < sv.size(); ++i) rk += sv[i] > 1e-9 * std::max(1.0, sv[0]) ? 1 : 0;
        rank = std::max(rank, std::min(rk, 3));
      }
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
  // Open tree: one pass along the path (ChainKinematics), and without a filter only the
  // coordinates that move the frame are drawn, the others when a sample is kept for refinement
  // (the generator is a counter: sample s, coordinate c is draw s · cols + c either way).
  const bool use_chain = ChainKinematics::applies(m, r.frame_index);
  std::vector<int> chain_cols;  // indices into cols of the chain's coordinates
  if (use_chain) {
    const ChainKinematics chain(m, r.frame_index);
    for (int i : chain.coordinates()) chain_cols.push_back(static_cast<int>(std::find(cols.begin(), cols.end(), i) - cols.begin()));
  }
  const bool lazy = use_chain && !o.filter;
  const std::uint64_t ncols = cols.size();
  // The dense box: the pilot's, padded by 4 % of the extent and two voxels on every side.
  long long box_lo[3], box_hi[3];
  for (int a = 0; a < 3; ++a) {
    const double pad = 0.04 * extent + 2.0 * v;
    box_lo[a] = latticeIndex(Vec3::Constant(lo_p[a] - pad), Vec3::Constant(anchor[a]), v, a);
    box_hi[a] = latticeIndex(Vec3::Constant(hi_p[a] + pad), Vec3::Constant(anchor[a]), v, a);
  }
  const DenseCells dense(box_lo, box_hi, kDenseCells);
  const bool atomic = threads > 1;
  runThreads(threads, [&](int t) {
    PositionEvaluator ev(problem);
    ChainKinematics chain(m, r.frame_index);
    Mat3 JJt;
    Accumulator& a = acc[t];
    if (dense.empty()) a.cells.reserve(1 << 16);
    double reach2 = 0.0, reach_origin2 = 0.0;  // squared: the square root once at the end
    Cell* pending = nullptr;                   // the dense cell of the last sample, not yet added
    float pending_w = 0.0f;
    VecX q = m.q_init;
    for (long long chunk = next++; chunk < nchunks; chunk = next++) {
      const std::uint64_t rng = chunkState(o.seed, chunk);
      const long long n = std::min(kChunk, o.samples - chunk * kChunk);
      for (long long s = 0; s < n; ++s) {
        const std::uint64_t t0 = static_cast<std::uint64_t>(s) * ncols;
        auto draw = [&](std::size_t c) { q[cols[c]] = lo[c] + (hi[c] - lo[c]) * uniformAt(rng, t0 + c); };
        if (lazy) {
          for (int c : chain_cols) draw(c);
        } else {
          for (std::size_t c = 0; c < cols.size(); ++c) draw(c);
        }
        const PositionEvaluator::Closure closure = ev.close(q);
        if (closure == PositionEvaluator::Closure::NoClose) { ++a.rejected_loops; continue; }
        if (closure == PositionEvaluator::Closure::Limits) { ++a.rejected_limits; continue; }
        if (o.filter && !o.filter(q)) { ++a.rejected_filter; continue; }
        Vec3 p;
        if (use_chain) {
          p = chain.evaluate(q);
          JJt = outerSum(chain.columns());
        } else {
          p = ev.evaluate(q);
          JJt.noalias() = ev.jacobian() * ev.jacobian().transpose();
        }
        double w = 0.0;
        bool below = false;
        manipulability(JJt, rank, r.singular_threshold, w, below);
        ++a.accepted;
        long long key[3];
        for (int x = 0; x < 3; ++x) {
          key[x] = latticeIndex(p, anchor, v, x);
          a.kmin[x] = std::min(a.kmin[x], key[x]), a.kmax[x] = std::max(a.kmax[x], key[x]);
        }
        if (Cell* cell = dense.at(key)) {
          // Added with the next sample's: its cache line is fetched meanwhile (a random voxel
          // of a box of megabytes is a cache miss).
          __builtin_prefetch(cell, 1);
          if (pending) DenseCells::add(*pending, pending_w, atomic);
          pending = cell, pending_w = static_cast<float>(w);
        } else {
          Cell& c = a.cells[voxelKey(key)];
          ++c.hits;
          c.w = std::max(c.w, static_cast<float>(w));
        }
        a.w_max = std::max(a.w_max, w);
        const Vec3 d = p - r.axis_point;
        reach2 = std::max(reach2, (d - d.dot(r.axis) * r.axis).squaredNorm());
        reach_origin2 = std::max(reach_origin2, p.squaredNorm());
        if (below) {
          ++a.candidates;
          if (static_cast<long long>(candidates[chunk].size()) < cap) {
            if (lazy)
              for (std::size_t c = 0; c < cols.size(); ++c) draw(c);
            candidates[chunk].push_back(q);
          }
        }
      }
    }
    if (pending) DenseCells::add(*pending, pending_w, atomic);
    a.reach = std::sqrt(reach2);
    a.reach_origin = std::sqrt(reach_origin2);
  });

  // ---- merge: the grid is the lattice box of the hits, filled from the dense box and the
  // threads' maps of the voxels outside it
  long long kmin[3], kmax[3];
  for (int x = 0; x < 3; ++x) kmin[x] = kKeyBias, kmax[x] = -kKeyBias;
  for (Accumulator& a : acc) {
    r.accepted += a.accepted;
    r.rejected_loops += a.rejected_loops;
    r.rejected_limits += a.rejected_limits;
    r.rejected_filter += a.rejected_filter;
    r.singular_candidates += a.candidates;
    r.reach = std::max(r.reach, a.reach);
    r.reach_origin = std::max(r.reach_origin, a.reach_origin);
    r.max_manipulability = std::max(r.max_manipulability, a.w_max);
    for (int x = 0; x < 3; ++x) kmin[x] = std::min(kmin[x], a.kmin[x]), kmax[x] = std::max(kmax[x], a.kmax[x]);
  }
  r.samples = o.samples;
  if (r.accepted == 0) throw std::runtime_error("workspace: no sample closes the loops within the limits (or passes the filter)");

  VoxelGrid& g = r.grid;
  g.size = v;
  for (int a = 0; a < 3; ++a) {
    g.dims[a] = static_cast<int>(kmax[a] - kmin[a] + 1);
    g.origin[a] = anchor[a] + v * static_cast<double>(kmin[a]);
  }
  const std::size_t total = static_cast<std::size_t>(g.dims[0]) * g.dims[1] * g.dims[2];
  g.hits.assign(total, 0);
  g.manipulability.assign(total, 0.0f);
  if (!dense.empty()) {
    // The rows of the dense box inside the grid (all of it holds the hits in the box).
    long long from[3], to[3];
    for (int a = 0; a < 3; ++a) from[a] = std::max(kmin[a], dense.base(a)), to[a] = std::min(kmax[a], dense.base(a) + dense.dim(a) - 1);
    if (from[0] <= to[0] && from[1] <= to[1] && from[2] <= to[2])
      for (long long k = from[2]; k <= to[2]; ++k)
        for (long long j = from[1]; j <= to[1]; ++j) {
          const Cell* src = dense.data() + ((k - dense.base(2)) * dense.dim(1) + (j - dense.base(1))) * dense.dim(0) + (from[0] - dense.base(0));
          const std::size_t dst = g.index(static_cast<int>(from[0] - kmin[0]), static_cast<int>(j - kmin[1]), static_cast<int>(k - kmin[2]));
          for (long long i = 0; i <= to[0] - from[0]; ++i) {
            g.hits[dst + i] = src[i].hits;
            g.manipulability[dst + i] = src[i].w;
          }
        }
  }
  for (Accumulator& a : acc) {
    a.cells.forEach([&](std::uint64_t key, const Cell& c) {
      const std::size_t n = g.index(static_cast<int>(keyAxis(key, 0) - kmin[0]), static_cast<int>(keyAxis(key, 1) - kmin[1]),
                                    static_cast<int>(keyAxis(key, 2) - kmin[2]));
      g.hits[n] += c.hits;
      g.manipulability[n] = std::max(g.manipulability[n], c.w);
    });
    a.cells.clear();
  }

  // Boundary: an occupied voxel with an empty face neighbour; an axis one voxel thick is the
  // plane of a planar workspace and does not count.
  int thin = 0;
  for (int a = 0; a < 3; ++a) thin += g.dims[a] == 1 ? 1 : 0;
  r.dimension = std::min(3 - thin, rank);  // a 1-dof mechanism traces a curve
  const std::uint32_t* h = g.hits.data();
  const std::size_t sy = g.dims[0], sz = sy * g.dims[1];  // strides of j and k
  for (int k = 0; k < g.dims[2]; ++k)
    for (int j = 0; j < g.dims[1]; ++j) {
      const std::size_t row = g.index(0, j, k);
      for (int i = 0; i < g.dims[0]; ++i) {
        const std::size_t n = row + i;
        if (!h[n]) continue;
        ++r.occupied;
        const bool edge = (g.dims[0] > 1 && (i == 0 || !h[n - 1] || i + 1 == g.dims[0] || !h[n + 1])) ||
                          (g.dims[1] > 1 && (j == 0 || !h[n - sy] || j + 1 == g.dims[1] || !h[n + sy])) ||
                          (g.dims[2] > 1 && (k == 0 || !h[n - sz] || k + 1 == g.dims[2] || !h[n + sz]));
        if (edge) r.boundary.push_back(n);
      }
    }
  r.volume = static_cast<double>(r.occupied) * std::pow(v, r.dimension);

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
