// The renderer's math, cameras and procedural meshes, checked against facts that do not
// depend on the code under test: M·M⁻¹ = 1; a fitted camera sees every point inside the
// image; closed meshes have outward normals and the volume of the solid they bound
// (divergence theorem: V = Σ (a · (b × c)) / 6 over the triangles); a gear has as many teeth
// as asked, its tips on the addendum circle and its roots on the dedendum circle.
#include "render/camera.hpp"
#include "render/math.hpp"
#include "render/procedural.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace rs::render;

constexpr float kPi = std::numbers::pi_v<float>;

Mat4f sampleMatrix() {
  Mat4f m;
  const float v[16] = {2, 0.5f, -1, 0, 0.3f, 1.5f, 0.2f, 0, -0.7f, 0.1f, 3, 0, 1, -2, 0.5f, 1};
  for (int i = 0; i < 16; ++i) m.m[i] = v[i];
  return m;
}

TEST(Math, InverseTimesMatrixIsIdentity) {
  const Mat4f m = sampleMatrix() * perspective(0.8f, 1.3f, 0.1f, 10) * lookAt({1, 2, 3}, {0, 0, 0}, {0, 0, 1});
  const Mat4f p = m * inverse(m);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(p(r, c), r == c ? 1.0f : 0.0f, 2e-4f) << r << "," << c;
}

TEST(Math, LookAtPutsTheTargetOnTheNegativeZAxis) {
  const Vec3f eye{3, -2, 1.5f}, target{0.2f, 0.1f, 0.4f};
  const Vec3f t = transformPoint(lookAt(eye, target, {0, 0, 1}), target);
  EXPECT_NEAR(t.x, 0, 1e-5f);
  EXPECT_NEAR(t.y, 0, 1e-5f);
  EXPECT_NEAR(t.z, -length(eye - target), 1e-5f);
}

TEST(Math, PerspectiveMapsNearAndFarToTheDepthRangeEnds) {
  const Mat4f p = perspective(1.0f, 1.5f, 0.5f, 20);
  auto ndcZ = [&](float z) { return (p(2, 2) * z + p(2, 3)) / (p(3, 2) * z + p(3, 3)); };
  EXPECT_NEAR(ndcZ(-0.5f), -1, 1e-5f);
  EXPECT_NEAR(ndcZ(-20), 1, 1e-5f);
}

TEST(Math, AlignZIsARightHandedRotation) {
  for (Vec3f axis : {Vec3f{0, 0, 1}, Vec3f{1, 0, 0}, Vec3f{0.3f, -0.4f, 0.8f}, Vec3f{-1, 0, 0}}) {
    const Mat4f m = Mat4f::alignZ({1, 2, 3}, axis);
    const Vec3f x = transformDirection(m, {1, 0, 0}), y = transformDirection(m, {0, 1, 0}), z = transformDirection(m, {0, 0, 1});
    const Vec3f n = normalize(axis);
    EXPECT_NEAR(dot(z, n), 1, 1e-5f);
    EXPECT_NEAR(dot(x, y), 0, 1e-5f);
    const Vec3f xy = cross(x, y);
    EXPECT_NEAR(dot(xy, z), 1, 1e-5f);
  }
}

TEST(Camera, FittedPresetsSeeEveryPointWithinTheMargin) {
  const std::vector<Vec3f> pts = {{-0.1f, -0.2f, 0}, {0.5f, -0.15f, 1.1f}, {0.45f, 0.1f, 0.7f}, {0, 0, 0.67f},
                                  {0.2f, 0.3f, 0.2f}};
  for (CameraPreset preset : {CameraPreset::Iso, CameraPreset::Front, CameraPreset::Side, CameraPreset::Top}) {
    const float aspect = 4.0f / 3;
    const Camera cam = fitCamera(preset, pts, aspect, 0.1f);
    Bounds b;
    for (const Vec3f& p : pts) b.add(p);
    const Mat4f vp = cam.projection(aspect, b) * cam.view();
    float extent = 0;
    for (const Vec3f& p : pts) {
      const float w = vp(3, 0) * p.x + vp(3, 1) * p.y + vp(3, 2) * p.z + vp(3, 3);
      const Vec3f ndc = transformPoint(vp, p) * (1 / w);
      EXPECT_LE(std::fabs(ndc.x), 0.9f + 1e-4f);
      EXPECT_LE(std::fabs(ndc.y), 0.9f + 1e-4f);
      EXPECT_GT(ndc.z, -1);
      EXPECT_LT(ndc.z, 1);
      extent = std::max({extent, std::fabs(ndc.x), std::fabs(ndc.y)});
    }
    EXPECT_NEAR(extent, 0.9f, 1e-3f) << "the fit is tight on its tightest side";
  }
}

