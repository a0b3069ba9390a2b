// The editor's messages to the designer: the status bar along the bottom (the last message,
// red when it is an error; on the right the compiled model's counts, "dynamics running…" while
// the job runs, and the frame time unless turned off for golden frames) and the Errors panel
// over the viewport (the problems of a file that did not open, else of a scene that does not
// compile, each with its file:line:col). Both show the text they are given: neither includes
// the document (a header of its own for compile time).
//
// Widget names: "Status", "Status/model", "Errors" (its text: the count), "Errors/<i>". ImGui
// stays inside status_bar.cpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace rs::app::editor {

/// What the status bar needs from the editor around it.
struct StatusBarHost {
  std::function<void(const std::string& name, std::string text)> record;  ///< registers the last ImGui item
  std::function<std::string()> model_summary;  ///< "8 links, 6 coordinates, 0 gear loops" ("" when nothing compiled)
  std::function<bool()> dynamics_running;      ///< true while the dynamics job runs
  bool show_frame_time = true;                 ///< the frame time on the right
};

/// The status bar (see the header comment).
class StatusBar {
 public:
  /// A status bar saying "ready".
  explicit StatusBar(StatusBarHost host) : host_(std::move(host)) {}

  /// Sets the message (error: drawn in red).
  void set(std::string text, bool error = false) {
    text_ = std::move(text);
    error_ = error;
  }
  /// The message.
  const std::string& text() const { return text_; }
  /// Draws the bar as a fixed window at (0, y), w × h; `frame_seconds` the last frame's time.
  void draw(float y, float w, float h, double frame_seconds);

 private:
  StatusBarHost host_;
  std::string text_ = "ready";
  bool error_ = false;
};

/// Draws the Errors panel (see the header comment) as a fixed window at (x, y), w × h: `errors`
/// of a file that did not open (`load_failed`) or of a scene that does not compile; nothing
/// when there are none. `record` registers its items.
void errorsPanel(bool load_failed, const std::vector<std::string>& errors,
                 const std::function<void(const std::string& name, std::string text)>& record, float x, float y, float w,
                 float h);

}  // namespace rs::app::editor
