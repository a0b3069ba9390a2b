// Ray picking (see pick.hpp).
#include "render/pick.hpp"

#include <cmath>
#include <limits>

namespace rs::render {

namespace {

/// Distance along the ray o + t d to triangle (a, b, c), or a negative number when missed
/// (Möller–Trumbore: solve o + t d = a + u (b − a) + v (c − a), u, v ≥ 0, u + v ≤ 1).
float hitTriangle(Vec3f o, Vec3f d, Vec3f a, Vec3f b, Vec3f c) {
  const Vec3f e1 = b - a, e2 = c - a;
  const Vec3f p = cross(d, e2);
  const float det = dot(e1, p);
  if (std::fabs(det) < 1e-12f) return -1;
  const float inv = 1.0f / det;
  const Vec3f s = o - a;
  const float u = dot(s, p) * inv;
  if (u < 0 || u > 1) return -1;
  const Vec3f q = cross(s, e1);
  const float v = dot(d, q) * inv;
  if (v < 0 || u + v > 1) return -1;
  return dot(e2, q) * inv;
}

}  // namespace

int pickBody(const Scene& scene, const Camera& camera, int width, int height, float x, float y) {
  if (width <= 0 || height <= 0) return -1;
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  // Normalised device coordinates of the pixel, y up.
  const float nx = 2.0f * x / static_cast<float>(width) - 1.0f;
  const float ny = 1.0f - 2.0f * y / static_cast<float>(height);
  const Vec3f forward = normalize(camera.target - camera.eye);
  const Vec3f right = normalize(cross(forward, camera.up));
  const Vec3f up = cross(right, forward);
  Vec3f origin = camera.eye, dir;
  if (camera.orthographic) {
    const float half_h = 0.5f * camera.ortho_height;
    origin = camera.eye + right * (nx * half_h * aspect) + up * (ny * half_h);
    dir = forward;
  } else {
    const float t = std::tan(0.5f * camera.fovy_deg * 3.14159265358979f / 180.0f);
    dir = normalize(forward + right * (nx * t * aspect) + up * (ny * t));
  }
  int best = -1;
  float best_t = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
    const Body& body = scene.bodies[i];
    if (!body.mesh) continue;
    // The ray in the mesh's own coordinates (the transform may scale: t stays comparable
    // because the direction is mapped, not renormalised).
    const Mat4f inv = inverse(body.transform);
    const Vec3f o = transformPoint(inv, origin), d = transformDirection(inv, dir);
    const Mesh& mesh = *body.mesh;
    for (std::size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
      const float t = hitTriangle(o, d, mesh.positions[mesh.indices[k]], mesh.positions[mesh.indices[k + 1]],
                                  mesh.positions[mesh.indices[k + 2]]);
      if (t > 0 && t < best_t) {
        best_t = t;
        best = static_cast<int>(i);
      }
    }
  }
  return best;
}

}  // namespace rs::render
