// The inspector and the transmission-element dialogs as a designer uses them, headless: a
// refused value names its reason and changes nothing, a port moved in the inspector moves the
// compiled frame, inertia computed from a link's mesh is applied as the engine computes it, and
// a spring added from the tree's context menu is in the compiled model until undone.
// Skipped without an OSMesa context.
#include "editor_test_util.hpp"

#include "app/editor/document.hpp"
#include "engine/model/mesh_inertia.hpp"
#include "render/mesh_loader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using rs::test::Session;

/// This file's frames: 1280 × 900 (taller than the default 720).
constexpr rs::test::SessionOptions kTall{.height = 900};

/// A fresh directory for one test's files.
std::string outDir(const std::string& test) { return rs::test::freshDir("editor_inspector_test", test); }

/// The chain world -j1-> a -j2-> b -j3-> c at the low level (springs act there), in `dir`.
std::string writeChain(const std::string& dir) { return rs::test::writeChain(dir, "low"); }

TEST(EditorInspector, ZeroJointAxisIsRefusedWithTheReasonAndNothingChanges) {
  RSTATION_REQUIRE_GL();
  const std::string path = writeChain(outDir("zero_axis"));
  const std::string before = rs::test::readText(path);
  Session s(path, kTall);
  ASSERT_EQ(s.run(R"(
click "Tree/chain/joints"
click "Tree/chain/joints/j2"
expect "Inspector/title" equals "j2"
set "Inspector/axis" "0, 0, 0"
expect "Inspector/axis/error" contains "the axis must not be zero"
expect "Status" contains "the axis must not be zero"
)"), "");
  EXPECT_TRUE(s.joint("", "j2").axis.isApprox(rs::Vec3::UnitY()));
  EXPECT_FALSE(s.doc.dirty());
  EXPECT_FALSE(s.doc.canUndo());
  EXPECT_EQ(rs::test::readText(path), before);

  // A non-unit axis is normalised, as one undoable edit.
  ASSERT_EQ(s.run("set \"Inspector/axis\" \"0, 0, 2\"\nexpect \"Inspector/axis\" equals \"0, 0, 1\"\n"), "");
  EXPECT_TRUE(s.joint("", "j2").axis.isApprox(rs::Vec3::UnitZ()));
  EXPECT_TRUE(s.doc.canUndo());
  ASSERT_EQ(s.run("key ctrl+z\n"), "");
  EXPECT_TRUE(s.joint("", "j2").axis.isApprox(rs::Vec3::UnitY()));
}

TEST(EditorInspector, NegativeMassIsRefusedBesideTheField) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("negative_mass")), kTall);
  ASSERT_EQ(s.run(R"(
click "Tree/chain/b"
set "Inspector/mass" -1
expect "Inspector/mass/error" contains "mass must be positive"
)"), "");
  EXPECT_DOUBLE_EQ(s.link("", "b").inertia.mass, 1.0);
  EXPECT_FALSE(s.doc.canUndo());
}

TEST(EditorInspector, SettingAPortsXyzMovesTheCompiledFrame) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("port_xyz")), kTall);
  ASSERT_EQ(s.run(R"(
click "Tree/chain/b"
click "Inspector/ports/tip"
expect "Inspector/title" equals "b.tip"
set "Inspector/port_xyz" "0.5, 0, 0.1"
expect "Status" contains "move port b.tip"
)"), "");
  const auto compiled = s.doc.compiled();
  ASSERT_TRUE(compiled);
  ASSERT_TRUE(s.doc.compileErrors().empty());
  const rs::Model& m = compiled->model;
  bool found = false;
  for (std::size_t f = 0; f < m.frame_name.size(); ++f)
    if (m.frame_name[f].find("tip") != std::string::npos) {
      found = true;
      EXPECT_TRUE(m.frame_pose[f].p.isApprox(rs::Vec3(0.5, 0, 0.1), 1e-12)) << m.frame_pose[f].p.transpose();
    }
  EXPECT_TRUE(found);
  // Undo: back where it was.
  ASSERT_EQ(s.run("key ctrl+z\n"), "");
  EXPECT_TRUE(s.link("", "b").ports[0].pose.p.isApprox(rs::Vec3(0.3, 0, 0)));
}

