// The editor's viewport (see viewport.hpp).
#include "app/editor/viewport.hpp"
#include "app/editor/imgui_helpers.hpp"

#include "app/editor/scene_view.hpp"
#include "app/editor/tree_panel.hpp"
#include "render/pick.hpp"
#include "render/renderer.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rs::app::editor {

namespace {



}  // namespace

render::Camera Orbit::camera() const {
  const render::Vec3f d{std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
  return render::lookAtCamera(target + d * distance, target, render::Vec3f{0, 0, 1});
}

Orbit Orbit::from(const render::Camera& c) {
  Orbit o;
  o.target = c.target;
  const render::Vec3f d = c.eye - c.target;
  o.distance = std::max(1e-3f, render::length(d));
  o.yaw = std::atan2(d.y, d.x);
  o.pitch = std::clamp(std::asin(std::clamp(d.z / o.distance, -1.0f, 1.0f)), -1.56f, 1.56f);
  return o;
}

Viewport::Viewport(ViewportHost host) : host_(std::move(host)) {}

Viewport::~Viewport() = default;

void Viewport::draw(float x, float y, float w, float h) {
  SceneView& view = host_.view;
  IkDrag& ik = view.ik();
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::Begin("Viewport", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                   ImGuiWindowFlags_NoBackground);  // the picture covers it: 10 % of an idle frame's instructions saved
  ImGui::PopStyleVar();
  const ImVec2 pos = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  width_ = std::max(1, int(avail.x));
  height_ = std::max(1, int(avail.y));
  if (texture_.texture())  // stretched over the panel (drawn at half size while the camera moves)
    ImGui::GetWindowDrawList()->AddImage(textureId(texture_.texture()), pos,
                                         ImVec2(pos.x + float(width_), pos.y + float(height_)), ImVec2(0, 1),
                                         ImVec2(1, 0));
  ImGui::InvisibleButton("##viewport", ImVec2(float(width_), float(height_)),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                             ImGuiButtonFlags_MouseButtonMiddle);
  host_.record("Viewport", host_.selected_link());
  if (ik.active() && ik.stalled() && ik.atSolvedPose(view.q())) {  // said in the viewport while the pose is the closest
    const std::string text = SceneView::ikStallMessage(ik.last());
    ImGui::GetWindowDrawList()->AddText(ImVec2(pos.x + 10, pos.y + 8), IM_COL32(200, 30, 150, 255), text.c_str());
    host_.record_rect("Viewport/IK", pos.x + 10, pos.y + 8, pos.x + 10 + ImGui::CalcTextSize(text.c_str()).x,
                      pos.y + 8 + ImGui::GetTextLineHeight(), text);
  }
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive()) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && io.KeyShift && ik.active()) {  // move the IK target
      const render::Camera c = orbit_.camera();
      const render::Vec3f fwd = render::normalize(c.target - c.eye);
      const render::Vec3f right = render::normalize(render::cross(fwd, render::Vec3f{0, 0, 1}));
      const render::Vec3f up = render::cross(right, fwd);
      const Vec3& p = ik.target().p;
      const render::Vec3f to{float(p.x()) - c.eye.x, float(p.y()) - c.eye.y, float(p.z()) - c.eye.z};
      const float depth = std::max(1e-3f, to.x * fwd.x + to.y * fwd.y + to.z * fwd.z);
      const float per_px = 2.0f * depth * std::tan(0.5f * c.fovy_deg * kPi / 180.0f) / float(height_);
      const render::Vec3f d = right * (io.MouseDelta.x * per_px) - up * (io.MouseDelta.y * per_px);
      ik.moveTarget(Vec3(d.x, d.y, d.z));
      view.markStale();
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {  // orbit
      orbit_.yaw -= io.MouseDelta.x * 0.008f;
      orbit_.pitch = std::clamp(orbit_.pitch + io.MouseDelta.y * 0.008f, -1.56f, 1.56f);
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) || ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {  // pan
      const render::Camera c = orbit_.camera();
      const render::Vec3f fwd = render::normalize(c.target - c.eye);
      const render::Vec3f right = render::normalize(render::cross(fwd, render::Vec3f{0, 0, 1}));
      const render::Vec3f up = render::cross(right, fwd);
      const float per_px = 2.0f * orbit_.distance * std::tan(0.5f * c.fovy_deg * kPi / 180.0f) / float(height_);
      orbit_.target = orbit_.target - right * (io.MouseDelta.x * per_px) + up * (io.MouseDelta.y * per_px);
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0) orbit_.distance *= std::pow(0.88f, io.MouseWheel);
  // A click that did not drag picks the link under the pointer.
  if (ImGui::IsItemHovered() && ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 16) {
    const render::Scene& scene = host_.pose_scene();
    const int body = render::pickBody(scene, orbit_.camera(), width_, height_, io.MousePos.x - pos.x,
                                      io.MousePos.y - pos.y);
    if (body < 0) {
      host_.select({});
    } else if (const std::shared_ptr<const CompiledScene>& shown = view.shown()) {
      const std::string& full = scene.bodies[std::size_t(body)].name;
      const int link = shown->graph.findLink(full);
      if (link >= 0) {
        const std::string& module = shown->graph.modules[std::size_t(shown->graph.links[std::size_t(link)].module)].path;
        const std::string local = module.empty() ? full : full.substr(module.size() + 1);
        host_.select({Selection::Kind::Link, module, local, ""});
        setStatus("picked " + full);
      }
    }
  }
  if (!host_.doc.hasScene() || !host_.doc.compiled()) {
    ImGui::SetCursorScreenPos(ImVec2(pos.x + 12, pos.y + 12));
    ImGui::TextDisabled("%s", host_.doc.hasScene() ? "the scene does not compile: see Errors" : "no scene: File › Open");
  }
  ImGui::End();
}

