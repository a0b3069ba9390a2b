// The ground shadow (see ground_shadow.hpp).
#include "render/ground_shadow.hpp"

#include "render/shader_program.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <cmath>

namespace rs::render {

namespace {

/// The light's slant: a point h above the ground shades (x, y) + h · kShift, the light 30° off
/// the vertical (tan 30° = 0.577) from −x, +y, so that shadows fall towards +x, −y (towards
/// the iso and front cameras, where they are seen).
constexpr float kShift[2] = {0.577f * 0.8f, -0.577f * 0.6f};

// The mask: a point at height h above the ground falls on (x, y) + h · shift (the light's slant),
// and the square [c − half, c + half]² maps to clip [−1, 1]².
constexpr const char* kCastVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;
uniform vec2 u_center;
uniform float u_half;
uniform float u_ground;
uniform vec2 u_shift;
out float v_height;
void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  v_height = w.z - u_ground;
  gl_Position = vec4((w.xy + max(v_height, 0.0) * u_shift - u_center) / u_half, 0.0, 1.0);
}
)";

// occlusion = opacity · exp(−h / fade)
constexpr const char* kCastFragment = R"(#version 330 core
in float v_height;
uniform float u_fade;
uniform float u_opacity;
out vec4 frag_color;
void main() { frag_color = vec4(u_opacity * exp(-max(v_height, 0.0) / u_fade), 0.0, 0.0, 1.0); }
)";

// One direction of a separable Gaussian: Σ_i w_i m(p + i·step) / Σ_i w_i, w_i = exp(−i² / 2σ²),
// |i| ≤ 3σ; texels outside the mask count as 0 (nothing casts there).
constexpr const char* kBlurFragment = R"(#version 330 core
uniform sampler2D u_source;
uniform ivec2 u_step;
uniform float u_sigma;
out vec4 frag_color;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(u_source, 0);
  int r = int(ceil(3.0 * u_sigma));
  float sum = 0.0, weights = 0.0;
  for (int i = -r; i <= r; ++i) {
    float w = exp(-float(i * i) / (2.0 * u_sigma * u_sigma));
    ivec2 q = p + i * u_step;
    if (all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, size))) sum += w * texelFetch(u_source, q, 0).r;
    weights += w;
  }
  frag_color = vec4(sum / weights, 0.0, 0.0, 1.0);
}
)";

// The ground quad over the mask's square at z = ground, as a 4-vertex strip from gl_VertexID.
constexpr const char* kGroundVertex = R"(#version 330 core
uniform mat4 u_view_proj;
uniform vec2 u_center;
uniform float u_half;
uniform float u_ground;
out vec2 v_uv;
void main() {
  vec2 c = vec2(float((gl_VertexID & 1) * 2 - 1), float((gl_VertexID & 2) - 1));
  v_uv = c * 0.5 + 0.5;
  gl_Position = u_view_proj * vec4(u_center + c * u_half, u_ground, 1.0);
}
)";

// colour · (1 − 0.5 · mask), by blending dst' = src · dst.
constexpr const char* kGroundFragment = R"(#version 330 core
in vec2 v_uv;
uniform sampler2D u_mask;
out vec4 frag_color;
void main() {
  float s = texture(u_mask, v_uv).r;
  if (s < 0.004) discard;
  frag_color = vec4(vec3(1.0 - 0.5 * s), 1.0);
}
)";

}  // namespace

GroundShadow::GroundShadow() {
  cast_program_ = linkShaderProgram(kCastVertex, kCastFragment);
  u_cast_model_ = glGetUniformLocation(cast_program_, "u_model");
  u_cast_center_ = glGetUniformLocation(cast_program_, "u_center");
  u_cast_half_ = glGetUniformLocation(cast_program_, "u_half");
  u_cast_ground_ = glGetUniformLocation(cast_program_, "u_ground");
  u_cast_fade_ = glGetUniformLocation(cast_program_, "u_fade");
  u_cast_opacity_ = glGetUniformLocation(cast_program_, "u_opacity");
  u_cast_shift_ = glGetUniformLocation(cast_program_, "u_shift");
  blur_program_ = linkShaderProgram(kFullScreenVertex, kBlurFragment);
  u_blur_source_ = glGetUniformLocation(blur_program_, "u_source");
  u_blur_step_ = glGetUniformLocation(blur_program_, "u_step");
  u_blur_sigma_ = glGetUniformLocation(blur_program_, "u_sigma");
  ground_program_ = linkShaderProgram(kGroundVertex, kGroundFragment);
  u_ground_view_proj_ = glGetUniformLocation(ground_program_, "u_view_proj");
  u_ground_center_ = glGetUniformLocation(ground_program_, "u_center");
  u_ground_half_ = glGetUniformLocation(ground_program_, "u_half");
  u_ground_z_ = glGetUniformLocation(ground_program_, "u_ground");
  u_ground_mask_ = glGetUniformLocation(ground_program_, "u_mask");
  glGenVertexArrays(1, &vao_);
  GLint draw_fb = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
  glGenTextures(2, texture_);
  glGenFramebuffers(2, fbo_);
  for (int i = 0; i < 2; ++i) {
    glBindTexture(GL_TEXTURE_2D, texture_[i]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kSize, kSize, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_[i]);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_[i], 0);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
}

