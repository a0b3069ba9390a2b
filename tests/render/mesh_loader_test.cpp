// Mesh files through assimp, one per format, checked against what the hand-written files
// contain: triangle counts, bounds, and the enclosed volume (divergence theorem), which also
// proves the faces are wound outwards; normals are unit and agree with the winding; errors
// name the file; the cache reads a file once.
#include "render/mesh_loader.hpp"
#include "render/mesh_topology.hpp"
#include "render/procedural.hpp"

#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

using namespace rs::render;

std::string data(const std::string& name) { return std::string(RSTATION_SOURCE_DIR) + "/tests/render/data/" + name; }

double volume(const Mesh& m) {
  double v = 0;
  for (size_t t = 0; t < m.triangles(); ++t) {
    const Vec3f a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
    v += dot(a, cross(b, c)) / 6.0;
  }
  return v;
}

void expectConsistentNormals(const Mesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const Vec3f& n : m.normals) EXPECT_NEAR(length(n), 1, 1e-4f);
  for (size_t t = 0; t < m.triangles(); ++t) {
    const std::uint32_t i = m.indices[3 * t], j = m.indices[3 * t + 1], k = m.indices[3 * t + 2];
    const Vec3f face = cross(m.positions[j] - m.positions[i], m.positions[k] - m.positions[i]);
    EXPECT_GT(dot(face, m.normals[i] + m.normals[j] + m.normals[k]), 0) << "triangle " << t;
  }
}

TEST(MeshLoader, ObjCubeWithoutNormalsGetsFlatFaces) {
  const Mesh m = loadMeshFile(data("cube.obj"));
  EXPECT_EQ(m.triangles(), 12u);
  EXPECT_NEAR(volume(m), 1.0, 1e-6);
  // Faces meet at 90° > the 40° crease: 6 faces × 4 corners, each with its face's normal.
  EXPECT_EQ(m.positions.size(), 24u);
  expectConsistentNormals(m);
  const Bounds b = meshBounds(m);
  EXPECT_NEAR(b.min.x, -0.5f, 1e-6f);
  EXPECT_NEAR(b.max.z, 0.5f, 1e-6f);
}

TEST(MeshLoader, AsciiStlTetrahedron) {
  const Mesh m = loadMeshFile(data("tetra.stl"));
  EXPECT_EQ(m.triangles(), 4u);
  EXPECT_NEAR(volume(m), 1.0 / 6, 1e-6);
  expectConsistentNormals(m);
}

/// Binary STL of triangles (three corners each), with each facet's normal.
std::string binaryStl(const std::vector<std::array<Vec3f, 3>>& triangles) {
  std::string out(80, '\0');
  const auto n = static_cast<std::uint32_t>(triangles.size());
  out.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : triangles) {
    const Vec3f f = normalize(cross(t[1] - t[0], t[2] - t[0]));
    const float v[12] = {f.x, f.y, f.z, t[0].x, t[0].y, t[0].z, t[1].x, t[1].y, t[1].z, t[2].x, t[2].y, t[2].z};
    out.append(reinterpret_cast<const char*>(v), sizeof v);
    out.append(2, '\0');
  }
  return out;
}

TEST(MeshLoader, StlFacetNormalsAreSmoothedOnACylinderAndKeptSharpAtItsRims) {
  // A 24-sided prism of radius 1, z 0…1, as a CAD tessellation writes it: STL carries only the
  // facets' normals, 7.5° either side of the radial direction at each side corner. The side
  // meets itself at 15° (< 40°): each side corner's normal is the area-weighted mean of the
  // triangles around it (one of one quad, two of the other: 2.51° from radial), in the plane
  // z = 0; the rims are 90° creases, so the caps keep ±z.
  const int n = 24;
  const float pi = 3.14159265358979f;
  std::vector<std::array<Vec3f, 3>> tris;
  for (int i = 0; i < n; ++i) {
    const float a0 = 2 * pi * i / n, a1 = 2 * pi * ((i + 1) % n) / n;
    const Vec3f p0{std::cos(a0), std::sin(a0), 0}, p1{std::cos(a1), std::sin(a1), 0};
    const Vec3f q0{p0.x, p0.y, 1}, q1{p1.x, p1.y, 1};
    tris.push_back({p0, p1, q1});
    tris.push_back({p0, q1, q0});
    tris.push_back({Vec3f{0, 0, 1}, q0, q1});  // top cap
    tris.push_back({Vec3f{0, 0, 0}, p1, p0});  // bottom cap
  }
  rs::test::TempDir dir("rs_stl_");
  const Mesh m = loadMeshFile(dir.write("prism.stl", binaryStl(tris)));
  EXPECT_EQ(m.triangles(), tris.size());
  expectConsistentNormals(m);
  int side = 0, cap = 0;
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3f p = m.positions[v], nv = m.normals[v];
    if (std::abs(nv.z) > 0.5f) {
      EXPECT_NEAR(std::abs(nv.z), 1, 1e-5f) << "cap corner " << v;
      ++cap;
    } else {
      const float off_radial = std::acos(std::min(1.0f, dot(nv, normalize(Vec3f{p.x, p.y, 0})))) * 180 / pi;
      // Weights 1 and 2 on unit normals at ∓7.5°: atan(tan 7.5° / 3) = 2.513° (a facet's own: 7.5°).
      EXPECT_NEAR(off_radial, std::atan(std::tan(7.5f * pi / 180) / 3) * 180 / pi, 1e-3f) << "side corner " << v;
      EXPECT_NEAR(nv.z, 0, 1e-6f) << "side corner " << v;
      ++side;
    }
  }
  // Each rim corner on the side and again on its cap (sums of the same normals in another order
  // may differ in the last bit and keep a corner twice).
  EXPECT_GE(side, 2 * n);
  EXPECT_GE(cap, 2 * n + 2);
  // Flat mode keeps each facet's own normal at its corners.
  const Mesh flat = loadMeshFile(dir.path("prism.stl"), NormalMode::Flat);
  for (size_t t = 0; t < flat.triangles(); ++t) {
    const std::uint32_t i = flat.indices[3 * t], j = flat.indices[3 * t + 1], k = flat.indices[3 * t + 2];
    const Vec3f f = normalize(cross(flat.positions[j] - flat.positions[i], flat.positions[k] - flat.positions[i]));
    for (std::uint32_t c : {i, j, k}) EXPECT_NEAR(dot(flat.normals[c], f), 1, 1e-5f) << "triangle " << t;
  }
}

