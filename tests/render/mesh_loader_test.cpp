// Mesh files through assimp, one per format, checked against what the hand-written files
// contain: triangle counts, bounds, and the enclosed volume (divergence theorem), which also
// proves the faces are wound outwards; normals are unit and agree with the winding; errors
// name the file; the cache reads a file once.
#include "render/mesh_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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

}  // namespace
