// Kinematics benchmarks on the PUMA 560 and the four-bar: FK of all links, body Jacobian,
// IK from a close and from a random seed, loop closure warm-started.
#include "engine/model/scene_io.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using namespace rs;

const Model& pumaModel() {
  static const Model m = compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/puma560.yaml")));
  return m;
}

/// A fixed set of random configurations within the limits, so every run sees the same inputs.
std::vector<VecX> randomStates(const Model& m, int n, std::uint64_t seed) {
  std::vector<VecX> out(n, VecX(m.nq));
  for (auto& q : out) randomConfiguration(m, seed, q);
  return out;
}

void BM_PumaForwardKinematicsAllLinks(benchmark::State& state) {
  const Model& m = pumaModel();
  Data data(m);
  const auto qs = randomStates(m, 256, 3);
  size_t i = 0;
  for (auto _ : state) {
    forwardKinematics(m, data, qs[i++ & 255]);
    benchmark::DoNotOptimize(data.link_pose.back());
  }
}
BENCHMARK(BM_PumaForwardKinematicsAllLinks);

void BM_PumaBodyJacobianOfTool(benchmark::State& state) {
  const Model& m = pumaModel();
  Data data(m);
  const int tool = m.findFrame("L6.tool");
  const auto qs = randomStates(m, 256, 4);
  size_t i = 0;
  for (auto _ : state) {
    forwardKinematics(m, data, qs[i++ & 255]);
    frameJacobianBody(m, data, tool, data.jacobian);
    benchmark::DoNotOptimize(data.jacobian.data());
  }
}
BENCHMARK(BM_PumaBodyJacobianOfTool);

/// IK to random reachable targets; the seed is the answer moved by `offset` rad per joint,
/// or a random configuration when offset < 0. Reports the success rate as a counter.
void pumaIk(benchmark::State& state, double offset) {
  const Model& m = pumaModel();
  Data data(m);
  const int tool = m.findFrame("L6.tool");
  const auto answers = randomStates(m, 1024, 5);
  const auto seeds = randomStates(m, 1024, 6);
  std::vector<SE3> targets;
  for (const VecX& q : answers) {
    forwardKinematics(m, data, q);
    targets.push_back(framePose(m, data, tool));
  }
  IkOptions options;
  options.restarts = offset < 0 ? 50 : 0;
  size_t i = 0;
  double solved = 0, total = 0;
  VecX q(m.nq);
  for (auto _ : state) {
    const size_t k = i++ & 1023;
    if (offset < 0) {
      q = seeds[k];
    } else {
      for (int j = 0; j < m.nq; ++j) q[j] = answers[k][j] + (j % 2 ? -offset : offset);
      q = q.cwiseMax(m.q_lower).cwiseMin(m.q_upper);
    }
    options.seed = k + 1;
    const IkResult r = solveIk(m, data, tool, targets[k], q, options);
    solved += r.converged;
    total += 1;
  }
  state.counters["success"] = solved / total;
}

void BM_PumaIkFromCloseSeed(benchmark::State& state) { pumaIk(state, 0.05); }
BENCHMARK(BM_PumaIkFromCloseSeed);

void BM_PumaIkFromRandomSeed(benchmark::State& state) { pumaIk(state, -1.0); }
BENCHMARK(BM_PumaIkFromRandomSeed);

void BM_FourBarLoopClosureWarmStart(benchmark::State& state) {
  static const Model m = compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/fourbar.yaml")));
  Data data(m);
  VecX q = m.q_init;
  const int crank = m.findCoordinate("crank");
  double t = 0;
  for (auto _ : state) {
    t += 0.01;  // a crank step of 0.01 rad per sample, as along a motion
    q[crank] = t;
    benchmark::DoNotOptimize(solveLoops(m, data, q));
  }
}
BENCHMARK(BM_FourBarLoopClosureWarmStart);

}  // namespace
