// Headless OpenGL through OSMesa (see context.hpp). glad is included before GL/osmesa.h so
// that its GL declarations win, and the GL functions are loaded with OSMesaGetProcAddress:
// nothing links libGL (PLATFORM.md: GLVND's stubs would take the calls).
#include "render/context.hpp"

#include <glad/gl.h>
// glad first, then OSMesa.
#include <GL/osmesa.h>

#include <vector>

namespace rs::render {

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  ///< the context's own (unused) colour buffer
  static constexpr int kSize = 8;     ///< its width and height
};

OffscreenContext::OffscreenContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->context) throw ContextError("cannot create an OSMesa OpenGL 3.3 core context");
  impl_->buffer.assign(4 * Impl::kSize * Impl::kSize, 0);
  makeCurrent();
  if (gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)) == 0) {
    OSMesaDestroyContext(impl_->context);
    impl_->context = nullptr;
    throw ContextError("cannot load the OpenGL functions through OSMesaGetProcAddress");
  }
}

OffscreenContext::~OffscreenContext() {
  if (impl_ && impl_->context) OSMesaDestroyContext(impl_->context);
}

void OffscreenContext::makeCurrent() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, Impl::kSize, Impl::kSize))
    throw ContextError("cannot make the OSMesa context current");
}

std::string OffscreenContext::description() const {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(version ? version : "?") + ", " + (renderer ? renderer : "?");
}

}  // namespace rs::render
