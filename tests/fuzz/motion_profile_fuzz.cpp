// Fuzz target: the motion reader (engine/model/motion_io) on a YAML point-to-point profile. Bad input must
// end in SceneError; any other exception, a crash or a sanitizer report is a finding.
#include "engine/model/graph.hpp"
#include "engine/model/motion_io.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)rs::parseMotionText(text, false, "motion.yaml");
  } catch (const rs::SceneError&) {
  }
  try {
    (void)rs::motionJointNames(text, false, "motion.yaml");
  } catch (const rs::SceneError&) {
  }
  return 0;
}
