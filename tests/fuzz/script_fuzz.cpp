// Fuzz target: the editor's script parser (app/editor/script, parseScript). It needs no GL
// context, only the editor library at link time. Bad input must end in ScriptError naming the
// line; any other exception, a crash or a sanitizer report is a finding.
#include "app/editor/script.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    (void)rs::app::editor::parseScript(std::string(reinterpret_cast<const char*>(data), size), "fuzz.script");
  } catch (const rs::app::editor::ScriptError&) {
  }
  return 0;
}
