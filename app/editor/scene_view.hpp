// What the editor shows of its document: the compiled scene the views are built on (kept in
// step with the document's revisions: shapes rebuilt, and a pose that keeps the values of the
// coordinates the old and new models share), the pose (every coordinate: the joint sliders,
// playback and the IK target move it), the render scene posed at it with the selected link
// highlighted, links hidden in the tree left out and links colliding at the pose (Analyse ›
// Interference) in red, the display options (View menu) and the IK target with its handle
// (ik_drag.hpp). All of it is view state: the document and its undo history never see it.
// Knows nothing of ImGui.
#pragma once

#include "app/editor/document.hpp"
#include "app/editor/ik_drag.hpp"
#include "app/render_scene.hpp"
#include "render/mesh_loader.hpp"
#include "render/scene.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace rs::app::editor {

class AnalysisPanel;
class Visibility;

/// How the scene is drawn (the View menu); a change takes SceneView::rebuildShapes.
struct ViewOptions {
  ColorBy color_by = ColorBy::Level;  ///< colour by level or by module
  bool show_frames = false;           ///< link frames
  bool show_labels = false;           ///< link labels
  bool show_legend = true;            ///< the colour legend
  bool xray_low = true;               ///< main links at the low level translucent
};

/// What the view needs from the editor around it.
struct SceneViewHost {
  Document& doc;                                             ///< the document shown
  std::function<void(std::string text, bool error)> status;  ///< the status bar
  std::function<void()> synced;                              ///< the view followed a new revision (fields are dropped)
};

/// The editor's view of its document (see the header comment).
class SceneView {
 public:
  /// A view of the host's document (nothing shown until sync()).
  explicit SceneView(SceneViewHost host);
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  /// Follows the document when its revision or compiled scene changed (see the header comment).
  void sync();
  /// Rebuilds the shapes (after a display option changed).
  void rebuildShapes();
  /// Poses the render scene at the current pose when it is stale: the selected link (full
  /// name, "" none) highlighted, links hidden in `hidden` left out, those `analysis` finds
  /// colliding in red, the IK handle added. True when it was posed now.
  bool pose(const std::string& selected_link, const Visibility& hidden, const AnalysisPanel& analysis);
  /// Marks the render scene stale (the pose, the selection or what is hidden changed).
  void markStale() { stale_ = true; }
  /// True when the render scene changed since the viewport last drew it.
  bool redrawNeeded() const { return redraw_; }
  /// The viewport drew the render scene.
  void markDrawn() { redraw_ = false; }

  /// The compiled scene shown (null when none compiled).
  const std::shared_ptr<const CompiledScene>& shown() const { return shown_; }
  /// The pose: every coordinate of the shown model.
  VecX& q() { return q_; }
  /// The same, to look at.
  const VecX& q() const { return q_; }
  /// The shown model's data (posed by pose()); null when nothing is shown.
  Data* data() { return data_.get(); }
  /// The render scene posed last.
  const render::Scene& scene() const { return scene_; }
  /// The meshes read so far (the shapes and "Inertia from mesh" share them).
  render::MeshCache& meshes() { return meshes_; }
  /// How the scene is drawn; rebuildShapes() after changing it.
  ViewOptions& options() { return options_; }

  /// The IK target (ik_drag.hpp).
  IkDrag& ik() { return ik_; }
  /// The same, to look at.
  const IkDrag& ik() const { return ik_; }
  /// Shows the IK target at the selected link's tool frame (full name; `port` the selected port
  /// or ""), or at the model's default tool frame when no link is selected; says so in the status bar.
  void startIk(const std::string& link, const std::string& port);
  /// Hides the IK target (Analyse › IK target unticked).
  void hideIk();
  /// Moves the joints towards the IK target: one bounded solve per frame while it is pending. A
  /// stalled solve says so once and is not repeated until the target moves; a slider or
  /// playback that moved the pose since is left alone (IkDrag::solve), status bar included.
  void stepIk();
  /// "IK: target out of reach, closest 12.3 mm" (and the angle left for a full pose).
  static std::string ikStallMessage(const IkDragStatus& st);

 private:
  void setStatus(std::string text, bool error = false) { host_.status(std::move(text), error); }
  void addIkHandle();

  SceneViewHost host_;
  ViewOptions options_;
  render::MeshCache meshes_;
  std::uint64_t shown_revision_ = 0;
  std::shared_ptr<const CompiledScene> shown_;   ///< the compiled scene the view is built on
  std::unique_ptr<RenderSceneBuilder> builder_;  ///< shapes of `shown_`
  std::unique_ptr<Data> data_;                   ///< poses of `shown_`
  VecX q_;                                       ///< the pose
  render::Scene scene_;                          ///< the posed scene drawn
  bool stale_ = true;                            ///< `scene_` is older than the pose or the selection
  bool redraw_ = true;                           ///< the viewport texture is older than `scene_`
  IkDrag ik_;
  std::shared_ptr<const render::Mesh> ik_handle_;  ///< the target's sphere
};

}  // namespace rs::app::editor
