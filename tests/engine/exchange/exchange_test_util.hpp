// Helpers shared by the exchange tests: the PUMA 560 and the HR120 compiled at one level,
// random states, and a scratch directory for exported files.
#pragma once

#include "engine/exchange/export_tree.hpp"
#include "engine/model/scene_io.hpp"
#include "tests/test_util.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace rs::testing {

/// A scene compiled with every module at one level, with what the exporters need.
struct CompiledScene {
  Scene scene;          ///< as loaded
  FlatGraph graph;      ///< at the level
  Model model;          ///< compiled
  ExportOptions options;///< name and the top module's gateways as frames
};

/// Loads scenes/NAME and compiles it with every module at `level`.
inline CompiledScene compileAt(const std::string& name, Level level) {
  CompiledScene c;
  c.scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name);
  LevelOverrides all;
  for (const FlatModule& m : flatten(c.scene).modules) all[m.path] = level;
  c.graph = flatten(c.scene, all);
  c.model = compile(c.graph);
  c.options.name = c.scene.top.name;
  for (size_t i = 0; i < c.scene.top.gateways.size() && i < c.graph.modules[0].gateways.size(); ++i)
    c.options.frames.emplace_back(c.scene.top.gateways[i].name, c.graph.modules[0].gateways[i]);
  return c;
}

using test::randomVector;  // uniform numbers in [−scale, scale] (tests/test_util.hpp)

/// A fresh directory under the build tree for one test's files.
inline std::string scratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(RSTATION_BINARY_DIR) / "exchange_test" / name;
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace rs::testing
