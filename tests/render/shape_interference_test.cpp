// A link with several visuals is drawn and collided with every one of them, each at its
// offset; a link's collision shapes, when it has them, replace its visuals for interference.
// (engine/collide checks the shapes; app/collision_shapes and app/render_scene build them.)
#include "app/collision_shapes.hpp"
#include "app/render_scene.hpp"
#include "app/scene_loading.hpp"
#include "engine/collide/interference.hpp"
#include "engine/solve/kinematics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

using namespace rs;
using namespace rs::app;

constexpr double kHalfPi = 1.5707963267948966;

// L1 and L2 turn about z on the base. L1 is drawn as two boxes, the second 1 m out along x;
// L2 as a sphere 1 m out along y. At q = 0 they are apart; with L1 turned by 90° only L1's
// second box reaches L2's sphere. `l1_extra` adds keys to L1 (a `collision:` list).
std::string writeScene(const std::string& name, const std::string& l1_extra) {
  const std::filesystem::path dir = std::filesystem::path(RSTATION_BINARY_DIR) / "shape_interference_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << "module: two_arms\nground: base\nlinks:\n"
                         "  - name: base\n"
                         "  - name: L1\n    mass: 1\n    com: [0.5, 0, 0]\n    inertia: [0.01, 0.01, 0.01, 0, 0, 0]\n"
                         "    mesh:\n"
                         "      - {box: [0.2, 0.2, 0.2], xyz: [0.2, 0, 0.5]}\n"
                         "      - {box: [0.2, 0.2, 0.2], xyz: [1, 0, 0.5]}\n"
                      << l1_extra
                      << "  - name: L2\n    mass: 1\n    com: [0, 0.5, 0]\n    inertia: [0.01, 0.01, 0.01, 0, 0, 0]\n"
                         "    mesh: {sphere: 0.15, xyz: [0, 1, 0.5]}\n"
                         "joints:\n"
                         "  - {name: j1, type: revolute, parent: base, child: L1, axis: [0, 0, 1]}\n"
                         "  - {name: j2, type: revolute, parent: base, child: L2, axis: [0, 0, 1]}\n";
  return path;
}

/// The clearance between L1 and L2 with L1 turned by q1.
PairClearance clearanceAt(const std::string& scene, double q1) {
  const LoadedScene s = loadCompiled(scene, {});
  render::MeshCache meshes;
  std::vector<Diagnostic> warnings;
  InterferenceChecker checker(s.model, s.graph, collisionShapes(s.graph, s.model, meshes, warnings), {});
  Data data(s.model);
  VecX q = VecX::Zero(s.model.nq);
  q[s.model.findCoordinate("j1")] = q1;
  forwardKinematics(s.model, data, q);
  for (const PairClearance& c : checker.atPose(data))
    if (s.model.link_name[c.a] + s.model.link_name[c.b] == "L1L2" || s.model.link_name[c.a] + s.model.link_name[c.b] == "L2L1")
      return c;
  ADD_FAILURE() << "L1 and L2 not checked";
  return {};
}

TEST(ShapeInterference, EveryVisualOfALinkIsCollidedAtItsOffset) {
  const std::string scene = writeScene("visuals", "");
  const PairClearance apart = clearanceAt(scene, 0.0);
  EXPECT_FALSE(apart.colliding);
  // Nearest: the edge (0.1, 0.1) of L1's first box to L2's sphere (centre (0, 1), r = 0.15).
  EXPECT_NEAR(apart.distance, std::hypot(0.1, 0.9) - 0.15, 1e-6);
  const PairClearance hit = clearanceAt(scene, kHalfPi);  // L1's second box now at (0, 1, 0.5)
  EXPECT_TRUE(hit.colliding);
  EXPECT_NEAR(hit.point_a.y(), 1.0, 0.26);  // the contact is at the second box, not the first (y = 0.2)
}

TEST(ShapeInterference, CollisionShapesReplaceTheVisuals) {
  // L1 collides only with its first box: turned by 90° it clears L2's sphere by 1 − 0.3 − 0.15 m.
  const std::string scene = writeScene("collision", "    collision: {box: [0.2, 0.2, 0.2], xyz: [0.2, 0, 0.5]}\n");
  const PairClearance c = clearanceAt(scene, kHalfPi);
  EXPECT_FALSE(c.colliding);
  EXPECT_NEAR(c.distance, 1.0 - 0.3 - 0.15, 1e-6);
}

TEST(ShapeInterference, EveryVisualIsDrawnAtItsOffset) {
  const LoadedScene s = loadCompiled(writeScene("drawn", ""), {});
  render::MeshCache meshes;
  std::vector<Diagnostic> warnings;
  Data data(s.model);
  forwardKinematics(s.model, data, VecX::Zero(s.model.nq));
  const render::Scene scene = buildRenderScene(s.graph, s.model, data, meshes, {}, warnings);
  std::vector<render::Vec3f> centres;  // of L1's bodies that are boxes 0.2 m wide
  for (const render::Body& b : scene.bodies) {
    if (b.name != "L1") continue;
    render::Vec3f lo{1e9f, 1e9f, 1e9f}, hi{-1e9f, -1e9f, -1e9f};
    for (const render::Vec3f& p : b.mesh->positions) {
      const render::Vec3f w = render::transformPoint(b.transform, p);
      lo = {std::min(lo.x, w.x), std::min(lo.y, w.y), std::min(lo.z, w.z)};
      hi = {std::max(hi.x, w.x), std::max(hi.y, w.y), std::max(hi.z, w.z)};
    }
    if (std::abs(hi.x - lo.x - 0.2f) < 1e-5f && std::abs(hi.z - lo.z - 0.2f) < 1e-5f)
      centres.push_back({0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y), 0.5f * (lo.z + hi.z)});
  }
  ASSERT_EQ(centres.size(), 2u);
  EXPECT_NEAR(centres[0].x, 0.2f, 1e-5f);
  EXPECT_NEAR(centres[1].x, 1.0f, 1e-5f);
  EXPECT_NEAR(centres[1].z, 0.5f, 1e-5f);
}

}  // namespace
