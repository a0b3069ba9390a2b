// The edge pass (see post_process.hpp).
#include "render/post_process.hpp"

#include "render/shader_program.hpp"

#include <glad/gl.h>

namespace rs::render {

namespace {

// d(p): distance along the view axis from the window depth w: z_ndc = 2w − 1 and
//   perspective  z_ndc = −P22 − P23 / z_eye   →  d = −z_eye = P23 / (z_ndc + P22)
//   orthographic z_ndc = P22 z_eye + P23      →  d = (P23 − z_ndc) / P22.
// a(d) = 1/d (perspective) or d (orthographic) is affine across the screen on a plane, so
//   jump = 1 / ((a_l + a_r) / 2) − d_c = 2 d_l d_r / (d_l + d_r) − d_c   (perspective;
//   (d_l + d_r) / 2 − d_c orthographic)
// is how much nearer the pixel is than the plane through its neighbours [m] (≈ 0 on any plane,
// half the step at a silhouette; a neighbour's d is the smaller of those 1 and 3 pixels away,
// which never makes a jump where there is none and bridges one-pixel cracks). A crease's angle across the pixel in one direction is
//   θ = atan((d_r − d_c) / b) − atan((d_c − d_l) / b),  b = the pixel's width at d_c × |o|,
// positive where the surface folds towards the viewer (convex); the crease measure is the
// smaller of θ over 1 and over 5 pixels, so that what folds at the pixel scale only (gear
// teeth a few pixels apart) is not outlined.
constexpr const char* kEdgeFragment = R"(#version 330 core
uniform sampler2D u_depth;
uniform float u_p22;
uniform float u_p23;
uniform int u_ortho;
uniform float u_pixel;
uniform vec2 u_jump;
uniform vec2 u_crease;
uniform vec2 u_darkness;
out vec4 frag_color;
ivec2 g_max;
float dist(ivec2 p) {
  float z = 2.0 * texelFetch(u_depth, clamp(p, ivec2(0), g_max), 0).r - 1.0;
  return u_ortho != 0 ? (u_p23 - z) / u_p22 : u_p23 / (z + u_p22);
}
float strength(float jump, float crease, float width) {
  // A jump counts from u_jump.x of the scene's size, and never below six pixels' width (the
  // relief of teeth a few pixels wide is not an outline).
  float j0 = max(u_jump.x, 6.0 * width);
  return max(u_darkness.x * smoothstep(j0, max(u_jump.y, 2.0 * j0), jump),
             u_darkness.y * smoothstep(u_crease.x, u_crease.y, crease));
}
float jumpOf(float l, float r, float c) {
  return u_ortho != 0 ? 0.5 * (l + r) - c : 2.0 * l * r / (l + r) - c;
}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  g_max = textureSize(u_depth, 0) - 1;
  if (texelFetch(u_depth, p, 0).r >= 1.0) {  // the background (reached in the two-step path only)
    frag_color = vec4(1.0);
    return;
  }
  float dc = dist(p);
  float width = u_ortho != 0 ? u_pixel : u_pixel * dc;
  const ivec2 dirs[4] = ivec2[4](ivec2(1, 0), ivec2(0, 1), ivec2(1, 1), ivec2(1, -1));
  const float span[4] = float[4](1.0, 1.0, 1.41421356, 1.41421356);
  // The nearest neighbours first: the wider ones below only lower both measures, so a pixel
  // that is no outline by these (most of every face) is done after 9 fetches.
  float dl[4], dr[4];
  float jump = 0.0, crease = 0.0;
  for (int i = 0; i < 4; ++i) {
    dl[i] = dist(p - dirs[i]);
    dr[i] = dist(p + dirs[i]);
    jump = max(jump, jumpOf(dl[i], dr[i], dc));
    float b = width * span[i];
    crease = max(crease, atan((dr[i] - dc) / b) - atan((dc - dl[i]) / b));
  }
  if (strength(jump, crease, width) < 0.004) {
    frag_color = vec4(1.0);
    return;
  }
  jump = 0.0;
  crease = 0.0;
  for (int i = 0; i < 4; ++i) {
    // A neighbour counts by the nearer of it and the pixel 2 further on: a one-pixel crack
    // between a mesh's triangles (the far depth showing through) is bridged; a true outline
    // is far on both.
    float dl3 = dist(p - 3 * dirs[i]), dr3 = dist(p + 3 * dirs[i]);
    jump = max(jump, jumpOf(min(dl[i], dl3), min(dr[i], dr3), dc));
    float b = width * span[i];
    float near = atan((dr[i] - dc) / b) - atan((dc - dl[i]) / b);
    // The same fold over 5 pixels: a real crease folds at both scales, small teeth and ribs
    // (a gear's rim) fold back and forth within them and drop out.
    float dl5 = dist(p - 5 * dirs[i]), dr5 = dist(p + 5 * dirs[i]);
    float far = atan((dr5 - dc) / (5.0 * b)) - atan((dc - dl5) / (5.0 * b));
    crease = max(crease, min(near, far));
  }
  frag_color = vec4(vec3(1.0 - strength(jump, crease, width)), 1.0);
}
)";

