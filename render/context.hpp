// The OpenGL 3.3 core context the renderer draws in. Context creation is the only
// platform-specific part of render/: one small file per platform (context_osmesa.cpp for
// headless rendering, context_glfw.cpp for a window), each loading the GL functions through
// glad from its own GetProcAddress. One kind of context per process: glad's function
// pointers are global.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace rs::render {

/// No OpenGL context could be made (no OSMesa, no 3.3 core profile, or no GL functions).
class ContextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A headless OpenGL 3.3 core context (OSMesa, llvmpipe), current on the creating thread.
/// The renderer draws into its own framebuffer objects, so the context's own buffer is tiny.
class OffscreenContext {
 public:
  /// Creates the context, makes it current and loads the GL functions. Throws ContextError.
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread again.
  void makeCurrent();
  /// "GL_VERSION, GL_RENDERER", e.g. "4.5 (Core Profile) Mesa 22.3.6, llvmpipe (...)".
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A window with an OpenGL 3.3 core context (GLFW; under X11, also Xvfb), current on the
/// creating thread. The renderer draws into it with Renderer::draw.
class WindowContext {
 public:
  /// Opens a width × height window (hidden when `visible` is false) with `samples` MSAA
  /// samples in its framebuffer, makes its context current and loads the GL functions.
  /// Throws ContextError (no display, no 3.3 core profile, no GL functions).
  WindowContext(int width, int height, const std::string& title, int samples = 4, bool visible = true);
  ~WindowContext();
  WindowContext(const WindowContext&) = delete;
  WindowContext& operator=(const WindowContext&) = delete;

  /// Makes this context current on the calling thread again.
  void makeCurrent();
  /// Shows the frame drawn since the last call.
  void swapBuffers();
  /// Handles pending window events (input, resize, close).
  void pollEvents();
  /// True once the user asked to close the window.
  bool shouldClose() const;
  /// Size of the window's framebuffer in pixels.
  void framebufferSize(int& width, int& height) const;
  /// The GLFWwindow*, for input handling and the ImGui GLFW backend.
  void* nativeHandle() const;
  /// "GL_VERSION, GL_RENDERER".
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rs::render
