// Cameras: explicit eye/target/up, or a preset direction fitted to the scene's bounds.
//
// Presets in the engine's z-up world (as CAD views): front looks along +y (x to the right),
// side looks along −x (y to the right), top looks down −z (x right, y up), iso looks from
// (+1, −1, +1) towards the target (the front-right-top isometric view).
#pragma once

#include "render/math.hpp"
#include "render/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rs::render {

/// A pinhole (or orthographic) camera.
struct Camera {
  Vec3f eye{2, -2, 2};         ///< position [m]
  Vec3f target{0, 0, 0};       ///< point looked at [m]
  Vec3f up{0, 0, 1};           ///< roughly up on screen
  float fovy_deg = 28;         ///< vertical field of view (perspective) [deg]
  bool orthographic = false;   ///< parallel projection instead of perspective
  float ortho_height = 2;      ///< orthographic: visible height at the target [m]
  float near_plane = 0;        ///< 0: chosen from the scene bounds
  float far_plane = 0;         ///< 0: chosen from the scene bounds

  /// The view matrix (world → camera).
  Mat4f view() const;
  /// The projection matrix for an image of this aspect (width / height); automatic clip
  /// planes (0) are taken from `bounds`.
  Mat4f projection(float aspect, const Bounds& bounds) const;
};

/// The named view directions.
enum class CameraPreset { Iso, Front, Side, Top };

/// Parses "iso", "front", "side" or "top"; nullopt otherwise.
std::optional<CameraPreset> parseCameraPreset(const std::string& text);

/// A perspective camera looking along the preset's direction, aimed at the middle of the
/// points' extent across the view and at the smallest distance that keeps every point inside
/// the image with a margin (fraction of the half-width left free on the tightest side).
Camera fitCamera(CameraPreset preset, const std::vector<Vec3f>& points, float aspect, float margin = 0.08f,
                 float fovy_deg = 28);

/// fitCamera on the 8 corners of `bounds`.
Camera fitCamera(CameraPreset preset, const Bounds& bounds, float aspect, float margin = 0.08f, float fovy_deg = 28);

/// A camera at `eye` looking at `target`; `up` defaults to +z (+y when looking along z).
Camera lookAtCamera(Vec3f eye, Vec3f target, std::optional<Vec3f> up = std::nullopt);

}  // namespace rs::render
