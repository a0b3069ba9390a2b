// The per-sample path of the low-level dynamics allocates nothing: a replaced global operator
// new counts every heap allocation in this test binary, and the HR120's low level runs 100
// samples of its pick motion (constraint solve, Γ, γ, RNEA, main-joint torques) with none after
// the first. Also: the allocation-free least-norm solver gives Eigen's complete orthogonal
// decomposition's answer, rank-deficient matrices included.
#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/least_squares.hpp"
#include "engine/solve/loops.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <vector>
#include <new>

// Eigen allocates with malloc, not new: both are replaced here. The C allocator is interposed
// by defining malloc and its kin in the executable (glibc looks them up there first), each
// counting and forwarding to glibc's own __libc_* functions.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t align, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(align, size);
}
void* memalign(std::size_t align, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(align, size);
}
int posix_memalign(void** out, std::size_t align, std::size_t size) {
  ++g_allocations;
  *out = __libc_memalign(align, size);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* p) { __libc_free(p); }
}

// Every form of new in this binary ends here (the array and nothrow forms call these).
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = __libc_malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  ++g_allocations;
  if (void* p = __libc_memalign(static_cast<std::size_t>(align), size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }

namespace rs {
namespace {

const Scene& hr120() {
  static const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
  return scene;
}

LevelOverrides everyModule(Level l) { return {{"", l}, {"base", l}, {"wrist", l}}; }

/// Heap allocations made by 100 samples of the pick motion after the first, at the spacing of
/// a `spacing`-sample run of the whole motion.
long allocationsAfterTheFirstSample(const Model& m, int spacing) {
  const Motion motion = loadSceneMotion(hr120(), "pick");
  DynamicsSampler sampler(m, motion);
  auto time = [&](int k) { return motion.start_time() + motion.duration() * k / (spacing - 1); };
  sampler.sample(time(0));
  const long before = g_allocations.load();
  for (int k = 1; k < 100; ++k) sampler.sample(time(k));
  const long after = g_allocations.load();
  EXPECT_EQ(sampler.samples, 100);
  return after - before;
}

TEST(Allocation, TheCounterSeesEigenAndTheStandardLibraryAllocate) {
  // The tests below cannot pass by a blind counter: Eigen (malloc) and std (new) both count.
  long before = g_allocations.load();
  VecX v(100);
  v.setZero();
  EXPECT_GT(g_allocations.load(), before);
  before = g_allocations.load();
  std::vector<int> w(100, 1);
  EXPECT_GT(g_allocations.load(), before);
  EXPECT_EQ(v.size() + w[0], 101);
}

TEST(Allocation, HR120LowLevelDynamicsAllocatesNothingAfterTheFirstSample) {
  const Model m = compile(flatten(hr120(), everyModule(Level::Low)));
  ASSERT_GT(m.ngear, 0);
  ASSERT_GT(m.ncut, 0);
  EXPECT_EQ(allocationsAfterTheFirstSample(m, 1000), 0);
}

TEST(Allocation, HR120LowLevelDynamicsAllocatesNothingAtTheDefault101SampleSpacing) {
  // Long steps: more Newton steps per sample, the predictor held back; still nothing allocated.
  const Model m = compile(flatten(hr120(), everyModule(Level::Low)));
  EXPECT_EQ(allocationsAfterTheFirstSample(m, 101), 0);
}

TEST(Allocation, FocusedHR120RunsAllocateNothingAfterTheFirstSample) {
  EXPECT_EQ(allocationsAfterTheFirstSample(compile(flatten(hr120(), {{"base", Level::High}, {"wrist", Level::Low}})), 1000), 0);
  EXPECT_EQ(allocationsAfterTheFirstSample(compile(flatten(hr120(), {{"base", Level::Low}, {"wrist", Level::High}})), 1000), 0);
  EXPECT_EQ(allocationsAfterTheFirstSample(compile(flatten(hr120(), everyModule(Level::High))), 1000), 0);
}

/// The HR120 with losses everywhere: bearing friction on every joint and rotor, every mesh at
/// η = 0.96, η' = 0.93; the motion carrying the rated payload (engine/solve/losses.hpp).
Scene hr120WithLosses() {
  Scene s = hr120();
  std::vector<Module*> stack{&s.top};
  while (!stack.empty()) {
    Module* m = stack.back();
    stack.pop_back();
    for (Joint& j : m->joints)
      if (j.type != JointType::Fixed) j.friction = Friction{0.5, 2.0, 0.01};
    for (Link& l : m->links)
      if (l.motor) l.motor->friction = Friction{0.004, 0.4, 1.0};
    for (Mesh& mesh : m->meshes) {
      mesh.efficiency = 0.96;
      mesh.reverse_efficiency = 0.93;
    }
    for (Module& sub : m->modules) stack.push_back(&sub);
  }
  return s;
}

TEST(Allocation, LossesAndAPayloadAllocateNothingAfterTheFirstSampleAtEveryLevel) {
  const Scene scene = hr120WithLosses();
  const Motion motion = loadSceneMotion(scene, "pick_rated");
  for (const LevelOverrides& levels : {everyModule(Level::Low), everyModule(Level::Intermediate), everyModule(Level::High),
                                       LevelOverrides{{"base", Level::High}, {"wrist", Level::Low}}}) {
    const Model m = compile(flatten(scene, levels));
    DynamicsSampler sampler(m, motion, DynamicsRequest{true});
    auto time = [&](int k) { return motion.start_time() + motion.duration() * k / 999.0; };
    sampler.sample(time(0));
    const long before = g_allocations.load();
    // Across the payload's pick at 0.45 s: samples 0 … 199 of 1000 over 4 s.
    for (int k = 1; k < 200; ++k) sampler.sample(time(k));
    EXPECT_EQ(g_allocations.load() - before, 0);
    EXPECT_EQ(sampler.payload, m.findPayload("rated"));
  }
}

TEST(Allocation, LoopSolveVelocityAndAccelerationMapsAllocateNothing) {
  const Model m = compile(flatten(hr120(), everyModule(Level::Low)));
  Data data(m);
  VecX q = m.q_init, qd = VecX::Zero(m.nq);
  for (int c = 0; c < static_cast<int>(m.independent.size()); ++c) qd[m.independent[c]] = 0.3 + 0.1 * c;
  const long before = g_allocations.load();
  for (int k = 0; k < 100; ++k) {
    for (int i : m.independent) q[i] += 1e-3;
    ASSERT_TRUE(solveLoops(m, data, q).converged);
    loopVelocityMap(m, data, q);
    completeVelocity(m, data, qd);
    loopAccelerationBias(m, data, q, qd);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(MinNormLeastSquares, GivesTheLeastNormLeastSquaresSolutionOfEigensDecomposition) {
  std::srand(7);
  // Every shape from 1 × 1 to 9 × 8, so that tall matrices of full column rank (its own pivoted QR)
  // and wide or deficient ones (Eigen's decomposition) are all met.
  for (int trial = 0; trial < 72; ++trial) {
    const int rows = 1 + trial % 9, cols = 1 + (trial / 9) % 8;
    // Rank-deficient on purpose for a third of the trials: A = B C with an inner size below both.
    const int inner = trial % 3 == 0 ? std::max(1, std::min(rows, cols) - 1) : std::max(rows, cols);
    const MatX A = MatX::Random(rows, inner) * MatX::Random(inner, cols);
    const VecX b = VecX::Random(rows);
    Eigen::CompleteOrthogonalDecomposition<MatX> cod;
    cod.setThreshold(1e-10);
    cod.compute(A);
    const VecX expected = cod.solve(b);
    MinNormLeastSquares solver(rows, cols);
    solver.factor(A);
    VecX x(cols);
    solver.solve(b, x);
    EXPECT_EQ(solver.rank(), cod.rank()) << "trial " << trial;
    EXPECT_LT((x - expected).norm(), 1e-10 * std::max(1.0, expected.norm())) << "trial " << trial << " (" << rows
                                                                               << " × " << cols << ")";
  }
}

}  // namespace
}  // namespace rs
