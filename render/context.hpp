// The OpenGL 3.3 core context the renderer draws in. Context creation is the only
// platform-specific part of render/: one small file per platform (context_osmesa.cpp for
// headless rendering now; a GLFW window context can follow), each loading the GL functions
// through glad from its own GetProcAddress.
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

}  // namespace rs::render