TEST(MeshLoader, GltfPyramidKeepsItsEdgesSharp) {
  const Mesh m = loadMeshFile(data("pyramid.gltf"));
  EXPECT_EQ(m.triangles(), 6u);
  EXPECT_NEAR(volume(m), 1.0 / 3, 1e-6);  // base 1 × 1, height 1
  expectConsistentNormals(m);
  // The file shares its 5 vertices; sides meet at > 40°, so corners are split per face
  // (4 base corners shared by the two base triangles, 3 per side).
  EXPECT_EQ(m.positions.size(), 4u + 4 * 3);
}

TEST(MeshLoader, ColladaWedgeAsWritten) {
  const Mesh m = loadMeshFile(data("wedge.dae"));
  EXPECT_EQ(m.triangles(), 8u);
  EXPECT_NEAR(volume(m), 0.5 * 0.5, 1e-6);  // right triangle of legs 1, 1, times height 0.5
  expectConsistentNormals(m);
  // Z_UP is not turned into a rotation: z still spans [0, 0.5].
  const Bounds b = meshBounds(m);
  EXPECT_NEAR(b.min.z, 0, 1e-6f);
  EXPECT_NEAR(b.max.z, 0.5f, 1e-6f);
}

TEST(MeshLoader, FlatModeGivesFaceNormals) {
  const Mesh m = withCreaseNormals(loadMeshFile(data("pyramid.gltf")), 0);
  for (size_t t = 0; t < m.triangles(); ++t) {
    const std::uint32_t i = m.indices[3 * t], j = m.indices[3 * t + 1], k = m.indices[3 * t + 2];
    const Vec3f face = normalize(cross(m.positions[j] - m.positions[i], m.positions[k] - m.positions[i]));
    for (std::uint32_t v : {i, j, k}) EXPECT_NEAR(dot(face, m.normals[v]), 1, 1e-5f);
  }
}

TEST(MeshLoader, ErrorsNameTheFile) {
  try {
    loadMeshFile(data("no_such_mesh.stl"));
    FAIL() << "a missing file loaded";
  } catch (const MeshLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_mesh.stl"), std::string::npos) << e.what();
  }
  try {
    loadMeshFile(data("broken.stl"));
    FAIL() << "a broken file loaded";
  } catch (const MeshLoadError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.stl"), std::string::npos) << e.what();
  }
}

TEST(MeshCache, ReadsEachFileOnce) {
  MeshCache cache;
  const auto a = cache.get(data("cube.obj"));
  const auto b = cache.get(data("cube.obj"));
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_THROW(cache.get(data("broken.stl")), MeshLoadError);
  EXPECT_EQ(cache.size(), 1u);
}

TEST(MeshCache, AFileRewrittenOnDiskIsReadAgain) {
  // The process-wide cache (the report's) must not hand out a mesh whose file has changed.
  rs::test::TempDir dir("rs_mesh_cache_");
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string path = dir.write("part.obj", tri);
  MeshCache& cache = MeshCache::shared();
  const auto one = cache.get(path);
  EXPECT_EQ(one->triangles(), 1u);
  EXPECT_EQ(cache.get(path).get(), one.get());  // unchanged: the same mesh
  dir.write("part.obj", tri + "v 0 0 1\nf 1 2 4\n");  // a second triangle, a longer file
  EXPECT_EQ(cache.get(path)->triangles(), 2u);
}

