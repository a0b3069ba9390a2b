// Procedural meshes (see procedural.hpp).
//
// Round shapes are lathes: a profile polyline (r, z) with normals (n_r, n_z), revolved
// counter-clockwise about +z. A profile that runs "up and around" (bottom cap centre → rim,
// side bottom → top, top cap rim → centre) gives outward normals and counter-clockwise
// triangles.
#include "render/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace rs::render {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

/// A profile point of a lathe: radius and height, with the normal in the (r, z) plane.
struct ProfilePoint {
  float r, z, nr, nz;
};

/// Revolves a profile polyline about +z into `mesh`.
void lathe(Mesh& mesh, const std::vector<ProfilePoint>& profile, int segments) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  const int ring = segments + 1;  // the seam is duplicated so every ring is a closed strip
  for (const ProfilePoint& p : profile)
    for (int j = 0; j <= segments; ++j) {
      const float phi = 2 * kPi * static_cast<float>(j % segments) / static_cast<float>(segments);
      const float c = std::cos(phi), s = std::sin(phi);
      mesh.positions.push_back({p.r * c, p.r * s, p.z});
      mesh.normals.push_back(normalize(Vec3f{p.nr * c, p.nr * s, p.nz}));
    }
  for (std::size_t i = 0; i + 1 < profile.size(); ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = base + static_cast<std::uint32_t>(i * ring + j);
      const std::uint32_t b = a + 1, c = a + ring + 1, d = a + ring;
      // Skip the triangle that collapses onto a pole (radius 0 on both of its ring points).
      if (profile[i].r > 0) mesh.indices.insert(mesh.indices.end(), {a, b, c});
      if (profile[i + 1].r > 0) mesh.indices.insert(mesh.indices.end(), {a, c, d});
    }
}

/// Adds a planar quad a, b, c, d (counter-clockwise seen from where `n` points).
void quad(Mesh& mesh, Vec3f a, Vec3f b, Vec3f c, Vec3f d, Vec3f n) {
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {a, b, c, d});
  mesh.normals.insert(mesh.normals.end(), {n, n, n, n});
  mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

/// The involute function inv(α) = tan α − α: the polar angle of the involute point whose
/// pressure angle is α.
float involute(float alpha) { return std::tan(alpha) - alpha; }

}  // namespace

Mesh boxMesh(Vec3f size) {
  const float x = size.x / 2, y = size.y / 2, z = size.z / 2;
  Mesh m;
  quad(m, {x, -y, -z}, {x, y, -z}, {x, y, z}, {x, -y, z}, {1, 0, 0});
  quad(m, {-x, y, -z}, {-x, -y, -z}, {-x, -y, z}, {-x, y, z}, {-1, 0, 0});
  quad(m, {x, y, -z}, {-x, y, -z}, {-x, y, z}, {x, y, z}, {0, 1, 0});
  quad(m, {-x, -y, -z}, {x, -y, -z}, {x, -y, z}, {-x, -y, z}, {0, -1, 0});
  quad(m, {-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z}, {0, 0, 1});
  quad(m, {-x, y, -z}, {x, y, -z}, {x, -y, -z}, {-x, -y, -z}, {0, 0, -1});
  m.solid = true;  // closed and wound outward by construction
  return m;
}

Mesh cylinderMesh(float radius, float height, int segments) {
  Mesh m;
  lathe(m, {{0, 0, 0, -1}, {radius, 0, 0, -1}}, segments);
  lathe(m, {{radius, 0, 1, 0}, {radius, height, 1, 0}}, segments);
  lathe(m, {{radius, height, 0, 1}, {0, height, 0, 1}}, segments);
  m.solid = true;  // closed and wound outward by construction
  return m;
}

Mesh capsuleMesh(float radius, float height, int segments, int rings) {
  // Bottom hemisphere (θ from the south pole to the equator), the side, the top hemisphere.
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= rings; ++i) {
    const float t = kPi / 2 * static_cast<float>(i) / static_cast<float>(rings);
    profile.push_back({radius * std::sin(t), -radius * std::cos(t), std::sin(t), -std::cos(t)});
  }
  for (int i = 0; i <= rings; ++i) {
    const float t = kPi / 2 * static_cast<float>(i) / static_cast<float>(rings);
    // The top pole at exactly radius 0 (cos(π/2) is −4.4e-8 in floats), so that it closes.
    const float r = i == rings ? 0.0f : radius * std::cos(t);
    profile.push_back({r, height + radius * std::sin(t), std::cos(t), std::sin(t)});
  }
  Mesh m;
  lathe(m, profile, segments);
  m.solid = true;  // closed and wound outward by construction
  return m;
}

