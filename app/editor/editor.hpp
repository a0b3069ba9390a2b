// The interactive workbench (`rstation edit`): one Dear ImGui frame at a time over a Document —
// a menu bar (File, Edit, View, Analyse, Export), the assembly tree with a level combo per module, the
// inspector that validates as the designer types, joint sliders, the viewport (the renderer
// drawing the scene into a texture shown under the panels; orbit, pan, zoom, presets, picking),
// the torque plots per level and a status bar. The same code runs in a GLFW window (input from
// the ImGui GLFW backend) and headless (input from a FrameInput per frame, e.g. a script).
//
// Every widget a script may address is registered each frame under a stable name with its
// rectangle ("Tree/base/lower_arm", "Inspector/mass", "Menu/Edit/Undo"): see widgets().
// ImGui stays inside the editor's .cpp files (a file per panel: the index in editor.cpp), GLFW
// inside editor.cpp.
#pragma once

#include "app/editor/document.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rs::render {
class Renderer;
struct Scene;
}

namespace rs::app::editor {

class AnalysisPanel;
class IkDrag;

/// Key codes used by FrameInput: GLFW's numbering, so scripted and real keys share one map.
namespace key {
inline constexpr int Space = 32;        ///< space bar
inline constexpr int A = 65;            ///< letters are their upper-case ASCII codes, A–Z
inline constexpr int Escape = 256;      ///< escape
inline constexpr int Enter = 257;       ///< return
inline constexpr int Tab = 258;         ///< tab
inline constexpr int Backspace = 259;   ///< backspace
inline constexpr int Insert = 260;      ///< insert
inline constexpr int Delete = 261;      ///< delete
inline constexpr int Right = 262;       ///< right arrow
inline constexpr int Left = 263;        ///< left arrow
inline constexpr int Down = 264;        ///< down arrow
inline constexpr int Up = 265;          ///< up arrow
inline constexpr int PageUp = 266;      ///< page up
inline constexpr int PageDown = 267;    ///< page down
inline constexpr int Home = 268;        ///< home
inline constexpr int End = 269;         ///< end
inline constexpr int KeypadEnter = 335; ///< keypad enter
}  // namespace key

/// The input state of one headless frame (what a window's events would have said).
struct FrameInput {
  float mouse_x = -1e30f, mouse_y = -1e30f;  ///< pointer position [px from the top-left]; far away: no pointer
  bool mouse_down[3] = {false, false, false}; ///< left, right, middle held
  float wheel = 0;                            ///< wheel turned this frame (+ away from the user)
  bool ctrl = false, shift = false, alt = false;  ///< modifiers held
  std::vector<int> keys_down;                 ///< keys held (key:: codes)
  std::u32string text;                        ///< characters typed this frame
};

/// A widget drawn in the last frame, addressed by its stable name.
struct WidgetInfo {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< rectangle [px from the top-left of the display]
  bool visible = true;                   ///< not scrolled or clipped out of its panel
  std::string text;                      ///< what it shows (a label, a field's text, a message)
};

/// How the editor is set up.
struct EditorOptions {
  void* glfw_window = nullptr;  ///< GLFWwindow* whose events drive the editor; null: headless (FrameInput)
  int viewport_samples = 4;     ///< MSAA samples of the viewport
  bool show_frame_time = true;  ///< frame time in the status bar (off for golden frames)
  double autosave_seconds = 30; ///< autosave interval while there are unsaved changes; 0: never
};

/// The workbench (see the header comment). Needs a current GL context for its whole life.
class Editor {
 public:
  /// Creates the ImGui context (fonts, OpenGL3 backend; GLFW backend when a window is given).
  /// Throws std::runtime_error when a backend cannot start.
  Editor(Document& document, render::Renderer& renderer, const EditorOptions& options);
  ~Editor();
  Editor(const Editor&) = delete;
  Editor& operator=(const Editor&) = delete;

  /// Builds one frame for a width × height display `dt` seconds after the last, with input from
  /// `input` (headless) or the window (null), and renders the viewport; draw() then composes it.
  void frame(int width, int height, double dt, const FrameInput* input);
  /// Draws the frame's UI into the framebuffer bound now (cleared first).
  void draw();

  /// Every widget of the last frame by name.
  const std::map<std::string, WidgetInfo>& widgets() const;
  /// One widget of the last frame, or null.
  const WidgetInfo* widget(const std::string& name) const;
  /// Scrolls the named widget into view in the next frame (scripts click only visible widgets).
  void reveal(const std::string& name);

  /// True while an analysis (dynamics) runs in the background.
  bool busy() const;
  /// The status bar's message.
  std::string status() const;
  /// Full name of the selected link ("" when the selection is not a link).
  std::string selectedLink() const;
  /// The name of each body the viewport drew in the last frame (links left out when hidden in
  /// the tree; a spring's three parts under its name).
  std::vector<std::string> drawnBodies() const;
  /// The scene the viewport drew in the last frame (its bodies, colours and legend).
  const render::Scene& viewScene() const;
  /// Number of panels of the torque plot (0 before dynamics ran).
  int plotPanels() const;
  /// The pose shown (every coordinate of the compiled model): view state, not part of the document.
  const VecX& pose() const;
  /// The Analyse tools: playback, interference, workspace, report (analysis_panel.hpp).
  const AnalysisPanel& analysis() const;
  /// The IK target (ik_drag.hpp).
  const IkDrag& ikTarget() const;

  /// Asks to quit: at once when there is nothing unsaved, else after the unsaved-changes prompt.
  void requestQuit();
  /// True once quitting was asked for and confirmed.
  bool quitConfirmed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rs::app::editor
