// Internal to render/: a Dear ImGui context with the OpenGL3 backend (compiled from the
// shipped source against glad, see CMakeLists.txt), used only for its draw lists: text and
// 2-D lines over a frame, and whole plots. No windows, no input, no imgui.ini.
#pragma once

#include "render/plot.hpp"

struct ImDrawList;
struct ImFont;
struct ImGuiContext;

namespace rs::render {

/// The text styles the overlay has fonts for.
enum class FontStyle { Regular, Bold };

/// An ImGui context drawing into the framebuffer bound at end().
class Overlay {
 public:
  /// Creates the context and loads the fonts (DejaVu Sans when installed, ImGui's built-in
  /// font otherwise). Needs a current GL context.
  Overlay();
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  /// Starts a frame of width × height pixels; returns the draw list to fill.
  ImDrawList* begin(int width, int height);
  /// Renders the frame's draw list into the framebuffer currently bound.
  void end();
  /// The font closest to a pixel size for a style (draw it with ImDrawList::AddText at `size`).
  ImFont* font(FontStyle style, float size) const;
  /// True when DejaVu Sans was found (goldens are made with it).
  bool hasTrueTypeFont() const { return truetype_; }

 private:
  ImGuiContext* context_ = nullptr;
  ImFont* fonts_[2][2] = {};  ///< [style][small, large]
  float sizes_[2] = {};       ///< pixel sizes of the small and large fonts
  bool truetype_ = false;
};

/// Draws a plot over the whole width × height frame of `draw_list`, text at `font_size` px.
void drawPlot(const Overlay& overlay, ImDrawList* draw_list, const Plot& plot, int width, int height, float font_size);

}  // namespace rs::render
