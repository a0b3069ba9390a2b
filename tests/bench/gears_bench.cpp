// Gear-train benchmarks on the wrist scenes (and the planetary train and gearbox bench): the
// extraction of the gear loops (BuildGM) alone and within a whole compile, and solving every
// constraint — gear rows and joint loops — for one sample warm-started from the last one.
#include "engine/format/gears.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/loops.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

namespace {

using namespace rs;

FlatGraph graphOf(const std::string& scene) {
  return flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + scene));
}

/// BuildGM alone: gear bodies, carriers, Assumption 1 and coefficients for every mesh.
void extraction(benchmark::State& state, const std::string& scene) {
  const FlatGraph g = graphOf(scene);
  const Model m = compile(g);
  for (auto _ : state) {
    TransmissionExtraction t = extractTransmission(g, m);
    benchmark::DoNotOptimize(t.loops.data());
  }
  state.counters["gear_loops"] = m.ngear;
}

/// The whole formatter, extraction included (tree, loops, inertia, assembly, rank).
void compilation(benchmark::State& state, const std::string& scene) {
  const FlatGraph g = graphOf(scene);
  for (auto _ : state) {
    Model m = compile(g);
    benchmark::DoNotOptimize(m.gear_loops.data());
  }
}

/// One sample along a motion: the independent coordinates swing as q_u,init + (1 + 0.1 c) sin t
/// with t stepping 0.01 rad, and the dependent ones are solved from the previous sample (gear
/// rows and joint loops in one system).
void warmSolve(benchmark::State& state, const std::string& scene) {
  const Model m = compile(graphOf(scene));
  Data data(m);
  VecX q = m.q_init;
  double worst = 0.0, t = 0.0;
  for (auto _ : state) {
    t += 0.01;
    for (size_t c = 0; c < m.independent.size(); ++c)
      q[m.independent[c]] = m.q_init[m.independent[c]] + (1.0 + 0.1 * c) * std::sin(t);
    const LoopSolveResult r = solveLoops(m, data, q);
    worst = std::max(worst, r.residual);
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["residual"] = worst;
}

void BM_GearExtractionBendixWrist(benchmark::State& s) { extraction(s, "bendix_wrist.yaml"); }
void BM_GearExtractionThreeAxisWrist(benchmark::State& s) { extraction(s, "three_axis_wrist.yaml"); }
void BM_GearExtractionPlanetary(benchmark::State& s) { extraction(s, "planetary.yaml"); }
void BM_CompileBendixWrist(benchmark::State& s) { compilation(s, "bendix_wrist.yaml"); }
void BM_CompileThreeAxisWrist(benchmark::State& s) { compilation(s, "three_axis_wrist.yaml"); }
void BM_SolveConstraintsWarmBendixWrist(benchmark::State& s) { warmSolve(s, "bendix_wrist.yaml"); }
void BM_SolveConstraintsWarmThreeAxisWrist(benchmark::State& s) { warmSolve(s, "three_axis_wrist.yaml"); }
void BM_SolveConstraintsWarmPlanetary(benchmark::State& s) { warmSolve(s, "planetary.yaml"); }
void BM_SolveConstraintsWarmGearbox(benchmark::State& s) { warmSolve(s, "gearbox.yaml"); }
BENCHMARK(BM_GearExtractionBendixWrist);
BENCHMARK(BM_GearExtractionThreeAxisWrist);
BENCHMARK(BM_GearExtractionPlanetary);
BENCHMARK(BM_CompileBendixWrist);
BENCHMARK(BM_CompileThreeAxisWrist);
BENCHMARK(BM_SolveConstraintsWarmBendixWrist);
BENCHMARK(BM_SolveConstraintsWarmThreeAxisWrist);
BENCHMARK(BM_SolveConstraintsWarmPlanetary);
BENCHMARK(BM_SolveConstraintsWarmGearbox);

}  // namespace
