// Dynamics benchmarks: RNEA on the PUMA 560 (kinematics included), and its growth with the
// number of joints on synthetic serial chains.
#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/dynamics.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/rnea.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace {

using namespace rs;

Model loadBundled(const std::string& name) {
  return compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name)));
}

/// A spatial serial chain of n revolute joints, axes alternating z, y, x, links 0.2 m long.
Model serialChain(int n) {
  std::ostringstream s;
  s << "module: chain" << n << "\nground: base\nlinks:\n  - {name: base}\n";
  for (int i = 1; i <= n; ++i)
    s << "  - {name: l" << i << ", mass: 1.5, com: [0.1, 0.01, 0.02], inertia: [0.002, 0.006, 0.006, 0, 0, 0],"
      << " ports: [{name: end, xyz: [0.2, 0, 0], rpy: [0, 0, 0]}]}\n";
  s << "joints:\n";
  const char* axes[] = {"[0, 0, 1]", "[0, 1, 0]", "[1, 0, 0]"};
  for (int i = 1; i <= n; ++i)
    s << "  - {name: j" << i << ", type: revolute, parent: " << (i == 1 ? "base" : "l" + std::to_string(i - 1) + ".end")
      << ", child: l" << i << ", axis: " << axes[i % 3] << "}\n";
  const auto path = std::filesystem::temp_directory_path() / ("rstation_bench_chain" + std::to_string(n) + ".yaml");
  std::ofstream(path) << s.str();
  return compile(flatten(loadScene(path.string())));
}

/// RNEA at 256 fixed random states (q within limits, q̇ and q̈ uniform in ±2).
void runRnea(benchmark::State& state, const Model& m) {
  Data data(m);
  std::uint64_t rng = 11;
  std::vector<VecX> q(256, VecX(m.nq)), qd(256, VecX(m.nq)), qdd(256, VecX(m.nq));
  for (int k = 0; k < 256; ++k) {
    randomConfiguration(m, rng, q[k]);
    randomConfiguration(m, rng, qd[k]);
    randomConfiguration(m, rng, qdd[k]);
  }
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 255;
    rnea(m, data, q[k], qd[k], qdd[k]);
    benchmark::DoNotOptimize(data.tau.data());
  }
}

void BM_PumaRneaWithKinematics(benchmark::State& state) {
  static const Model m = loadBundled("puma560.yaml");
  runRnea(state, m);
}
BENCHMARK(BM_PumaRneaWithKinematics);

void BM_SerialChainRnea(benchmark::State& state) {
  const Model m = serialChain(static_cast<int>(state.range(0)));
  runRnea(state, m);
}
BENCHMARK(BM_SerialChainRnea)->Arg(6)->Arg(12)->Arg(30);

/// The HR120 with every module at one level, or one module focused (at the low level, the rest high).
Model hr120At(int which) {
  static const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
  auto every = [](Level l) { return LevelOverrides{{"", l}, {"base", l}, {"wrist", l}}; };
  switch (which) {
    case 0: return compile(flatten(scene, every(Level::High)));
    case 1: return compile(flatten(scene, every(Level::Intermediate)));
    case 2: return compile(flatten(scene, every(Level::Low)));
    case 3: return compile(flatten(scene, {{"base", Level::High}, {"wrist", Level::Low}}));
    default: return compile(flatten(scene, {{"base", Level::Low}, {"wrist", Level::High}}));
  }
}

/// The paper's Tables I and II: inverse dynamics of the 1,000-sample pick motion, per level.
void BM_Hr120PickMotion1000Samples(benchmark::State& state) {
  static const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
  const Model m = hr120At(static_cast<int>(state.range(0)));
  const Motion motion = loadSceneMotion(scene, "pick");
  for (auto _ : state) benchmark::DoNotOptimize(inverseDynamicsAlong(m, motion, 1000).tau.back().data());
  const char* names[] = {"high", "intermediate", "low", "wrist low, base high", "base low, wrist high"};
  state.SetLabel(names[state.range(0)]);
}
BENCHMARK(BM_Hr120PickMotion1000Samples)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);

/// `rstation dynamics scenes/hr120.yaml --motion pick --level low --samples N`: the time of the whole
/// inverseDynamicsAlong (driven copy and Data included) divided by N, so that a call is one sample.
/// Fewer samples mean longer steps (more Newton steps, no predictor) and less to share the setup
/// over: the cost per sample should not grow from 1,000 samples to the default 101.
void BM_Hr120LowLevelPerSample(benchmark::State& state) {
  static const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
  const Model m = hr120At(2);
  const Motion motion = loadSceneMotion(scene, "pick");
  const int samples = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(inverseDynamicsAlong(m, motion, samples).tau.back().data());
    state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / samples);
  }
  state.SetLabel("low, " + std::to_string(samples) + " samples: time per sample");
}
// A fixed count of whole runs: with the manual time per sample, the library would otherwise
// size the count to the per-sample time and run the motion for minutes.
BENCHMARK(BM_Hr120LowLevelPerSample)->Arg(101)->Arg(1000)->UseManualTime()->Iterations(40)->Unit(benchmark::kMicrosecond);

}  // namespace