GroundShadow::~GroundShadow() {
  glDeleteFramebuffers(2, fbo_);
  glDeleteTextures(2, texture_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(cast_program_);
  glDeleteProgram(blur_program_);
  glDeleteProgram(ground_program_);
}

void GroundShadow::update(const std::vector<ShadowCaster>& casters, const Bounds& bounds, float ground_z) {
  if (casters.empty() || bounds.empty()) {
    valid_ = false;
    key_.clear();
    return;
  }
  std::vector<float>& k = scratch_key_;
  k.clear();
  k.insert(k.end(), {bounds.min.x, bounds.min.y, bounds.min.z, bounds.max.x, bounds.max.y, bounds.max.z, ground_z});
  for (const ShadowCaster& c : casters) {
    k.insert(k.end(), {static_cast<float>(c.vao), static_cast<float>(c.count), c.opacity});
    k.insert(k.end(), c.model.m, c.model.m + 16);
  }
  if (valid_ && k == key_) return;
  key_.swap(scratch_key_);
  ++updates_;

  const Vec3f size = bounds.max - bounds.min;
  const float top = std::max(0.0f, bounds.max.z - ground_z);  // the highest point above the ground
  const float largest = std::max({size.x, size.y, top, 1e-4f});
  const float sigma = 0.025f * largest;  // blur [m]
  // The footprint: the bounds' xy and their top's shadow, (x, y) + top · shift.
  const float x0 = std::min(bounds.min.x, bounds.min.x + top * kShift[0]), x1 = std::max(bounds.max.x, bounds.max.x + top * kShift[0]);
  const float y0 = std::min(bounds.min.y, bounds.min.y + top * kShift[1]), y1 = std::max(bounds.max.y, bounds.max.y + top * kShift[1]);
  half_ = 0.5f * std::max(x1 - x0, y1 - y0) + 3.5f * sigma;  // room for the blur
  center_[0] = 0.5f * (x0 + x1);
  center_[1] = 0.5f * (y0 + y1);
  ground_z_ = ground_z;

  GLint draw_fb = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fb);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_[0]);
  glViewport(0, 0, kSize, kSize);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendEquation(GL_MAX);
  glUseProgram(cast_program_);
  glUniform2f(u_cast_center_, center_[0], center_[1]);
  glUniform1f(u_cast_half_, half_);
  glUniform1f(u_cast_ground_, ground_z);
  glUniform1f(u_cast_fade_, 0.5f * largest);
  glUniform2f(u_cast_shift_, kShift[0], kShift[1]);
  for (const ShadowCaster& c : casters) {
    glUniformMatrix4fv(u_cast_model_, 1, GL_FALSE, c.model.m);
    glUniform1f(u_cast_opacity_, c.opacity);
    glBindVertexArray(c.vao);
    glDrawElements(GL_TRIANGLES, c.count, GL_UNSIGNED_INT, nullptr);
  }
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_BLEND);
  // Blur across x into [1], then across y back into [0].
  const float sigma_texels = sigma / (2.0f * half_) * static_cast<float>(kSize);
  glUseProgram(blur_program_);
  glUniform1i(u_blur_source_, 0);
  glUniform1f(u_blur_sigma_, std::max(0.5f, sigma_texels));
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vao_);
  for (int pass = 0; pass < 2; ++pass) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_[1 - pass]);
    glBindTexture(GL_TEXTURE_2D, texture_[pass]);
    glUniform2i(u_blur_step_, pass == 0 ? 1 : 0, pass == 0 ? 0 : 1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(draw_fb));
  valid_ = true;
}

void GroundShadow::draw(const Mat4f& view_proj) {
  if (!valid_) return;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  // Pulled a little towards the eye so that it lies over the grid lines in the same plane.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -1.0f);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_ZERO, GL_SRC_COLOR, GL_ZERO, GL_ONE);
  glUseProgram(ground_program_);
  glUniformMatrix4fv(u_ground_view_proj_, 1, GL_FALSE, view_proj.m);
  glUniform2f(u_ground_center_, center_[0], center_[1]);
  glUniform1f(u_ground_half_, half_);
  glUniform1f(u_ground_z_, ground_z_);
  glUniform1i(u_ground_mask_, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_[0]);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_BLEND);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

}  // namespace rs::render