TEST(Camera, PresetDirections) {
  const Bounds b{{-1, -1, -1}, {1, 1, 1}};
  auto dir = [&](CameraPreset p) { return normalize(fitCamera(p, b, 1).eye - fitCamera(p, b, 1).target); };
  EXPECT_NEAR(dir(CameraPreset::Front).y, -1, 1e-5f);
  EXPECT_NEAR(dir(CameraPreset::Side).x, 1, 1e-5f);
  EXPECT_NEAR(dir(CameraPreset::Top).z, 1, 1e-5f);
  const Vec3f iso = dir(CameraPreset::Iso);
  EXPECT_NEAR(iso.x, 1 / std::sqrt(3.0f), 1e-5f);
  EXPECT_NEAR(iso.y, -1 / std::sqrt(3.0f), 1e-5f);
  EXPECT_NEAR(iso.z, 1 / std::sqrt(3.0f), 1e-5f);
  EXPECT_FALSE(parseCameraPreset("diagonal"));
}

/// Volume enclosed by a closed, outward-wound mesh (divergence theorem).
double volume(const Mesh& m) {
  double v = 0;
  for (size_t t = 0; t < m.triangles(); ++t) {
    const Vec3f a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
    v += dot(a, cross(b, c)) / 6.0;
  }
  return v;
}

/// Every triangle's winding agrees with its vertex normals (dot of the face normal > 0).
int misalignedTriangles(const Mesh& m) {
  int bad = 0;
  for (size_t t = 0; t < m.triangles(); ++t) {
    const std::uint32_t i = m.indices[3 * t], j = m.indices[3 * t + 1], k = m.indices[3 * t + 2];
    const Vec3f e1 = m.positions[j] - m.positions[i], e2 = m.positions[k] - m.positions[i];
    const Vec3f n = cross(e1, e2);
    if (length(n) <= 1e-5f * length(e1) * length(e2)) continue;  // degenerate triangles carry no winding
    const Vec3f avg = m.normals[i] + m.normals[j] + m.normals[k];
    bad += dot(n, avg) <= 0;
  }
  return bad;
}

TEST(Procedural, BoxVolumeAndNormals) {
  const Mesh m = boxMesh({0.2f, 0.3f, 0.5f});
  EXPECT_NEAR(volume(m), 0.2 * 0.3 * 0.5, 1e-7);
  EXPECT_EQ(misalignedTriangles(m), 0);
}

TEST(Procedural, CylinderCapsuleSphereVolumes) {
  // Inscribed polygons: V_polygon/V_circle = (n/(2π)) sin(2π/n).
  const int n = 64;
  const double k = n / (2 * std::numbers::pi) * std::sin(2 * std::numbers::pi / n);
  const Mesh cyl = cylinderMesh(0.1f, 0.4f, n);
  EXPECT_NEAR(volume(cyl), k * std::numbers::pi * 0.01 * 0.4, 1e-6);
  EXPECT_EQ(misalignedTriangles(cyl), 0);
  const Mesh sph = sphereMesh(0.2f, n, 32);
  EXPECT_NEAR(volume(sph), 4.0 / 3 * std::numbers::pi * 0.008, 0.01 * 0.0335);
  EXPECT_EQ(misalignedTriangles(sph), 0);
  const Mesh cap = capsuleMesh(0.05f, 0.3f, n, 16);
  EXPECT_NEAR(volume(cap), std::numbers::pi * 0.0025 * 0.3 + 4.0 / 3 * std::numbers::pi * 1.25e-4, 0.01 * 0.0029);
  EXPECT_EQ(misalignedTriangles(cap), 0);
  const Mesh arrow = arrowMesh();
  EXPECT_GT(volume(arrow), 0);
  EXPECT_EQ(misalignedTriangles(arrow), 0);
}

