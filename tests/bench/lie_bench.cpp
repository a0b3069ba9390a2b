// Benchmarks of the Lie group core (engine/lie/se3): exp, log, the adjoint maps applied to a
// vector, and composition. Inputs cycle through a table of random samples (small enough to
// stay in L1) so nothing is a compile-time constant; results go through DoNotOptimize.
#include "engine/lie/se3.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace rs;

constexpr std::size_t kN = 256;  // a power of two: index with i & (kN − 1)
constexpr std::size_t kMask = kN - 1;

struct Inputs {
  std::vector<Vec6> twists;       // |ω| uniform in (0, π), v ~ N(0, 1)
  std::vector<Vec6> twistsNearPi;  // |ω| in (π − 1e-2, π): logSO3's symmetric-part branch
  std::vector<Vec6> wrenches;
  std::vector<SE3> poses;
  std::vector<SE3> posesNearPi;

  Inputs() {
    std::mt19937 rng(2024);
    std::normal_distribution<double> n;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto vec3 = [&] { return Vec3(n(rng), n(rng), n(rng)); };
    auto twist = [&](double theta) {
      Vec6 V;
      V.head<3>() = theta * vec3().normalized();
      V.tail<3>() = vec3();
      return V;
    };
    for (std::size_t i = 0; i < kN; ++i) {
      twists.push_back(twist(M_PI * u(rng)));
      twistsNearPi.push_back(twist(M_PI - 1e-2 * u(rng)));
      Vec6 F;
      F << vec3(), vec3();
      wrenches.push_back(F);
      poses.push_back(expSE3(twists.back()));
      posesNearPi.push_back(expSE3(twistsNearPi.back()));
    }
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

void BM_ExpSE3(benchmark::State& state) {
  const auto& V = inputs().twists;
  std::size_t i = 0;
  for (auto _ : state) {
    SE3 T = expSE3(V[i++ & kMask]);
    benchmark::DoNotOptimize(T);
  }
}
BENCHMARK(BM_ExpSE3);

void BM_LogSE3(benchmark::State& state) {
  const auto& T = inputs().poses;
  std::size_t i = 0;
  for (auto _ : state) {
    Vec6 V = logSE3(T[i++ & kMask]);
    benchmark::DoNotOptimize(V);
  }
}
BENCHMARK(BM_LogSE3);

void BM_LogSE3_NearPi(benchmark::State& state) {
  const auto& T = inputs().posesNearPi;
  std::size_t i = 0;
  for (auto _ : state) {
    Vec6 V = logSE3(T[i++ & kMask]);
    benchmark::DoNotOptimize(V);
  }
}
BENCHMARK(BM_LogSE3_NearPi);

void BM_Ad(benchmark::State& state) {
  const auto& T = inputs().poses;
  const auto& V = inputs().twists;
  std::size_t i = 0;
  for (auto _ : state) {
    Vec6 out = Ad(T[i & kMask], V[(i + 17) & kMask]);
    ++i;
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_Ad);

void BM_AdInv(benchmark::State& state) {
  const auto& T = inputs().poses;
  const auto& V = inputs().twists;
  std::size_t i = 0;
  for (auto _ : state) {
    Vec6 out = AdInv(T[i & kMask], V[(i + 17) & kMask]);
    ++i;
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_AdInv);

void BM_dAd(benchmark::State& state) {
  const auto& T = inputs().poses;
  const auto& F = inputs().wrenches;
  std::size_t i = 0;
  for (auto _ : state) {
    Vec6 out = dAd(T[i & kMask], F[(i + 17) & kMask]);
    ++i;
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_dAd);

void BM_AdjointMatrixTimesVector(benchmark::State& state) {
  // The 6×6 route, for comparison with BM_Ad.
  const auto& T = inputs().poses;
  const auto& V = inputs().twists;
  std::size_t i = 0;
  for (auto _ : state) {
    Vec6 out = adjointMatrix(T[i & kMask]) * V[(i + 17) & kMask];
    ++i;
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_AdjointMatrixTimesVector);

void BM_SE3Compose(benchmark::State& state) {
  const auto& T = inputs().poses;
  std::size_t i = 0;
  for (auto _ : state) {
    SE3 out = T[i & kMask] * T[(i + 17) & kMask];
    ++i;
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_SE3Compose);

void BM_SE3InverseTimes(benchmark::State& state) {
  const auto& T = inputs().poses;
  std::size_t i = 0;
  for (auto _ : state) {
    SE3 out = T[i & kMask].inverseTimes(T[(i + 17) & kMask]);
    ++i;
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_SE3InverseTimes);

}  // namespace
