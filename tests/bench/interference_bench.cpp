// Interference checking with FCL: one pair's distance query, and the whole HR120 at the low
// level (every gear, shaft and rotor a body) per pose, with the shapes the command uses.
#include "app/collision_shapes.hpp"
#include "app/scene_loading.hpp"
#include "engine/collide/interference.hpp"
#include "engine/solve/kinematics.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace rs;

/// The HR120 at one level with its collision shapes and checker.
struct Hr120Check {
  app::LoadedScene scene;
  std::unique_ptr<InterferenceChecker> checker;
  explicit Hr120Check(Level level)
      : scene(app::loadCompiled(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml",
                                {{"", level}, {"base", level}, {"wrist", level}})) {
    render::MeshCache meshes;
    std::vector<Diagnostic> warnings;
    checker = std::make_unique<InterferenceChecker>(scene.model, scene.graph,
                                                    app::collisionShapes(scene.graph, scene.model, meshes, warnings),
                                                    std::vector<ExcludedPair>{});
  }
};

/// Distance between the HR120's lower arm and its wrist housing (a capsule pair).
void BM_InterferenceHr120PairDistance(benchmark::State& state) {
  static const Hr120Check c(Level::High);
  const Model& m = c.scene.model;
  Data data(m);
  forwardKinematics(m, data, m.q_init);
  const auto& pair = c.checker->checked().front();
  for (auto _ : state) benchmark::DoNotOptimize(c.checker->pairDistance(data, pair[0], pair[1]));
  state.SetLabel(m.link_name[pair[0]] + " – " + m.link_name[pair[1]]);
}
BENCHMARK(BM_InterferenceHr120PairDistance);

/// Every checked pair of the HR120 at the low level at one pose (clearances of all pairs).
void BM_InterferenceHr120LowWholeRobotPerPose(benchmark::State& state) {
  static const Hr120Check c(Level::Low);
  const Model& m = c.scene.model;
  Data data(m);
  forwardKinematics(m, data, m.q_init);
  for (auto _ : state) benchmark::DoNotOptimize(c.checker->atPose(data).size());
  state.SetLabel(std::to_string(c.checker->checked().size()) + " pairs");
}
BENCHMARK(BM_InterferenceHr120LowWholeRobotPerPose)->Unit(benchmark::kMicrosecond);

}  // namespace
