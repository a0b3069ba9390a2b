// The editor's viewport (the centre panel): the posed scene (scene_view.hpp) drawn by the
// renderer into a texture shown under the panels, only when the scene, the camera or the size
// changed; while the camera moves without multisampling and at half the width and height,
// shown stretched, the first still frame after drawn again in full. Left-drag orbits, right-
// or middle-drag pans, the wheel zooms; a click that did not drag picks the link under the
// pointer; Shift+left-drag moves the IK target in the camera's plane. The camera fits the
// scene when a file opens and on a preset (View › Camera), or the selected link (View › Frame
// selection); File › Export view as PNG draws the view at the viewport's size.
//
// Widget names: "Viewport" (its text: the selected link), "Viewport/IK" (an IK target out of
// reach). ImGui stays inside viewport.cpp.
#pragma once

#include "render/camera.hpp"
#include "render/texture_target.hpp"

#include <functional>
#include <string>

namespace rs::render {
class Renderer;
struct Scene;
}  // namespace rs::render

namespace rs::app::editor {

class Document;
class SceneView;
struct Selection;

/// The camera as the designer moves it: orbit about a target.
struct Orbit {
  render::Vec3f target{0, 0, 0.5f};  ///< point orbited [m]
  float distance = 4;                ///< eye to target [m]
  float yaw = -0.785f;               ///< azimuth of the eye about +z [rad]
  float pitch = 0.6f;                ///< elevation of the eye [rad]

  /// The camera at the eye d = (cos pitch cos yaw, cos pitch sin yaw, sin pitch) · distance from the target.
  render::Camera camera() const;
  /// The orbit through a fitted camera's eye and target.
  static Orbit from(const render::Camera& c);
};

/// What the viewport needs from the editor around it.
struct ViewportHost {
  Document& doc;                                                          ///< the document shown
  render::Renderer& renderer;                                             ///< draws the scene
  SceneView& view;                                                        ///< the pose, the IK target
  std::function<void(const std::string& name, std::string text)> record;  ///< registers the last ImGui item
  /// Registers a rectangle [px] that is not an ImGui item.
  std::function<void(const std::string& name, float x0, float y0, float x1, float y1, std::string text)> record_rect;
  std::function<void(std::string text, bool error)> status;               ///< the status bar
  std::function<std::string()> selected_link;                             ///< full name of the selected link ("" none)
  std::function<void(const Selection&)> select;                           ///< selects a picked link
  std::function<const render::Scene&()> pose_scene;                       ///< poses the scene (when stale) and gives it
  std::function<void()> restore_context;                                  ///< after the renderer used its own ImGui context
  int samples = 4;                                                        ///< MSAA samples of a still frame
};

/// The viewport (see the header comment). Needs a current GL context for its whole life.
class Viewport {
 public:
  /// A viewport drawing the host's view.
  explicit Viewport(ViewportHost host);
  ~Viewport();
  Viewport(const Viewport&) = delete;
  Viewport& operator=(const Viewport&) = delete;

  /// Draws the panel as a fixed window at (x, y), w × h, and takes the pointer's input.
  void draw(float x, float y, float w, float h);
  /// Draws the scene into the texture when it, the camera or the size changed (after the UI was built).
  void render();
  /// Fits the camera to `scene` when a fit is pending and the scene has bodies.
  void fitIfPending(const render::Scene& scene);
  /// Fits the camera to the scene from `preset` when it is next posed (View › Camera).
  void fitTo(render::CameraPreset preset);
  /// Fits the camera to the scene from the last preset when it is next posed (a file opened).
  void refit() { fit_pending_ = true; }
  /// Fits the camera about the selected link, keeping the view direction.
  void frameSelection();
  /// Writes the view as a PNG at the viewport's size (at least 64 × 64); says so in the status bar.
  void exportPng(const std::string& path);

 private:
  void setStatus(std::string text, bool error = false) { host_.status(std::move(text), error); }

  ViewportHost host_;
  Orbit orbit_;
  bool fit_pending_ = true;
  render::CameraPreset fit_preset_ = render::CameraPreset::Iso;
  render::TextureTarget texture_;
  int width_ = 0, height_ = 0;  ///< the panel's drawing area [px]
  float view_key_[8] = {};      ///< camera eye, target and viewport size the texture was drawn for
  int drawn_samples_ = -1;      ///< samples the texture was drawn with
  int drawn_divisor_ = 1;       ///< the texture holds the viewport at 1/divisor of its width and height
  int draws_ = 0;               ///< times the viewport was drawn (benchmarks)
};

}  // namespace rs::app::editor