void Viewport::render() {
  if (width_ <= 0 || height_ <= 0) return;
  const render::Scene& scene = host_.pose_scene();
  const bool changed = host_.view.redrawNeeded();
  // Drawn on demand: only when the scene, the camera or the size changed. While the camera
  // moves, frames are drawn without multisampling and at half the width and height (llvmpipe
  // is bound by the pixels it fills), and shown stretched; the first still frame after is
  // drawn again in full. The depth cues (outlines, the ground shadow) stay on while moving:
  // the outline pass costs little at half size and the shadow's mask is kept while only the
  // camera moves (README, the editor's frame rate).
  const render::Camera cam = orbit_.camera();
  const float key[8] = {cam.eye.x, cam.eye.y, cam.eye.z, cam.target.x, cam.target.y, cam.target.z,
                        float(width_), float(height_)};
  const bool moved = !std::equal(std::begin(key), std::end(key), std::begin(view_key_));
  std::copy(std::begin(key), std::end(key), std::begin(view_key_));
  const int samples = moved ? 0 : host_.samples;
  const int divisor = moved ? 2 : 1;
  if (!changed && !moved && texture_.texture() && drawn_samples_ == samples && drawn_divisor_ == divisor) return;
  drawn_samples_ = samples;
  drawn_divisor_ = divisor;
  host_.view.markDrawn();
  render::RenderOptions ro;
  ro.width = std::max(1, width_ / divisor);
  ro.height = std::max(1, height_ / divisor);
  texture_.resize(ro.width, ro.height, samples);
  texture_.bind();
  host_.renderer.draw(scene, cam, ro);
  texture_.resolve();
  ++draws_;
  host_.restore_context();  // the renderer's label overlay has its own ImGui context
}

void Viewport::fitIfPending(const render::Scene& scene) {
  if (fit_pending_ && !scene.bodies.empty()) {
    const float aspect = height_ > 0 ? float(width_) / float(height_) : 1.5f;
    orbit_ = Orbit::from(render::fitCamera(fit_preset_, render::scenePoints(scene), aspect));
    fit_pending_ = false;
  }
}

void Viewport::fitTo(render::CameraPreset preset) {
  fit_preset_ = preset;
  fit_pending_ = true;
  host_.view.markStale();
}

void Viewport::frameSelection() {
  const render::Scene& scene = host_.pose_scene();
  const std::string link = host_.selected_link();
  render::Scene one;
  for (const render::Body& b : scene.bodies)
    if (b.name == link) one.bodies.push_back(b);
  const std::vector<render::Vec3f> pts = render::scenePoints(one);
  if (link.empty() || pts.empty()) return setStatus("Frame selection: select a link first", true);
  render::Vec3f lo = pts.front(), hi = pts.front();
  for (const render::Vec3f& p : pts) {
    lo = render::Vec3f{std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = render::Vec3f{std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const float radius = std::max(1e-3f, 0.5f * render::length(hi - lo));
  orbit_.target = (lo + hi) * 0.5f;
  orbit_.distance = 1.15f * radius / std::sin(0.5f * orbit_.camera().fovy_deg * kPi / 180.0f);
  fit_pending_ = false;
  setStatus("framed " + link);
}


void Viewport::exportPng(const std::string& path) {
  const render::Scene& scene = host_.pose_scene();
  try {
    render::RenderOptions ro;
    ro.width = std::max(64, width_);
    ro.height = std::max(64, height_);
    const render::Image img = host_.renderer.render(scene, orbit_.camera(), ro);
    render::writePng(img, path);
    setStatus("exported the view to " + path + " (" + std::to_string(ro.width) + "×" + std::to_string(ro.height) + ")");
  } catch (const std::exception& e) {
    setStatus(std::string("export failed: ") + e.what(), true);
  }
  host_.restore_context();
}

}  // namespace rs::app::editor