Mesh sphereMesh(float radius, int segments, int rings) {
  std::vector<ProfilePoint> profile;
  for (int i = 0; i <= rings; ++i) {
    const float t = kPi * static_cast<float>(i) / static_cast<float>(rings);
    // The top pole at exactly radius 0 (sin(π) is −8.7e-8 in floats), so that it closes.
    const float r = i == rings ? 0.0f : radius * std::sin(t);
    profile.push_back({r, -radius * std::cos(t), std::sin(t), -std::cos(t)});
  }
  Mesh m;
  lathe(m, profile, segments);
  m.solid = true;  // closed and wound outward by construction
  return m;
}

Mesh arrowMesh(float shaft_radius, float head_radius, float head_length, int segments) {
  const float shaft_end = 1 - head_length;
  // The cone's side normal is perpendicular to its slant: (n_r, n_z) ∝ (head_length, head_radius).
  const float k = 1 / std::sqrt(head_length * head_length + head_radius * head_radius);
  Mesh m;
  lathe(m, {{0, 0, 0, -1}, {shaft_radius, 0, 0, -1}}, segments);
  lathe(m, {{shaft_radius, 0, 1, 0}, {shaft_radius, shaft_end, 1, 0}}, segments);
  lathe(m, {{shaft_radius, shaft_end, 0, -1}, {head_radius, shaft_end, 0, -1}}, segments);
  lathe(m, {{head_radius, shaft_end, head_length * k, head_radius * k}, {0, 1, head_length * k, head_radius * k}},
        segments);
  m.solid = true;  // closed and wound outward by construction
  return m;
}

