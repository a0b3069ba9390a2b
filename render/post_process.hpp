// Silhouette and crease outlines: a screen-space pass on the depth buffer, drawn after the
// opaque lit bodies and before what is left without outlines (unlit markers, the grid, the
// translucent X-ray bodies, which blend over the outlines of what they hold).
//
// The depth of the framebuffer bound for drawing is copied into a texture (a blit, which also
// resolves multisampled depth), then one pass over the image multiplies the colour by
// 1 − s where s marks
//   - silhouettes: the pixel lies nearer than the line through its two neighbours (in 4
//     directions) by more than 0.4 % of the scene's size and six pixels' width (the depth
//     jump at an outline); planes give no jump since 1/distance (perspective) or distance
//     (orthographic) is affine across the screen on them, so steep faces are not outlined;
//   - creases: convex folds of more than 25° (full at 45°) between the one-sided slopes
//     either side of the pixel, at 1 and at 5 pixels' distance both, so the facets of a
//     tessellated round (22.5° apart or less) are not outlined, nor teeth and ribs a few
//     pixels wide; a 90° edge between two pixel centres folds by 45° at each of them.
// Outlines lie on the nearer side only. The pass is depth-tested against depth 1, so the
// background is neither shaded (llvmpipe rejects it before the shader) nor darkened, and in
// a multisampled target an outline stops at the silhouette's own samples (antialiased). There
// the factor 1 − s is found per pixel into a single-sampled texture first and then applied
// per sample (llvmpipe shades multisampled targets per sample).
#pragma once

#include "render/math.hpp"

namespace rs::render {

/// What the edge pass needs to know of the frame it outlines.
struct EdgeFrame {
  int width = 0, height = 0;      ///< size of the bound framebuffer [px]
  Mat4f projection;               ///< the frame's projection (depth → distance, a pixel's width)
  bool orthographic = false;      ///< parallel projection
  float scene_size = 1;           ///< diagonal of the bodies' bounds [m]: depth jumps are measured against it
};

/// The edge pass (see the header comment). Needs a current GL context for its whole life.
class EdgePass {
 public:
  /// Compiles the pass's shader. Throws std::runtime_error on a GL error.
  EdgePass();
  ~EdgePass();
  EdgePass(const EdgePass&) = delete;
  EdgePass& operator=(const EdgePass&) = delete;

  /// Darkens the colour of the framebuffer bound for drawing at the silhouettes and creases
  /// of what its depth holds. Returns false, drawing nothing, when that depth cannot be copied
  /// (no depth buffer, or a format the copy does not take). Leaves blending and depth testing off.
  bool apply(const EdgeFrame& frame);

 private:
  /// (Re)makes the single-sampled factor texture of a multisampled target; false if it cannot be.
  bool ensureFactorTarget(int width, int height);

  unsigned program_ = 0, apply_program_ = 0, vao_ = 0;
  unsigned fbo_ = 0, depth_ = 0;          ///< the depth copy
  int width_ = 0, height_ = 0;
  unsigned format_ = 0;                   ///< GL internal format of the copy
  unsigned factor_fbo_ = 0, factor_ = 0;  ///< per-pixel factor 1 − s (multisampled targets only)
  unsigned factor_depth_ = 0;             ///< the factor pass's depth (a copy of the copy)
  int factor_width_ = 0, factor_height_ = 0;
  unsigned factor_format_ = 0;
  int u_depth_ = -1, u_p22_ = -1, u_p23_ = -1, u_ortho_ = -1, u_pixel_ = -1, u_jump_ = -1, u_crease_ = -1,
      u_darkness_ = -1, u_factor_ = -1;
};

}  // namespace rs::render
