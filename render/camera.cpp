// Cameras: view and projection matrices, presets and fitting to bounds (see camera.hpp).
#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rs::render {

namespace {

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;

/// Direction from the target towards the eye, and the up vector, of a preset.
void presetDirection(CameraPreset preset, Vec3f& to_eye, Vec3f& up) {
  up = {0, 0, 1};
  switch (preset) {
    case CameraPreset::Iso: to_eye = normalize(Vec3f{1, -1, 1}); break;
    case CameraPreset::Front: to_eye = {0, -1, 0}; break;
    case CameraPreset::Side: to_eye = {1, 0, 0}; break;
    case CameraPreset::Top:
      to_eye = {0, 0, 1};
      up = {0, 1, 0};
      break;
  }
}

}  // namespace

Mat4f Camera::view() const { return lookAt(eye, target, up); }

Mat4f Camera::projection(float aspect, const Bounds& bounds) const {
  float n = near_plane, f = far_plane;
  if (n <= 0 || f <= 0) {
    // Depths of the bounds' corners along the viewing direction decide the clip planes;
    // a camera inside the bounds gets a near plane a small fraction of the far one.
    const Mat4f v = view();
    float dmin = 1e30f, dmax = 0;
    if (!bounds.empty()) {
      Vec3f c[8];
      bounds.corners(c);
      for (const Vec3f& p : c) {
        const float depth = -transformPoint(v, p).z;
        dmin = std::min(dmin, depth);
        dmax = std::max(dmax, depth);
      }
    }
    if (dmax <= 0) dmax = std::max(1.0f, length(eye - target) * 2);
    const float auto_far = dmax * 1.05f + 1e-3f;
    const float auto_near = std::max(dmin * 0.9f, auto_far * 1e-3f);
    if (n <= 0) n = auto_near;
    if (f <= 0) f = auto_far;
  }
  if (orthographic) {
    const float h = ortho_height / 2, w = h * aspect;
    return render::orthographic(-w, w, -h, h, n, f);
  }
  return perspective(fovy_deg * kDegToRad, aspect, n, f);
}

std::optional<CameraPreset> parseCameraPreset(const std::string& text) {
  if (text == "iso") return CameraPreset::Iso;
  if (text == "front") return CameraPreset::Front;
  if (text == "side") return CameraPreset::Side;
  if (text == "top") return CameraPreset::Top;
  return std::nullopt;
}

Camera fitCamera(CameraPreset preset, const std::vector<Vec3f>& points, float aspect, float margin, float fovy_deg) {
  Camera cam;
  cam.fovy_deg = fovy_deg;
  Vec3f to_eye, up;
  presetDirection(preset, to_eye, up);
  cam.up = up;
  if (points.empty()) return fitCamera(preset, Bounds{{-1, -1, -1}, {1, 1, 1}}, aspect, margin, fovy_deg);
  // Camera axes: right s, up u, and to_eye (the camera looks along −to_eye).
  const Vec3f s = normalize(cross(to_eye * -1.0f, up));
  const Vec3f u = cross(s, to_eye * -1.0f);
  const float ty = std::tan(fovy_deg * kDegToRad / 2) * (1 - margin);
  const float tx = ty * aspect;
  // Aim at the middle of the extent across the view (an orthographic estimate of the
  // projected centre), at the mean depth.
  float xmin = 1e30f, xmax = -1e30f, ymin = 1e30f, ymax = -1e30f, zmin = 1e30f, zmax = -1e30f;
  for (const Vec3f& p : points) {
    xmin = std::min(xmin, dot(p, s)), xmax = std::max(xmax, dot(p, s));
    ymin = std::min(ymin, dot(p, u)), ymax = std::max(ymax, dot(p, u));
    zmin = std::min(zmin, dot(p, to_eye)), zmax = std::max(zmax, dot(p, to_eye));
  }
  Vec3f c = s * (0.5f * (xmin + xmax)) + u * (0.5f * (ymin + ymax)) + to_eye * (0.5f * (zmin + zmax));
  // A point at (x, y) across and z towards the eye is seen at depth d − z from an eye at
  // distance d; it is inside when |x| ≤ (d − z)·tx and |y| ≤ (d − z)·ty.
  auto distance = [&](Vec3f centre) {
    float d = 1e-3f;
    for (const Vec3f& p : points) {
      const Vec3f r = p - centre;
      const float x = dot(r, s), y = dot(r, u), z = dot(r, to_eye);
      d = std::max({d, z + std::fabs(x) / tx, z + std::fabs(y) / ty});
    }
    return d;
  };
  float d = distance(c);
  // Perspective makes near points look larger, so the projected extent is off-centre: move
  // the target by the projected window's midpoint (times the distance) and fit again.
  for (int iteration = 0; iteration < 4; ++iteration) {
    float pxmin = 1e30f, pxmax = -1e30f, pymin = 1e30f, pymax = -1e30f;
    for (const Vec3f& p : points) {
      const Vec3f r = p - c;
      const float depth = std::max(d - dot(r, to_eye), 1e-6f);
      pxmin = std::min(pxmin, dot(r, s) / depth), pxmax = std::max(pxmax, dot(r, s) / depth);
      pymin = std::min(pymin, dot(r, u) / depth), pymax = std::max(pymax, dot(r, u) / depth);
    }
    c = c + s * (d * 0.5f * (pxmin + pxmax)) + u * (d * 0.5f * (pymin + pymax));
    d = distance(c);
  }
  cam.target = c;
  cam.eye = c + to_eye * d;
  return cam;
}

Camera fitCamera(CameraPreset preset, const Bounds& bounds, float aspect, float margin, float fovy_deg) {
  const Bounds b = bounds.empty() ? Bounds{{-1, -1, -1}, {1, 1, 1}} : bounds;
  std::vector<Vec3f> c(8);
  b.corners(c.data());
  return fitCamera(preset, c, aspect, margin, fovy_deg);
}

Camera lookAtCamera(Vec3f eye, Vec3f target, std::optional<Vec3f> up) {
  Camera cam;
  cam.eye = eye;
  cam.target = target;
  if (up) {
    cam.up = *up;
  } else {
    // +z up unless the view is (nearly) vertical, where +y takes its place.
    const Vec3f f = normalize(target - eye);
    cam.up = std::fabs(f.z) > 0.999f ? Vec3f{0, 1, 0} : Vec3f{0, 0, 1};
  }
  return cam;
}

}  // namespace rs::render