// Back faces are culled only on solids: a closed surface wound outward. Flipping the winding,
// removing a face or turning one face round makes a box open or inconsistent.
TEST(MeshTopology, ABoxIsAClosedOutwardSolidAndAnyDefectMakesItNone) {
  const Mesh box = boxMesh({1, 2, 3});
  EXPECT_TRUE(isClosedOutward(box));
  EXPECT_NEAR(topologyOf(box).volume, 6.0, 1e-6);
  Mesh inside_out = box;
  for (size_t t = 0; t < inside_out.triangles(); ++t) std::swap(inside_out.indices[3 * t + 1], inside_out.indices[3 * t + 2]);
  EXPECT_FALSE(isClosedOutward(inside_out));
  Mesh open = box;
  open.indices.resize(open.indices.size() - 3);
  EXPECT_FALSE(isClosedOutward(open));
  Mesh one_flipped = box;
  std::swap(one_flipped.indices[1], one_flipped.indices[2]);
  EXPECT_FALSE(isClosedOutward(one_flipped));
  // One face turned round in 4,000 would pass the crack tolerance; culled it would be a hole.
  Mesh sphere = sphereMesh(1.0f, 64, 32);
  ASSERT_GT(sphere.triangles(), 3000u);
  EXPECT_TRUE(isClosedOutward(sphere));
  std::swap(sphere.indices[3 * 1000 + 1], sphere.indices[3 * 1000 + 2]);
  EXPECT_EQ(topologyOf(sphere).flipped, 3u);
  EXPECT_FALSE(isClosedOutward(sphere));
}

// The generators' shapes are solids, closed exactly: every edge between two places is used
// once each way (a gear's faces share their points with its teeth and its bore, so no pixel
// of a face opens where its triangles meet).
TEST(MeshTopology, TheGeneratorsShapesAreSolidsAndAMirroredCopyIsNot) {
  for (const Mesh& m : {boxMesh({1, 1, 1}), cylinderMesh(0.5f, 1.0f), sphereMesh(0.5f), capsuleMesh(0.2f, 1.0f), arrowMesh(),
                        gearMesh(12, 0.002f, 0.01f), gearMesh(24, 0.002f, 0.01f), gearMesh(60, 0.001f, 0.01f, true),
                        gearMesh(180, 0.002f, 0.01f, true)}) {
    EXPECT_TRUE(m.solid);
    const MeshTopology t = topologyOf(m);
    EXPECT_EQ(t.repeated + t.unmatched, 0u) << t.edges << " edges, " << t.repeated << " repeated, " << t.unmatched << " unmatched";
    EXPECT_GT(t.volume, 0.0);
  }
  Mesh body;
  appendMesh(body, boxMesh({1, 1, 1}), Mat4f::identity());
  appendMesh(body, cylinderMesh(0.2f, 1.0f), Mat4f::translation({0, 0, 1}));
  EXPECT_TRUE(body.solid);
  appendMesh(body, boxMesh({1, 1, 1}), Mat4f::scaling({-1, 1, 1}));
  EXPECT_FALSE(body.solid);
  Mesh open;
  open.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  open.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  open.indices = {0, 1, 2};
  Mesh with_sheet;
  appendMesh(with_sheet, boxMesh({1, 1, 1}), Mat4f::identity());
  appendMesh(with_sheet, open, Mat4f::identity());
  EXPECT_FALSE(with_sheet.solid);
}

// A node that mirrors its mesh (scale −1 in x) would turn the faces inside out; the loader
// reverses their order, so the mirrored pyramid is the same solid, wound outward.
TEST(MeshTopology, AMirroredNodeStaysWoundOutward) {
  const Mesh plain = loadMeshFile(data("pyramid.gltf"));
  ASSERT_TRUE(plain.solid);
  std::ifstream in(data("pyramid.gltf"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string node = "\"name\": \"pyramid\"";
  ASSERT_NE(text.find(node), std::string::npos);
  text.replace(text.find(node), node.size(), node + ", \"scale\": [-1, 1, 1]");
  rs::test::TempDir dir("mesh_topology_mirrored");
  const Mesh mirrored = loadMeshFile(dir.write("mirrored.gltf", text));
  const Bounds a = meshBounds(plain), b = meshBounds(mirrored);
  EXPECT_NEAR(b.min.x, -a.max.x, 1e-6);
  EXPECT_NEAR(b.max.x, -a.min.x, 1e-6);
  EXPECT_NEAR(volume(mirrored), volume(plain), 1e-9);
  EXPECT_GT(volume(mirrored), 0.0);
  EXPECT_TRUE(mirrored.solid);
}

// The HR120's castings, as shipped, are solids: the renderer culls their back faces.
TEST(MeshTopology, TheHr120CastingsAreClosedOutwardSolids) {
  const std::filesystem::path dir = std::string(RSTATION_SOURCE_DIR) + "/assets/meshes/hr120";
  int meshes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".stl") continue;
    ++meshes;
    const Mesh m = loadMeshFile(entry.path().string());
    const MeshTopology t = topologyOf(m);
    EXPECT_TRUE(m.solid) << entry.path() << ": " << t.edges << " edges, " << t.repeated << " repeated, " << t.unmatched
                         << " unmatched, volume " << t.volume;
  }
  EXPECT_GE(meshes, 9);
}

}  // namespace
