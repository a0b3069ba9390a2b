// Render targets the editor composes its frames from: a colour texture drawn into through a
// framebuffer (the viewport, then shown as an ImGui image; the whole headless frame), and a
// texture holding an image (a plot). Both need a current GL context for their whole life.
#pragma once

#include "render/image.hpp"
#include "render/math.hpp"

#include <memory>

namespace rs::render {

/// A width × height RGBA colour texture with a depth buffer, drawn into through a
/// multisampled framebuffer when samples > 1 and resolved into the texture by resolve().
/// The texture's name stays the same across resizes, so an image showing it stays valid.
class TextureTarget {
 public:
  /// Makes an empty target (no storage until resize).
  TextureTarget();
  ~TextureTarget();
  TextureTarget(const TextureTarget&) = delete;
  TextureTarget& operator=(const TextureTarget&) = delete;

  /// (Re)specifies the storage when the size or sample count changed. Throws std::runtime_error
  /// when the framebuffer cannot be made.
  void resize(int width, int height, int samples);
  /// Binds the framebuffer to draw into (the multisampled one when there is one) and sets
  /// the viewport to the whole target.
  void bind();
  /// Copies the multisampled colour into the texture (nothing without multisampling).
  void resolve();
  /// The texture's pixels, top row first (call resolve first when multisampled).
  Image read();
  /// The GL name of the colour texture (an ImTextureID for ImGui::Image).
  unsigned texture() const;
  /// Width in pixels (0 before resize).
  int width() const;
  /// Height in pixels (0 before resize).
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Binds the window's own framebuffer (0) and sets the viewport to width × height.
void bindWindowFramebuffer(int width, int height);

/// Waits until GL has finished every command issued (frame timing).
void finishDrawing();

/// Clears the colour and depth of the framebuffer bound now to `color`.
void clearFramebuffer(Color color);

/// A texture holding an image, for showing it (a plot) in the editor.
class ImageTexture {
 public:
  /// Makes an empty texture.
  ImageTexture();
  ~ImageTexture();
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;

  /// Uploads an image (top row first) into the texture, replacing what it held.
  void upload(const Image& image);
  /// The GL name of the texture.
  unsigned id() const { return id_; }
  /// Width of the image uploaded last [px].
  int width() const { return width_; }
  /// Height of the image uploaded last [px].
  int height() const { return height_; }

 private:
  unsigned id_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace rs::render
