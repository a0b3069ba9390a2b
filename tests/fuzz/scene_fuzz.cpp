// Fuzz target: the scene reader (engine/model/scene_io, loadScene) on one scene file. Bad input
// must end in SceneError (file:line: message); any other exception, a crash or a sanitizer
// report is a finding.
#include "engine/model/graph.hpp"
#include "engine/model/scene_io.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rs::fuzz::writeInput(data, size, "scene.yaml");
  try {
    (void)rs::loadScene(path, rs::LoadOptions{.missing_mesh_is_warning = true});
  } catch (const rs::SceneError&) {
  }
  return 0;
}
