// The editor's view of its document (see scene_view.hpp).
#include "app/editor/scene_view.hpp"
#include "app/editor/imgui_helpers.hpp"

#include "app/editor/analysis_panel.hpp"
#include "app/editor/inspector_fields.hpp"
#include "app/editor/tree_panel.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "render/procedural.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace rs::app::editor {

namespace {
}  // namespace

SceneView::SceneView(SceneViewHost host) : host_(std::move(host)) {}

SceneView::~SceneView() = default;

void SceneView::sync() {
  if (host_.doc.revision() == shown_revision_ && shown_ == host_.doc.compiled()) return;
  shown_revision_ = host_.doc.revision();
  const auto compiled = host_.doc.compiled();
  if (compiled != shown_) {
    std::map<std::string, double> previous;
    if (shown_)
      for (int i = 0; i < shown_->model.nq; ++i) previous[shown_->model.q_name[i]] = q_[i];
    builder_.reset();
    data_.reset();
    const std::string ik_frame = ik_.active() && shown_ ? shown_->model.frame_name[std::size_t(ik_.frame())] : "";
    ik_.stop();
    shown_ = compiled;
    if (shown_) {
      std::vector<Diagnostic> warnings;
      RenderSceneOptions ro;
      ro.color_by = options_.color_by;
      ro.show_frames = options_.show_frames;
      ro.show_labels = options_.show_labels;
      ro.legend = options_.show_legend;
      ro.xray_low = options_.xray_low;
      ro.stand_in = true;
      try {
        builder_ = std::make_unique<RenderSceneBuilder>(shown_->graph, shown_->model, ro, meshes_, warnings);
      } catch (const std::exception& e) {
        setStatus(std::string("cannot draw the scene: ") + e.what(), true);
      }
      data_ = std::make_unique<Data>(shown_->model);
      q_ = shown_->model.q_init;
      bool kept = false;
      for (int i = 0; i < shown_->model.nq; ++i)
        if (auto it = previous.find(shown_->model.q_name[i]); it != previous.end()) {
          q_[i] = it->second;
          kept = true;
        }
      if (kept && shown_->model.nc > 0 && !solveLoops(shown_->model, *data_, q_).converged) q_ = shown_->model.q_init;
      if (const int f = ik_frame.empty() ? -1 : shown_->model.findFrame(ik_frame); f >= 0)
        ik_.start(shown_->model, *data_, q_, f);  // the target stays on its frame across edits
    }
  }
  stale_ = true;
  host_.synced();
}

void SceneView::rebuildShapes() {
  shown_.reset();
  shown_revision_ = 0;
  sync();
}

bool SceneView::pose(const std::string& selected_link, const Visibility& hidden, const AnalysisPanel& analysis) {
  if (!stale_) return false;
  stale_ = false;
  redraw_ = true;
  scene_ = render::Scene{};
  if (!builder_ || !data_) return false;
  forwardKinematics(shown_->model, *data_, q_);
  scene_ = builder_->build(*data_);
  // Links (and modules) hidden in the tree; a spring's unit goes with its module.
  if (!hidden.empty())
    std::erase_if(scene_.bodies, [&](const render::Body& b) { return !hidden.shown(b.name); });
  if (!selected_link.empty())
    for (render::Body& b : scene_.bodies) b.highlight = b.name == selected_link;
  {  // links colliding at this pose (Analyse › Interference) in red
    const std::set<std::string> red = analysis.highlighted(q_);
    for (render::Body& b : scene_.bodies)
      if (red.count(b.name)) b.highlight = true;
  }
  addIkHandle();
  return true;
}

/// The IK target as a small sphere and a triad (not part of the robot: never picked as a link).
void SceneView::addIkHandle() {
  if (!ik_.active() || !builder_) return;
  const float r = float(std::max(0.01, 1.2 * builder_->linkRadius()));
  if (!ik_handle_) ik_handle_ = std::make_shared<const render::Mesh>(render::sphereMesh(1.0f, 16, 8));
  render::Body b;
  b.name = "IK target";
  b.mesh = ik_handle_;
  b.transform = toMat4f(ik_.target()) * render::Mat4f::scaling(render::Vec3f{r, r, r});
  b.color = ik_.last().converged ? render::Color{0.95f, 0.62f, 0.05f, 1} : render::Color{0.85f, 0.2f, 0.75f, 1};
  b.unlit = true;
  scene_.bodies.push_back(std::move(b));
  scene_.triads.push_back(render::Triad{toMat4f(ik_.target()), 4 * r});
}

void SceneView::startIk(const std::string& link, const std::string& port) {
  if (!shown_ || !data_) return;
  const Model& model = shown_->model;
  int frame = link.empty() ? -1 : selectedToolFrame(model, link, port);
  if (frame < 0) frame = defaultToolFrame(model);
  if (frame < 0) return setStatus("IK target: the model has no moving link", true);
  ik_.start(model, *data_, q_, frame);
  stale_ = true;
  setStatus("IK target on " + model.frame_name[std::size_t(frame)] +
            ": Shift+drag in the viewport moves it in the camera's plane" +
            (ik_.last().position_only ? " (position only: fewer than 6 joints)" : ""));
}

void SceneView::hideIk() {
  ik_.stop();
  stale_ = true;
  setStatus("IK target hidden");
}

void SceneView::stepIk() {
  if (!ik_.active() || !ik_.pending() || !shown_ || !data_) return;
  const int solves = ik_.solves();
  const IkDragStatus st = ik_.solve(shown_->model, *data_, q_);
  if (ik_.solves() == solves) return;  // nothing solved: the pose was taken over
  stale_ = true;
  if (st.stalled) return setStatus(ikStallMessage(st), true);
  char buf[200];
  std::snprintf(buf, sizeof buf, "IK %s: residual %.2e m%s (%d steps, %.2f ms)",
                st.converged ? "converged" : "not converged yet", st.error_position,
                st.position_only ? ", position only" : (", " + formatNumber(st.error_rotation) + " rad").c_str(),
                st.iterations, st.seconds * 1e3);
  setStatus(buf, !st.converged);
}

std::string SceneView::ikStallMessage(const IkDragStatus& st) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "IK: target out of reach, closest %.1f mm", st.error_position * 1e3);
  std::string text = buf;
  if (!st.position_only && st.error_rotation > 1e-6) {
    std::snprintf(buf, sizeof buf, " and %.2f°", st.error_rotation * 180.0 / kPi);
    text += buf;
  }
  return text;
}

}  // namespace rs::app::editor
