// Workspace sampling on the PUMA 560's wrist centre (kinematic level: a 6R chain), the HR120's
// wrist centre and tool point (high level: the main joints a tree; offset shoulder and forearm
// axes) and the planar two-link arm: 500 000 samples per call, on one and on two threads,
// singular-point refinement (at most 2000 points) and the continuation of the singular set (at
// most 64 curves, counter "trace_ms": its wall time per call) included; the PUMA once more
// without the continuation.
// Samples per second = 500 000 / (ns per call · 1e-9); the counter "samples/s" says it directly.
#include "engine/model/scene_io.hpp"
#include "engine/solve/workspace.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>

namespace {

using namespace rs;

constexpr long long kSamples = 500000;

const Model& pumaModel() {
  static const Model m = compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/puma560.yaml")));
  return m;
}

const Model& hr120Model() {
  static const Model m = compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml")));
  return m;
}

const Model& twoLinkModel() {
  static const Model m =
      compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/tests/engine/solve/data/two_link_planar.yaml")));
  return m;
}

void sample(benchmark::State& state, const Model& m, const std::string& frame, bool trace = true) {
  WorkspaceOptions o;
  o.frame = frame;
  o.samples = kSamples;
  o.threads = static_cast<int>(state.range(0));
  if (!trace) o.max_singular_curves = 0;
  double trace_seconds = 0.0, curves = 0.0, points = 0.0, refined = 0.0;
  for (auto _ : state) {
    const WorkspaceResult r = computeWorkspace(m, o);
    benchmark::DoNotOptimize(r.volume);
    trace_seconds += r.continuation_seconds;
    curves = static_cast<double>(r.singular_curves.size());
    points = static_cast<double>(r.curve_points);
    refined = static_cast<double>(r.singular.size());
  }
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(kSamples) * state.iterations(), benchmark::Counter::kIsRate);
  // The continuation's share: its mean wall time per call, and what it traced.
  state.counters["trace_ms"] = 1e3 * trace_seconds / static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
  state.counters["curves"] = curves;
  state.counters["curve_points"] = points;
  state.counters["refined"] = refined;
}

void BM_WorkspacePumaWristCentre(benchmark::State& state) { sample(state, pumaModel(), "L4"); }
BENCHMARK(BM_WorkspacePumaWristCentre)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMillisecond);

// The same without the continuation (max_singular_curves = 0): the difference is its cost.
void BM_WorkspacePumaWristCentreNoTrace(benchmark::State& state) { sample(state, pumaModel(), "L4", false); }
BENCHMARK(BM_WorkspacePumaWristCentreNoTrace)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMillisecond);

// The HR120's wrist centre (3 × 3 of S, L, U in effect) and tool point (3 × 6, the wrist free):
// their singular sets within the limits are on and around the S axis (engine/solve/singular_set.hpp).
void BM_WorkspaceHr120WristCentre(benchmark::State& state) { sample(state, hr120Model(), "wrist/wristbody"); }
BENCHMARK(BM_WorkspaceHr120WristCentre)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_WorkspaceHr120Tool(benchmark::State& state) { sample(state, hr120Model(), "wrist/flange.tool"); }
BENCHMARK(BM_WorkspaceHr120Tool)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_WorkspaceTwoLinkPlanar(benchmark::State& state) { sample(state, twoLinkModel(), "L2.tool"); }
BENCHMARK(BM_WorkspaceTwoLinkPlanar)->Arg(1)->Arg(2)->ArgName("threads")->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
