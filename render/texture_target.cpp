// Texture render targets and image textures (see texture_target.hpp).
#include "render/texture_target.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rs::render {

struct TextureTarget::Impl {
  GLuint texture = 0;           ///< resolved colour, sampled by ImGui
  GLuint texture_fbo = 0;       ///< framebuffer with the texture attached (and the depth when single-sampled)
  GLuint depth = 0;             ///< depth renderbuffer of the single-sampled framebuffer
  GLuint ms_fbo = 0, ms_color = 0, ms_depth = 0;  ///< the multisampled framebuffer, when samples > 1
  int width = 0, height = 0, samples = 0;

  void releaseBuffers() {
    if (texture_fbo) glDeleteFramebuffers(1, &texture_fbo);
    if (depth) glDeleteRenderbuffers(1, &depth);
    if (ms_fbo) glDeleteFramebuffers(1, &ms_fbo);
    if (ms_color) glDeleteRenderbuffers(1, &ms_color);
    if (ms_depth) glDeleteRenderbuffers(1, &ms_depth);
    texture_fbo = depth = ms_fbo = ms_color = ms_depth = 0;
  }

  static void check(int w, int h, int s) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("texture target: cannot make a " + std::to_string(w) + "×" + std::to_string(h) +
                               " framebuffer with " + std::to_string(s) + " samples (status " + std::to_string(status) +
                               ")");
  }
};

TextureTarget::TextureTarget() : impl_(std::make_unique<Impl>()) {}

TextureTarget::~TextureTarget() {
  impl_->releaseBuffers();
  if (impl_->texture) glDeleteTextures(1, &impl_->texture);
}

void TextureTarget::resize(int width, int height, int samples) {
  Impl& m = *impl_;
  width = std::max(1, width);
  height = std::max(1, height);
  samples = samples > 1 ? samples : 0;
  if (m.texture_fbo && width == m.width && height == m.height && samples == m.samples) return;
  m.releaseBuffers();
  m.width = width, m.height = height, m.samples = samples;
  if (!m.texture) glGenTextures(1, &m.texture);
  glBindTexture(GL_TEXTURE_2D, m.texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // Linear: shown 1:1 it is the same as nearest; stretched (a half-size frame) it is smoother.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &m.texture_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m.texture_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m.texture, 0);
  glGenRenderbuffers(1, &m.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, m.depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m.depth);
  Impl::check(width, height, 0);
  if (samples > 1) {
    glGenFramebuffers(1, &m.ms_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, m.ms_fbo);
    glGenRenderbuffers(1, &m.ms_color);
    glBindRenderbuffer(GL_RENDERBUFFER, m.ms_color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m.ms_color);
    glGenRenderbuffers(1, &m.ms_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, m.ms_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m.ms_depth);
    Impl::check(width, height, samples);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void TextureTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->ms_fbo ? impl_->ms_fbo : impl_->texture_fbo);
  glViewport(0, 0, impl_->width, impl_->height);
}

void TextureTarget::resolve() {
  Impl& m = *impl_;
  if (!m.ms_fbo) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.ms_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.texture_fbo);
  glBlitFramebuffer(0, 0, m.width, m.height, 0, 0, m.width, m.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, m.texture_fbo);
}

Image TextureTarget::read() {
  Impl& m = *impl_;
  Image img;
  img.width = m.width;
  img.height = m.height;
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(m.width) * m.height * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.texture_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, m.width, m.height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  img.rgba.resize(rows.size());
  const std::size_t row = static_cast<std::size_t>(m.width) * 4;
  for (int y = 0; y < m.height; ++y)  // GL's first row is the bottom one
    std::copy_n(rows.data() + static_cast<std::size_t>(m.height - 1 - y) * row, row, img.rgba.data() + y * row);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return img;
}

unsigned TextureTarget::texture() const { return impl_->texture; }
int TextureTarget::width() const { return impl_->width; }
int TextureTarget::height() const { return impl_->height; }

void bindWindowFramebuffer(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, width, height);
}

void finishDrawing() { glFinish(); }

void clearFramebuffer(Color color) {
  glDisable(GL_SCISSOR_TEST);
  glClearColor(color.r, color.g, color.b, color.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

ImageTexture::ImageTexture() = default;

ImageTexture::~ImageTexture() {
  if (id_) glDeleteTextures(1, &id_);
}

void ImageTexture::upload(const Image& image) {
  if (!id_) glGenTextures(1, &id_);
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  width_ = image.width;
  height_ = image.height;
}

}  // namespace rs::render
