// The editor's Analyse › Run dynamics: inverse dynamics along the scene's first motion at its own
// levels and then with every module at each dynamic level (high, intermediate, low), off the UI
// thread on a copy of the scene; the torque plot (a panel per main joint, a curve per level
// setting, the joint's effort limit as red lines where a torque comes within half of it) drawn
// into a texture and shown in the Plots panel; and Export › Torque plot as PNG and Dynamics
// samples as CSV (the columns of `rstation dynamics --csv`), both written atomically.
//
// Widget names: "Plots" (its text: "<n> panels"). ImGui stays inside dynamics_panel.cpp.
#pragma once

#include "engine/solve/dynamics.hpp"
#include "render/texture_target.hpp"

#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rs::render {
class Renderer;
}  // namespace rs::render

namespace rs::app::editor {

class Document;

/// The result of a dynamics job: one run per level setting.
struct DynamicsResult {
  std::vector<std::string> labels;   ///< "as set (base high, wrist low)", "all high", ...
  std::vector<Level> levels;         ///< the uniform level of each run (as set: the top's)
  std::vector<bool> as_set;          ///< true for the scene's own levels
  std::vector<DynamicsRun> runs;     ///< one per label
  std::vector<std::shared_ptr<const Model>> models;  ///< the model of each run (for the CSV export)
  std::string motion;                ///< the motion's name
  std::string error;                 ///< why it failed ("" when it did not)
  double seconds = 0;                ///< wall time of the whole job
};

/// What the panel needs from the editor around it.
struct DynamicsHost {
  Document& doc;                                                          ///< the document analysed
  render::Renderer& renderer;                                             ///< draws the plots
  std::function<void(const std::string& name, std::string text)> record;  ///< registers the last ImGui item
  std::function<void(std::string text, bool error)> status;               ///< the status bar
  std::function<void()> restore_context;                                  ///< after the renderer used its own ImGui context
};

/// The dynamics job and its plots (see the header comment). Needs a current GL context for its whole life.
class DynamicsPanel {
 public:
  /// A panel over the host's document (nothing run yet).
  explicit DynamicsPanel(DynamicsHost host);
  ~DynamicsPanel();  ///< waits for a running job
  DynamicsPanel(const DynamicsPanel&) = delete;
  DynamicsPanel& operator=(const DynamicsPanel&) = delete;

  /// Starts the job on a copy of the document's scene (nothing when one runs or there is no scene).
  void start();
  /// Polls the job and draws the plot of a new result; true when a result without error arrived.
  bool update();
  /// Draws the Plots panel as a fixed window at (x, y), w × h.
  void draw(float x, float y, float w, float h);
  /// Forgets the last result (another file was opened).
  void clear();

  /// True while the job runs.
  bool running() const { return job_.valid(); }
  /// True while the job runs or its plot is still to be drawn.
  bool busy() const { return job_.valid() || plot_stale_; }
  /// True when a job finished (with or without an error) since the last clear().
  bool hasResult() const { return result_.has_value(); }
  /// True when the last job ran without an error (Export › Plots and CSV can write it).
  bool ran() const { return result_ && result_->error.empty(); }
  /// Number of panels of the torque plot (0 before dynamics ran).
  int panels() const { return plot_panels_; }

  /// Export › Torque plot: the plot of the last run as a PNG at `path`; says so in the status bar.
  void exportPlot(const std::string& path);
  /// Export › CSV: every run of the last job (the scene's levels to `path`, each uniform level beside it).
  void exportCsv(const std::string& path);

 private:
  void setStatus(std::string text, bool error = false) { host_.status(std::move(text), error); }

  DynamicsHost host_;
  std::future<DynamicsResult> job_;
  std::optional<DynamicsResult> result_;
  render::ImageTexture plot_texture_;
  bool plot_stale_ = false;
  int plot_panels_ = 0;
};

}  // namespace rs::app::editor
