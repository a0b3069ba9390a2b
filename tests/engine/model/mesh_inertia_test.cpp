// Mass properties of closed meshes: a cube has m/6 (side 1) on the diagonal about its centre,
// a finely tessellated cylinder m(3r²+h²)/12 and mr²/2, moved and turned meshes move their
// centroid and turn their inertia, and an open mesh is refused with the reason.
#include "engine/model/mesh_inertia.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace rs {
namespace {

using Tris = std::vector<std::array<std::uint32_t, 3>>;

// The unit cube [0,1]³, outward counter-clockwise triangles; every face repeats its corners
// (as a mesh file with per-face normals would).
void unitCube(std::vector<Vec3>& v, Tris& t) {
  const Vec3 c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& f : faces) {
    const auto base = std::uint32_t(v.size());
    for (int k = 0; k < 4; ++k) v.push_back(c[f[k]]);
    t.push_back({base, base + 1, base + 2});
    t.push_back({base, base + 2, base + 3});
  }
}

// A cylinder of radius r and height h along z, centred at the origin, n sides.
void cylinder(double r, double h, int n, std::vector<Vec3>& v, Tris& t) {
  const auto top = std::uint32_t(0), bottom = std::uint32_t(1);
  v.push_back({0, 0, h / 2});
  v.push_back({0, 0, -h / 2});
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    v.push_back({r * std::cos(a), r * std::sin(a), h / 2});
    v.push_back({r * std::cos(a), r * std::sin(a), -h / 2});
  }
  for (int i = 0; i < n; ++i) {
    const auto ut = std::uint32_t(2 + 2 * i), ub = ut + 1;
    const auto vt = std::uint32_t(2 + 2 * ((i + 1) % n)), vb = vt + 1;
    t.push_back({top, ut, vt});
    t.push_back({bottom, vb, ub});
    t.push_back({ub, vb, vt});
    t.push_back({ub, vt, ut});
  }
}

TEST(MeshInertia, UnitCubeHasMassOverSixOnTheDiagonalAtItsCentre) {
  std::vector<Vec3> v;
  Tris t;
  unitCube(v, t);
  const MeshVolumeProperties p = meshVolumeProperties(v, t);
  EXPECT_NEAR(p.volume, 1.0, 1e-12);
  EXPECT_TRUE(p.centroid.isApprox(Vec3(0.5, 0.5, 0.5), 1e-12));
  const double m = 3.0;
  const RigidInertia in = p.withMass(m);
  EXPECT_DOUBLE_EQ(in.mass, m);
  EXPECT_TRUE(in.I_com.isApprox(Mat3::Identity() * m / 6, 1e-12)) << in.I_com;
  EXPECT_TRUE(p.withDensity(2.0).I_com.isApprox(Mat3::Identity() * 2.0 / 6, 1e-12));
}

TEST(MeshInertia, InwardFacingCubeIsTurnedOutward) {
  std::vector<Vec3> v;
  Tris t;
  unitCube(v, t);
  for (auto& tri : t) std::swap(tri[1], tri[2]);
  const MeshVolumeProperties p = meshVolumeProperties(v, t);
  EXPECT_NEAR(p.volume, 1.0, 1e-12);
  EXPECT_TRUE(p.withMass(6).I_com.isApprox(Mat3::Identity(), 1e-12));
}

TEST(MeshInertia, CylinderMatchesTheSolidWithinTheTessellationError) {
  const double r = 0.04, h = 0.3, m = 2.5;
  const int n = 720;
  std::vector<Vec3> v;
  Tris t;
  cylinder(r, h, n, v, t);
  const MeshVolumeProperties p = meshVolumeProperties(v, t);
  // The inscribed polygon's area is πr² · sin(2π/n)/(2π/n): a relative error ≈ (2π/n)²/6.
  const double tess = std::pow(2 * M_PI / n, 2);
  EXPECT_NEAR(p.volume, M_PI * r * r * h, M_PI * r * r * h * tess);
  EXPECT_LT(p.centroid.norm(), 1e-12);
  const RigidInertia in = p.withMass(m);
  const double ixx = m * (3 * r * r + h * h) / 12, izz = m * r * r / 2;
  EXPECT_NEAR(in.I_com(0, 0), ixx, ixx * tess);
  EXPECT_NEAR(in.I_com(1, 1), ixx, ixx * tess);
  EXPECT_NEAR(in.I_com(2, 2), izz, izz * tess);
  EXPECT_NEAR(in.I_com(0, 1), 0, izz * 1e-9);
  EXPECT_NEAR(in.I_com(0, 2), 0, izz * 1e-9);
}

TEST(MeshInertia, MovedAndTurnedMeshMovesItsCentroidAndTurnsItsInertia) {
  std::vector<Vec3> v;
  Tris t;
  cylinder(0.05, 0.2, 64, v, t);
  const RigidInertia here = meshVolumeProperties(v, t).withMass(1.0);
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 p(10, -4, 7);
  for (Vec3& x : v) x = R * x + p;
  const RigidInertia there = meshVolumeProperties(v, t).withMass(1.0);
  EXPECT_TRUE(there.com.isApprox(p, 1e-9));
  EXPECT_TRUE(there.I_com.isApprox(R * here.I_com * R.transpose(), 1e-8));
}

TEST(MeshInertia, OpenMeshIsRefusedWithTheReason) {
  std::vector<Vec3> v;
  Tris t;
  unitCube(v, t);
  t.pop_back();
  try {
    meshVolumeProperties(v, t);
    FAIL() << "an open mesh was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3 edges"), std::string::npos) << e.what();
  }
  EXPECT_THROW(meshVolumeProperties(v, {}), std::invalid_argument);
  EXPECT_THROW(meshVolumeProperties(v, {{0, 1, 99}}), std::invalid_argument);
}

}  // namespace
}  // namespace rs