TEST(Procedural, GearHasItsTeethOnTheAddendumAndDedendumCircles) {
  for (int z : {6, 12, 24, 57}) {
    const float m = 0.002f, w = 0.01f;
    const Mesh g = gearMesh(z, m, w);
    EXPECT_EQ(misalignedTriangles(g), 0) << z;
    // Radii of the top-face outline: none past the tip circle m(z + 2)/2, none inside the
    // root circle m(z − 2.5)/2 except the bore at half of it.
    const float ra = m * (z + 2) / 2, rf = m * (z - 2.5f) / 2;
    float rmax = 0;
    for (const Vec3f& p : g.positions) rmax = std::max(rmax, std::hypot(p.x, p.y));
    EXPECT_NEAR(rmax, ra, 1e-6f) << z;
    // Teeth: count the angular runs of vertices on the tip circle.
    std::vector<float> tips;
    for (const Vec3f& p : g.positions)
      if (p.z > 0 && std::fabs(std::hypot(p.x, p.y) - ra) < 1e-6f) tips.push_back(std::atan2(p.y, p.x));
    std::sort(tips.begin(), tips.end());
    int runs = tips.empty() ? 0 : 1;
    for (size_t i = 1; i < tips.size(); ++i) runs += tips[i] - tips[i - 1] > kPi / z;
    if (runs > 1 && tips.back() - tips.front() > 2 * kPi - kPi / z) --runs;  // a run split at ±π
    EXPECT_EQ(runs, z);
    // The solid lies between the bore and the tip cylinder, and outside the root one.
    const double v = volume(g);
    EXPECT_GT(v, std::numbers::pi * (rf * rf - rf * rf / 4) * w) << z;
    EXPECT_LT(v, std::numbers::pi * (ra * ra - rf * rf / 4) * w) << z;
  }
  EXPECT_THROW(gearMesh(4, 0.001f, 0.01f), std::invalid_argument);
  EXPECT_THROW(gearMesh(20, -1, 0.01f), std::invalid_argument);
}

TEST(Procedural, RingGearHasItsTeethInsideOnTheTipCircleRpMinusM) {
  for (int z : {36, 72, 180}) {
    const float m = 0.003f, w = 0.02f;
    const Mesh g = gearMesh(z, m, w, true);
    EXPECT_EQ(misalignedTriangles(g), 0) << z;
    // Tip circle m(z − 2)/2 inside, root circle m(z + 2.5)/2, the rim 2 m beyond the root.
    const float r_tip = m * (z - 2) / 2, rf = m * (z + 2.5f) / 2, rim = rf + 2 * m;
    float rmin = 1e9f, rmax = 0;
    for (const Vec3f& p : g.positions) {
      rmin = std::min(rmin, std::hypot(p.x, p.y));
      rmax = std::max(rmax, std::hypot(p.x, p.y));
    }
    EXPECT_NEAR(rmin, r_tip, 1e-6f) << z;
    EXPECT_NEAR(rmax, rim, 2e-6f) << z;
    std::vector<float> tips;
    for (const Vec3f& p : g.positions)
      if (p.z > 0 && std::fabs(std::hypot(p.x, p.y) - r_tip) < 1e-6f) tips.push_back(std::atan2(p.y, p.x));
    std::sort(tips.begin(), tips.end());
    int runs = tips.empty() ? 0 : 1;
    for (size_t i = 1; i < tips.size(); ++i) runs += tips[i] - tips[i - 1] > kPi / z;
    if (runs > 1 && tips.back() - tips.front() > 2 * kPi - kPi / z) --runs;  // a run split at ±π
    EXPECT_EQ(runs, z);
    // The solid: the rim annulus outside the root circle, plus teeth reaching to the tip.
    const double v = volume(g);
    EXPECT_GT(v, std::numbers::pi * (rim * rim - rf * rf) * w) << z;
    EXPECT_LT(v, std::numbers::pi * (rim * rim - r_tip * r_tip) * w) << z;
  }
}

TEST(Procedural, AppendMeshMovesPointsAndKeepsNormalsUnit) {
  Mesh m;
  appendMesh(m, boxMesh({1, 1, 1}), Mat4f::translation({1, 0, 0}) * Mat4f::scaling({2, 1, 1}));
  Bounds b;
  for (const Vec3f& p : m.positions) b.add(p);
  EXPECT_NEAR(b.min.x, 0, 1e-6f);
  EXPECT_NEAR(b.max.x, 2, 1e-6f);
  for (const Vec3f& n : m.normals) EXPECT_NEAR(length(n), 1, 1e-5f);
  EXPECT_NEAR(volume(m), 2, 1e-5);
}

}  // namespace
