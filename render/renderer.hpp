// The OpenGL 3.3 core renderer: draws a Scene (Blinn–Phong shading, ground grid, axis
// triads, highlighted bodies, translucent X-ray bodies, labels, a colour legend; as depth
// cues, outlines and a ground shadow, each switchable) and Plots, into images through a
// multisampled framebuffer (resolved before read-back), or into the framebuffer bound by a
// window.
//
// A Renderer needs a current GL context (OffscreenContext, or a window's later) for its
// whole life; it keeps its shaders, framebuffers and the GPU copies of meshes, uploaded once
// per Mesh object.
#pragma once

#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/plot.hpp"
#include "render/scene.hpp"

#include <memory>

namespace rs::render {

/// How a scene frame is drawn.
struct RenderOptions {
  int width = 320;                                ///< image width [px]
  int height = 240;                               ///< image height [px]
  int samples = 4;                                ///< MSAA samples; 0 or 1: no multisampling
  Color background_top{0.86f, 0.89f, 0.93f, 1};   ///< background at the top edge
  Color background_bottom{0.98f, 0.98f, 0.99f, 1};///< background at the bottom edge
  Color grid_color{0.62f, 0.65f, 0.70f, 1};       ///< ground grid lines
  bool edges = true;          ///< dark outlines at silhouettes and creases of opaque lit bodies (post_process.hpp)
  bool ground_shadow = true;  ///< soft shadow of the bodies on the ground, with the grid only (ground_shadow.hpp)
};

/// How a plot is drawn.
struct PlotOptions {
  int width = 800;          ///< image width [px]
  int height = 500;         ///< image height [px]
  float font_size = 0;      ///< text height [px]; 0: from the image height (height / 26, 12 to 18 px)
};

/// The renderer (see the header comment). Not copyable; one per GL context.
class Renderer {
 public:
  /// Compiles the shaders in the current context. Throws std::runtime_error on a GL error.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws a scene into an image of options.width × options.height.
  Image render(const Scene& scene, const Camera& camera, const RenderOptions& options);

  /// Draws a scene into the framebuffer currently bound (a window's), options.width ×
  /// options.height; multisampling is then the framebuffer's own.
  void draw(const Scene& scene, const Camera& camera, const RenderOptions& options);

  /// Reads the bottom-left width × height pixels of the window's back buffer (framebuffer
  /// 0, e.g. after draw) into an image: screenshots of a window.
  Image readWindow(int width, int height);

  /// Draws a plot into an image.
  Image renderPlot(const Plot& plot, const PlotOptions& options);

  /// Number of meshes whose GPU copy is held.
  std::size_t uploadedMeshes() const;

  /// Times the ground shadow's mask was drawn (it is kept while only the camera moves).
  int groundShadowUpdates() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rs::render
