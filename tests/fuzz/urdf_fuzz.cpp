// Fuzz target: the URDF importer (engine/exchange/urdf_import) on one URDF file; meshes it names
// are not there (missing_mesh_is_warning). Bad input must end in SceneError; any other
// exception, a crash or a sanitizer report is a finding.
#include "engine/exchange/urdf_import.hpp"
#include "engine/model/graph.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = rs::fuzz::writeInput(data, size, "robot.urdf");
  rs::UrdfImportOptions options;
  options.missing_mesh_is_warning = true;
  try {
    (void)rs::importUrdf(path, options);
  } catch (const rs::SceneError&) {
  }
  return 0;
}
