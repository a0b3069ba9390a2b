// Scene description helpers: bounds of meshes and scenes (see scene.hpp).
#include "render/scene.hpp"

#include <algorithm>

namespace rs::render {

namespace {


}  // namespace

void Bounds::corners(Vec3f out[8]) const {
  for (int i = 0; i < 8; ++i) out[i] = {(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
}

void Bounds::add(Vec3f p) {
  min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
  max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
}

void Bounds::add(const Bounds& b) {
  if (b.empty()) return;
  add(b.min);
  add(b.max);
}

Bounds meshBounds(const Mesh& mesh) {
  Bounds b;
  for (const Vec3f& p : mesh.positions) b.add(p);
  return b;
}

Bounds sceneBounds(const Scene& scene) {
  Bounds out;
  for (const Body& body : scene.bodies) {
    if (!body.mesh) continue;
    const Bounds local = meshBounds(*body.mesh);
    if (local.empty()) continue;
    Vec3f c[8];
    local.corners(c);
    for (const Vec3f& p : c) out.add(transformPoint(body.transform, p));
  }
  for (const Triad& t : scene.triads) {
    out.add(transformPoint(t.pose, {0, 0, 0}));
    for (Vec3f axis : {Vec3f{1, 0, 0}, Vec3f{0, 1, 0}, Vec3f{0, 0, 1}})
      out.add(transformPoint(t.pose, axis * t.length));
  }
  return out;
}

std::vector<Vec3f> scenePoints(const Scene& scene) {
  std::vector<Vec3f> out;
  for (const Body& body : scene.bodies)
    if (body.mesh)
      for (const Vec3f& p : body.mesh->positions) out.push_back(transformPoint(body.transform, p));
  for (const Triad& t : scene.triads) {
    out.push_back(transformPoint(t.pose, {0, 0, 0}));
    for (Vec3f axis : {Vec3f{1, 0, 0}, Vec3f{0, 1, 0}, Vec3f{0, 0, 1}}) out.push_back(transformPoint(t.pose, axis * t.length));
  }
  return out;
}

}  // namespace rs::render
