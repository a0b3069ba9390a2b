// `rstation edit [SCENE]`: the interactive workbench in a GLFW window, or headless against an
// OSMesa context driven by a script (--headless --script FILE --screenshot OUT.png), with a
// benchmark mode (--frames N --report-fps).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace rs::app {

/// Options of `rstation edit`.
struct EditOptions {
  std::string scene;          ///< scene file to open ("" for none)
  bool headless = false;      ///< OSMesa instead of a window
  std::string script;         ///< script of input to run (headless)
  std::string screenshot;     ///< PNG of the last frame
  std::string size = "1280x720";  ///< window or frame size WIDTHxHEIGHT
  int frames = 0;             ///< frames to run (after the script); 0: until quit (window) or 1 (headless)
  bool report_fps = false;    ///< print frame-time statistics of the frames run
  bool orbit = false;         ///< benchmark frames orbit the camera (the viewport is drawn every frame)
  int samples = 4;            ///< MSAA samples of the viewport (0: none, faster on llvmpipe)
  std::vector<std::string> sets;  ///< "MODULE=LEVEL": levels set after opening (undoable edits)
};

/// Runs the editor. Returns 0, 1 when a script step failed, 2 for bad usage or no display.
int runEdit(const EditOptions& options, std::ostream& out, std::ostream& err);

}  // namespace rs::app
