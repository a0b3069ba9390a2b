// A soft shadow of the bodies on the ground (the grid's plane) under them: the cue that sets
// a robot on the floor. The light is fixed in the world, 30° off the vertical from −x, +y: a
// point h above the ground shades (x, y) + h · tan 30° · (0.8, −0.6), so shadows fall towards
// the iso and front cameras, where they are seen. Since only the bodies move the shadow, its
// mask is drawn again only when a body, the ground height or the region changed: an orbiting
// editor pays for the ground quad alone.
//
// The mask: every lit caster drawn along the light (a parallel projection) into a small
// single-channel texture over the shadows' footprint plus a margin, each fragment writing
//   occlusion = opacity · exp(−h / fade),   h = height above the ground, fade = 0.5 · L,
// kept by the largest (GL_MAX) so that what is near the floor is darkest; L is the largest of
// the bodies' bounds' width, depth and top height above the ground. Then a separable Gaussian
// blur (σ = 0.025 · L). The ground quad multiplies the colour under it by 1 − 0.5 · mask.
#pragma once

#include "render/math.hpp"
#include "render/scene.hpp"

#include <vector>

namespace rs::render {

/// One body as the shadow pass draws it: a GPU mesh placed in the world.
struct ShadowCaster {
  unsigned vao = 0;      ///< vertex array with the positions at attribute 0, indexed
  int count = 0;         ///< indices to draw (triangles)
  Mat4f model;           ///< world ← mesh
  float opacity = 1;     ///< how dark its shadow is at the floor (the body's alpha)
};

/// The ground shadow (see the header comment). Needs a current GL context for its whole life.
class GroundShadow {
 public:
  /// Compiles the shaders and makes the mask textures. Throws std::runtime_error on a GL error.
  GroundShadow();
  ~GroundShadow();
  GroundShadow(const GroundShadow&) = delete;
  GroundShadow& operator=(const GroundShadow&) = delete;

  /// Draws the mask again when the casters, `bounds` (of the bodies) or `ground_z` differ from
  /// the last call's; keeps the draw framebuffer bound as it was (the viewport is left changed).
  void update(const std::vector<ShadowCaster>& casters, const Bounds& bounds, float ground_z);
  /// Darkens the ground under the bodies in the bound framebuffer (depth-tested, no depth
  /// writes, so bodies in front keep their colour). Nothing when there is no mask.
  void draw(const Mat4f& view_proj);
  /// Times the mask was drawn (it is kept while only the camera moves).
  int maskUpdates() const { return updates_; }

 private:
  static constexpr int kSize = 128;  ///< mask width and height [texels]
  unsigned cast_program_ = 0, blur_program_ = 0, ground_program_ = 0, vao_ = 0;
  unsigned fbo_[2] = {}, texture_[2] = {};  ///< [0] the mask (and the blur's result), [1] the blur's half-way
  int u_cast_model_ = -1, u_cast_center_ = -1, u_cast_half_ = -1, u_cast_ground_ = -1, u_cast_fade_ = -1,
      u_cast_opacity_ = -1, u_cast_shift_ = -1;
  int u_blur_source_ = -1, u_blur_step_ = -1, u_blur_sigma_ = -1;
  int u_ground_view_proj_ = -1, u_ground_center_ = -1, u_ground_half_ = -1, u_ground_z_ = -1, u_ground_mask_ = -1;
  bool valid_ = false;              ///< a mask is held
  float center_[2] = {}, half_ = 0, ground_z_ = 0;
  std::vector<float> key_;          ///< what the held mask was drawn from
  std::vector<float> scratch_key_;
  int updates_ = 0;
};

}  // namespace rs::render