// The second step in a multisampled target: the factor found per pixel, applied per sample.
constexpr const char* kApplyFragment = R"(#version 330 core
uniform sampler2D u_factor;
out vec4 frag_color;
void main() { frag_color = vec4(vec3(texelFetch(u_factor, ivec2(gl_FragCoord.xy), 0).r), 1.0); }
)";

/// The depth format of the framebuffer bound for drawing (0: none, or none a copy can match).
GLenum boundDepthFormat(GLint framebuffer) {
  const GLenum depth = framebuffer == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
  GLint type = GL_NONE;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
  if (type == GL_NONE) return 0;
  GLint bits = 0, component = GL_NONE, stencil = 0;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, depth, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &component);
  const GLenum stencil_attachment = framebuffer == 0 ? GL_STENCIL : GL_STENCIL_ATTACHMENT;
  GLint stencil_type = GL_NONE;
  glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, stencil_attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
                                        &stencil_type);
  if (stencil_type != GL_NONE)
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, stencil_attachment, GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE,
                                          &stencil);
  if (component == GL_FLOAT) return stencil > 0 ? GL_DEPTH32F_STENCIL8 : GL_DEPTH_COMPONENT32F;
  if (stencil > 0) return bits == 24 ? GL_DEPTH24_STENCIL8 : 0;
  if (bits == 16) return GL_DEPTH_COMPONENT16;
  if (bits == 24) return GL_DEPTH_COMPONENT24;
  if (bits == 32) return GL_DEPTH_COMPONENT32;
  return 0;
}

}  // namespace


EdgePass::EdgePass() {
  program_ = linkShaderProgram(kFullScreenVertex, kEdgeFragment);
  u_depth_ = glGetUniformLocation(program_, "u_depth");
  u_p22_ = glGetUniformLocation(program_, "u_p22");
  u_p23_ = glGetUniformLocation(program_, "u_p23");
  u_ortho_ = glGetUniformLocation(program_, "u_ortho");
  u_pixel_ = glGetUniformLocation(program_, "u_pixel");
  u_jump_ = glGetUniformLocation(program_, "u_jump");
  u_crease_ = glGetUniformLocation(program_, "u_crease");
  u_darkness_ = glGetUniformLocation(program_, "u_darkness");
  apply_program_ = linkShaderProgram(kFullScreenVertex, kApplyFragment);
  u_factor_ = glGetUniformLocation(apply_program_, "u_factor");
  glGenVertexArrays(1, &vao_);
}

EdgePass::~EdgePass() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (depth_) glDeleteTextures(1, &depth_);
  if (factor_fbo_) glDeleteFramebuffers(1, &factor_fbo_);
  if (factor_depth_) glDeleteRenderbuffers(1, &factor_depth_);
  if (factor_) glDeleteTextures(1, &factor_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
  glDeleteProgram(apply_program_);
}

bool EdgePass::ensureFactorTarget(int width, int height) {
  if (factor_fbo_ && width == factor_width_ && height == factor_height_ && format_ == factor_format_) return true;
  GLint draw_fb = 0, read_fb = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
  if (!factor_) glGenTextures(1, &factor_);
  if (!factor_fbo_) glGenFramebuffers(1, &factor_fbo_);
  glBindTexture(GL_TEXTURE_2D, factor_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  // Its own depth, a copy of the copy, so that its pass too skips the background early.
  if (!factor_depth_) glGenRenderbuffers(1, &factor_depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, factor_depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, format_, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  const bool stencil = format_ == GL_DEPTH24_STENCIL8 || format_ == GL_DEPTH32F_STENCIL8;
  glBindFramebuffer(GL_FRAMEBUFFER, factor_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, factor_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                            GL_RENDERBUFFER, factor_depth_);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fb));
  factor_width_ = complete ? width : 0;
  factor_height_ = complete ? height : 0;
  factor_format_ = complete ? format_ : 0;
  return complete;
}