TEST(EditorInspector, InertiaFromMeshIsAppliedAsTheEngineComputesIt) {
  RSTATION_REQUIRE_GL();
  const std::string scene = std::string(RSTATION_SOURCE_DIR) + "/tests/render/data/mesh_arm.yaml";
  Session s(scene, kTall);
  ASSERT_TRUE(s.doc.hasScene());
  const rs::Link hand = s.link("", "hand");
  ASSERT_EQ(hand.visuals.size(), 1u);
  const rs::MeshRef& hand_mesh = hand.visuals[0];
  ASSERT_EQ(s.run(R"(
click "Tree/mesh_arm/hand"
click "Inspector/mesh_inertia"
expect "Inspector/mesh_inertia/result" contains "mass 0.5 kg"
click "Inspector/mesh_inertia/apply"
expect "Status" contains "set the inertia of hand from its mesh"
)"), "");
  // The engine's result for the same triangles, scaled and offset into the link frame.
  const rs::render::Mesh mesh = rs::render::loadMeshFile(hand_mesh.resolved, rs::render::NormalMode::Flat);
  std::vector<rs::Vec3> v;
  for (const auto& p : mesh.positions) v.push_back(hand_mesh.offset.act(hand_mesh.scale.cwiseProduct(rs::Vec3(p.x, p.y, p.z))));
  std::vector<std::array<std::uint32_t, 3>> t;
  for (std::size_t k = 0; k < mesh.triangles(); ++k) t.push_back({mesh.indices[3 * k], mesh.indices[3 * k + 1], mesh.indices[3 * k + 2]});
  const rs::RigidInertia expected = rs::meshVolumeProperties(v, t).withMass(0.5);
  const rs::Link& after = s.link("", "hand");
  EXPECT_DOUBLE_EQ(after.inertia.mass, 0.5);
  EXPECT_TRUE(after.inertia.com.isApprox(expected.com, 1e-12));
  EXPECT_TRUE(after.inertia.I_com.isApprox(expected.I_com, 1e-12)) << after.inertia.I_com;
  EXPECT_TRUE(s.doc.compileErrors().empty());
  ASSERT_EQ(s.run("key ctrl+z\n"), "");
  EXPECT_TRUE(s.link("", "hand").inertia.com.isApprox(hand.inertia.com));
}

TEST(EditorInspector, LinearSpringAddedBetweenTwoPortsIsCompiledUntilUndone) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("spring")), kTall);
  ASSERT_TRUE(s.doc.compiled());
  const std::size_t before = s.doc.compiled()->model.springs.size();
  ASSERT_EQ(s.run(R"(
click "Tree/chain" right
click "Tree/chain/context/AddSpring"
set "Dialog/AddSpring/name" balancer
set "Dialog/AddSpring/a" a.top
set "Dialog/AddSpring/b" b.tip
set "Dialog/AddSpring/stiffness" 500
set "Dialog/AddSpring/rest" 0.2
click "Dialog/AddSpring/OK"
expect "Status" contains "add spring 'balancer'"
)"), "");
  ASSERT_TRUE(s.doc.compileErrors().empty()) << s.doc.compileErrors().front().str();
  EXPECT_EQ(s.doc.compiled()->model.springs.size(), before + 1);
  ASSERT_EQ(s.doc.scene()->top.springs.size(), 1u);
  EXPECT_DOUBLE_EQ(s.doc.scene()->top.springs[0].stiffness, 500);
  EXPECT_DOUBLE_EQ(s.doc.scene()->top.springs[0].rest, 0.2);
  ASSERT_EQ(s.run("key ctrl+z\n"), "");
  EXPECT_EQ(s.doc.compiled()->model.springs.size(), before);
  EXPECT_TRUE(s.doc.scene()->top.springs.empty());
}

TEST(EditorInspector, SpringToAnUnknownPortIsRefusedNamingIt) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("spring_refused")), kTall);
  ASSERT_EQ(s.run(R"(
click "Tree/chain" right
click "Tree/chain/context/AddSpring"
set "Dialog/AddSpring/a" a.nowhere
set "Dialog/AddSpring/b" b.tip
click "Dialog/AddSpring/OK"
expect "Dialog/AddSpring/error" contains "nowhere"
)"), "");
  EXPECT_TRUE(s.doc.scene()->top.springs.empty());
  EXPECT_FALSE(s.doc.canUndo());
}

TEST(EditorInspector, GearAddedToALinkSetsItsGearSpec) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("gear")), kTall);
  ASSERT_EQ(s.run(R"(
click "Tree/chain/c" right
click "Tree/chain/c/context/AddGear"
set "Dialog/AddGear/teeth" 40
set "Dialog/AddGear/module" 0.001
click "Dialog/AddGear/OK"
expect "Status" contains "a gear of 40 teeth"
)"), "");
  ASSERT_TRUE(s.link("", "c").gear);
  EXPECT_EQ(s.link("", "c").gear->teeth, 40);
  EXPECT_DOUBLE_EQ(s.link("", "c").gear->radius(), 0.02);
}

}  // namespace