Mesh gearMesh(int teeth, float module, float face_width, bool internal) {
  if (teeth < 6) throw std::invalid_argument("gearMesh: a gear needs at least 6 teeth, got " + std::to_string(teeth));
  if (!(module > 0) || !(face_width > 0))
    throw std::invalid_argument("gearMesh: module and face width must be positive");
  const float z = static_cast<float>(teeth);
  const float alpha = 20.0f * kPi / 180.0f;      // pressure angle
  const float rp = module * z / 2;                // pitch radius
  const float rb = rp * std::cos(alpha);          // base radius
  // Tip and root: outside the pitch circle for an external gear, inside for a ring's tip.
  const float ra = internal ? rp - module : rp + module;
  const float rf = internal ? rp + 1.25f * module : rp - 1.25f * module;
  // The plain circle the tooth outline is joined to: the bore, or the ring's outer rim.
  const float rim = internal ? rf + 2 * module : rf / 2;
  // Half the tooth's angular thickness at radius ρ, the tooth centred on angle 0: the
  // circular thickness at the pitch circle is π m / 2, i.e. a half angle of π / (2z), and the
  // flank is the involute, whose polar angle grows by inv(α_ρ) − inv(α) from the pitch
  // circle to radius ρ (α_ρ = acos(rb / ρ)). Below the base circle the flank is radial.
  // A ring's tooth is the space of the external gear of equal z: π / z minus that.
  auto half_thickness = [&](float rho) {
    const float r = std::max(rho, rb);
    const float external = kPi / (2 * z) + involute(alpha) - involute(std::acos(std::min(1.0f, rb / r)));
    return internal ? kPi / z - external : external;
  };
  // Radii sampled along a flank, from the root to the tip; the tip is cut where the two
  // flanks would meet (a pointed tooth on very small gears).
  // Samples per flank, root and tip arc: fewer on gears with many (small) teeth, where more
  // would not show at any sensible zoom and only cost triangles (a 180-tooth ring of the HR120
  // is drawn with a sixth of the triangles of 8 flank samples: straight flanks, above 90 teeth).
  const int flank_samples = teeth <= 24 ? 8 : teeth <= 60 ? 4 : teeth <= 90 ? 2 : 1;
  const int root_samples = teeth <= 24 ? 4 : teeth <= 90 ? 2 : 1, tip_samples = teeth <= 24 ? 3 : teeth <= 90 ? 2 : 1;
  std::vector<float> radii;
  if (!internal && rf < rb) radii.push_back(rf);
  const float r0 = internal ? rf : std::max(rf, rb);
  for (int i = 0; i <= flank_samples; ++i) {
    const float r = r0 + (ra - r0) * static_cast<float>(i) / static_cast<float>(flank_samples);
    if (half_thickness(r) <= 0.002f) break;
    radii.push_back(r);
  }
  const float r_tip = radii.back();

  // The outline as polar points (angle increasing, counter-clockwise): for each tooth the
  // root arc leading to it, its right flank towards the tip, its tip arc, its left flank back.
  struct Polar {
    float angle, radius;
  };
  std::vector<Polar> outline;
  const float pitch_angle = 2 * kPi / z;
  for (int k = 0; k < teeth; ++k) {
    const float c = pitch_angle * static_cast<float>(k);
    // Root arc from the previous tooth's left flank foot to this tooth's right flank foot.
    const float from = c - pitch_angle + half_thickness(rf), to = c - half_thickness(rf);
    for (int i = 1; i < root_samples; ++i)
      outline.push_back({from + (to - from) * static_cast<float>(i) / static_cast<float>(root_samples), rf});
    for (float r : radii) outline.push_back({c - half_thickness(r), r});
    for (int i = 1; i < tip_samples; ++i) {
      const float h = half_thickness(r_tip);
      outline.push_back({c - h + 2 * h * static_cast<float>(i) / static_cast<float>(tip_samples), r_tip});
    }
    for (auto it = radii.rbegin(); it != radii.rend(); ++it) outline.push_back({c + half_thickness(*it), *it});
  }

  Mesh m;
  const float h = face_width / 2;
  const std::size_t n = outline.size();
  auto xy = [](float angle, float radius, float zz) {
    return Vec3f{radius * std::cos(angle), radius * std::sin(angle), zz};
  };
  // The plain circle (bore or rim) sampled at its own angles, half a step past the outline's
  // first point; the faces and the plain wall share these points, so the gear is closed.
  const int circle_segments = std::max(24, teeth);
  const float theta0 = outline.front().angle;
  auto circle_angle = [&](int j) {  // unwrapped: j = −1 … circle_segments − 1
    return theta0 + 2 * kPi * (static_cast<float>(j) + 0.5f) / static_cast<float>(circle_segments);
  };
  // Faces: the ring between the outline and the circle, zipped by angle (both are angularly
  // monotonic and star-shaped about the axis): each triangle advances along the outline or
  // along the circle, so every point of either is a vertex of the triangles beside it (no
  // T-junction, no open pixel) and a face has n + circle_segments triangles.
  for (float side : {1.0f, -1.0f}) {
    const auto outer = static_cast<std::uint32_t>(m.positions.size());
    for (const Polar& p : outline) {
      m.positions.push_back(xy(p.angle, p.radius, side * h));
      m.normals.push_back({0, 0, side});
    }
    const auto circle = static_cast<std::uint32_t>(m.positions.size());
    for (int j = 0; j < circle_segments; ++j) {
      m.positions.push_back(xy(circle_angle(j), rim, side * h));
      m.normals.push_back({0, 0, side});
    }
    // Counter-clockwise seen from where the face looks: outline, next, circle for the top of
    // an external gear (the circle inside), the other way round for its bottom or a ring.
    const bool ccw = (side > 0) != internal;
    auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (ccw)
        m.indices.insert(m.indices.end(), {a, b, c});
      else
        m.indices.insert(m.indices.end(), {a, c, b});
    };
    auto circle_point = [&](int j) { return circle + static_cast<std::uint32_t>((j + circle_segments) % circle_segments); };
    // Signed area ×2 of (p, q, r) in the xy plane, positive counter-clockwise; the zipper's
    // triangles (before the winding above) turn counter-clockwise for an external gear, clockwise
    // for a ring (its circle is outside).
    const float turn = internal ? -1.0f : 1.0f;
    auto outline_xy = [&](std::size_t i) { return xy(outline[i % n].angle, outline[i % n].radius, 0); };
    auto circle_xy = [&](int j) { return xy(circle_angle((j + circle_segments) % circle_segments), rim, 0); };
    auto area2 = [](Vec3f p, Vec3f q, Vec3f r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
    std::size_t i = 0;
    int j = -1;  // the circle point just before the outline's first
    while (i < n || j < circle_segments - 1) {
      const float next_outline = i < n ? (i + 1 < n ? outline[i + 1].angle : theta0 + 2 * kPi) : 1e30f;
      const float next_circle = j < circle_segments - 1 ? circle_angle(j + 1) : 1e30f;
      // Advance along whichever comes first by angle, unless its triangle would turn the wrong
      // way (a flank steeper than the circle point it would reach: the material is on the other
      // side of it), when the other step is taken: every triangle then lies in the face.
      const bool outline_ok = i < n && turn * area2(outline_xy(i), outline_xy(i + 1), circle_xy(j)) > 0;
      const bool circle_ok = j < circle_segments - 1 && turn * area2(outline_xy(i), circle_xy(j + 1), circle_xy(j)) > 0;
      bool along_outline = next_outline <= next_circle;
      if (along_outline && !outline_ok && circle_ok) along_outline = false;
      if (!along_outline && !circle_ok && outline_ok) along_outline = true;
      const std::uint32_t o = outer + static_cast<std::uint32_t>(i % n);
      if (along_outline) {
        triangle(o, outer + static_cast<std::uint32_t>((i + 1) % n), circle_point(j));
        ++i;
      } else {
        triangle(o, circle_point(j + 1), circle_point(j));
        ++j;
      }
    }
  }
  // Toothed wall: one flat quad per outline edge, facing away from the gear's material
  // (outwards for an external gear's counter-clockwise outline, towards the axis for a ring).
  for (std::size_t i = 0; i < n; ++i) {
    const Polar& a = outline[i];
    const Polar& b = outline[(i + 1) % n];
    const Vec3f pa = xy(a.angle, a.radius, 0), pb = xy(b.angle, b.radius, 0);
    const Vec3f d = pb - pa;
    if (length(d) <= 0) continue;
    if (internal)
      quad(m, {pb.x, pb.y, -h}, {pa.x, pa.y, -h}, {pa.x, pa.y, h}, {pb.x, pb.y, h}, normalize(Vec3f{-d.y, d.x, 0}));
    else
      quad(m, {pa.x, pa.y, -h}, {pb.x, pb.y, -h}, {pb.x, pb.y, h}, {pa.x, pa.y, h}, normalize(Vec3f{d.y, -d.x, 0}));
  }
  // Plain wall: the bore facing the axis, or the rim facing out, through the faces' circle points.
  const float facing = internal ? 1.0f : -1.0f;
  const auto base = static_cast<std::uint32_t>(m.positions.size());
  for (int j = 0; j < circle_segments; ++j) {
    const float phi = circle_angle(j);
    const Vec3f normal{facing * std::cos(phi), facing * std::sin(phi), 0};
    m.positions.push_back(xy(phi, rim, -h));
    m.positions.push_back(xy(phi, rim, h));
    m.normals.push_back(normal);
    m.normals.push_back(normal);
  }
  for (int j = 0; j < circle_segments; ++j) {
    const std::uint32_t b0 = base + 2 * j, t0 = b0 + 1;
    const std::uint32_t b1 = base + 2 * ((j + 1) % circle_segments), t1 = b1 + 1;
    if (internal)
      m.indices.insert(m.indices.end(), {b0, b1, t1, b0, t1, t0});
    else
      m.indices.insert(m.indices.end(), {b0, t1, b1, b0, t0, t1});
  }
  m.solid = true;  // closed and wound outward by construction
  return m;
}

void appendMesh(Mesh& mesh, const Mesh& part, const Mat4f& transform) {
  // Normals map by the inverse transpose of the linear part (it keeps them perpendicular to
  // the surface under non-uniform scale).
  const Mat4f normal_map = transpose(inverse(transform));
  const auto base = static_cast<std::uint32_t>(mesh.positions.size());
  for (const Vec3f& p : part.positions) mesh.positions.push_back(transformPoint(transform, p));
  for (const Vec3f& n : part.normals) mesh.normals.push_back(normalize(transformDirection(normal_map, n)));
  for (std::uint32_t i : part.indices) mesh.indices.push_back(base + i);
  // Solids appended stay solids unless the transform mirrors them (it reverses their winding).
  const float det = determinant3(transform);
  mesh.solid = (base == 0 || mesh.solid) && part.solid && det > 0;
}

}  // namespace rs::render
