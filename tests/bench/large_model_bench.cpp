// Time against model size: a URDF that is one chain of N links, through what `rstation import`
// does (importUrdf, saveScene, loadScene of the written file) and what `check` and `info` do
// (loadScene, which flattens, then compile). Linear means the time per link stays flat from
// 2,000 to 16,000 links (the counter `us_per_link`); 10,000 links take less than a second.
#include "engine/exchange/urdf_import.hpp"
#include "engine/format/model.hpp"
#include "engine/model/scene_io.hpp"

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using namespace rs;

// A folder of this run's own for the generated files (about 5 MB), removed when the run ends.
std::filesystem::path benchDir() {
  struct Folder {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("rstation_large_model_bench_" + std::to_string(::getpid()));
    Folder() { std::filesystem::create_directories(path); }
    ~Folder() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder;
  return folder.path;
}

// chainN.urdf: links l0 … l(N−1), each 1 kg, joined by revolute joints 0.1 m apart.
std::string chainUrdf(int links) {
  const std::string path = (benchDir() / ("chain" + std::to_string(links) + ".urdf")).string();
  if (std::filesystem::exists(path)) return path;
  std::ofstream out(path);
  out << "<robot name=\"chain\">\n";
  for (int i = 0; i < links; ++i)
    out << "<link name=\"l" << i << "\"><inertial><mass value=\"1\"/>"
        << "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
  for (int i = 1; i < links; ++i)
    out << "<joint name=\"j" << i << "\" type=\"revolute\"><parent link=\"l" << i - 1 << "\"/><child link=\"l" << i
        << "\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/></joint>\n";
  out << "</robot>\n";
  return path;
}

void perLink(benchmark::State& state, int links) {
  state.counters["us_per_link"] =
      benchmark::Counter(static_cast<double>(links) * 1e-6, benchmark::Counter::kIsIterationInvariantRate |
                                                                benchmark::Counter::kInvert);
}

// `rstation import`: read the URDF, write the scene, read it back (flattened twice in all).
void BM_ImportUrdfChain(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const std::string urdf = chainUrdf(links);
  const std::string yaml = (benchDir() / ("import" + std::to_string(links) + ".yaml")).string();
  for (auto _ : state) {
    const Scene scene = importUrdf(urdf);
    saveScene(scene, yaml);
    benchmark::DoNotOptimize(loadScene(yaml));
  }
  perLink(state, links);
}
BENCHMARK(BM_ImportUrdfChain)->Arg(2000)->Arg(4000)->Arg(8000)->Arg(10000)->Arg(16000)->Unit(benchmark::kMillisecond);

// `rstation check` / `info`: read the scene (flattened once) and compile it.
void BM_CheckChainScene(benchmark::State& state) {
  const int links = static_cast<int>(state.range(0));
  const std::string yaml = (benchDir() / ("check" + std::to_string(links) + ".yaml")).string();
  saveScene(importUrdf(chainUrdf(links)), yaml);
  for (auto _ : state) {
    const Scene scene = loadScene(yaml);
    benchmark::DoNotOptimize(compile(flatten(scene)));
  }
  perLink(state, links);
}
BENCHMARK(BM_CheckChainScene)->Arg(2000)->Arg(4000)->Arg(8000)->Arg(10000)->Arg(16000)->Unit(benchmark::kMillisecond);

}  // namespace