bool EdgePass::apply(const EdgeFrame& f) {
  if (f.width <= 0 || f.height <= 0) return false;
  GLint draw_fb = 0, read_fb = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_fb);
  const GLenum format = boundDepthFormat(draw_fb);
  if (format == 0) return false;
  if (!fbo_ || format != format_ || f.width != width_ || f.height != height_) {
    if (!fbo_) glGenFramebuffers(1, &fbo_);
    if (!depth_) glGenTextures(1, &depth_);
    glBindTexture(GL_TEXTURE_2D, depth_);
    const bool stencil = format == GL_DEPTH24_STENCIL8 || format == GL_DEPTH32F_STENCIL8;
    const GLenum pixel_type = format == GL_DEPTH24_STENCIL8 ? GL_UNSIGNED_INT_24_8
                              : format == GL_DEPTH32F_STENCIL8 ? GL_FLOAT_32_UNSIGNED_INT_24_8_REV
                              : format == GL_DEPTH_COMPONENT32F ? GL_FLOAT
                                                                : GL_UNSIGNED_INT;
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), f.width, f.height, 0,
                 stencil ? GL_DEPTH_STENCIL : GL_DEPTH_COMPONENT, pixel_type, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D,
                           depth_, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fb));
    format_ = complete ? format : 0;
    width_ = f.width, height_ = f.height;
    if (!complete) return false;
  }
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {  // earlier errors are not the copy's
  }
  // The copy: depth only, nearest (a multisampled source is resolved to one sample a pixel).
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  glBlitFramebuffer(0, 0, f.width, f.height, 0, 0, f.width, f.height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  const bool copied = glGetError() == GL_NO_ERROR;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fb));
  if (!copied) return false;

  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  const bool two_step = samples > 1 && ensureFactorTarget(f.width, f.height);
  if (two_step) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, factor_fbo_);
    glBlitFramebuffer(0, 0, f.width, f.height, 0, 0, f.width, f.height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_fb));
    glClearColor(1, 1, 1, 1);  // no outline where the pass does not reach
    glClear(GL_COLOR_BUFFER_BIT);
  }
  // Only where a body is: the pass lies at depth 1 (glDepthRange) and passes where the
  // stored depth is nearer, so the background is rejected before shading (no discard in the
  // shader keeps that test early).
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthRange(1.0, 1.0);
  glDepthMask(GL_FALSE);
  glDisable(GL_BLEND);
  glUseProgram(program_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, depth_);
  glUniform1i(u_depth_, 0);
  glUniform1f(u_p22_, f.projection(2, 2));
  glUniform1f(u_p23_, f.projection(2, 3));
  glUniform1i(u_ortho_, f.orthographic ? 1 : 0);
  // A pixel's width at distance d: d · 2 / (P11 · height) (perspective, P11 = cot(fovy / 2)), or
  // 2 / (P11 · height) (orthographic, P11 = 2 / visible height).
  glUniform1f(u_pixel_, 2.0f / (f.projection(1, 1) * static_cast<float>(f.height)));
  glUniform2f(u_jump_, 0.004f * f.scene_size, 0.012f * f.scene_size);
  glUniform2f(u_crease_, 0.436f, 0.785f);  // 25° to 45°
  glUniform2f(u_darkness_, 0.62f, 0.30f);
  glBindVertexArray(vao_);
  if (two_step) {
    // llvmpipe shades a multisampled target per sample: the factor is found once per pixel
    // into a single-sampled texture, then applied to the samples by a one-fetch pass, still
    // depth-tested, so that a pixel's background samples keep their colour (the outline is
    // antialiased along the silhouette).
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
    glUseProgram(apply_program_);
    glBindTexture(GL_TEXTURE_2D, factor_);
    glUniform1i(u_factor_, 0);
  }
  glEnable(GL_BLEND);
  // colour · (1 − s), the alpha kept: dst' = src · dst.
  glBlendFuncSeparate(GL_ZERO, GL_SRC_COLOR, GL_ZERO, GL_ONE);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_BLEND);
  glDepthRange(0.0, 1.0);
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  return true;
}

}  // namespace rs::render
