// The inspector and the transmission-element dialogs as a designer uses them, headless: a
// refused value names its reason and changes nothing, a port moved in the inspector moves the
// compiled frame, inertia computed from a link's mesh is applied as the engine computes it, and
// a spring added from the tree's context menu is in the compiled model until undone.
// Skipped without an OSMesa context.
#include "render_test_util.hpp"

#include "app/editor/document.hpp"
#include "app/editor/editor.hpp"
#include "app/editor/script.hpp"
#include "engine/model/mesh_inertia.hpp"
#include "render/mesh_loader.hpp"
#include "render/texture_target.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using rs::app::editor::Document;
using rs::app::editor::Editor;

std::string outDir(const std::string& test) {
  const fs::path d = fs::path(RSTATION_BINARY_DIR) / "editor_inspector_test" / test;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// A chain world -j1-> a -j2-> b -j3-> c at the low level (springs act there), in `dir`.
std::string writeChain(const std::string& dir) {
  const std::string path = dir + "/chain.yaml";
  std::ofstream(path) << R"(module: chain
ground: world
level: low
links:
  - {name: world}
  - {name: a, mass: 2, com: [0, 0, 0.2], inertia: [0.02, 0.02, 0.01, 0, 0, 0], ports: [{name: top, xyz: [0, 0, 0.4]}]}
  - {name: b, mass: 1, com: [0.15, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0], ports: [{name: tip, xyz: [0.3, 0, 0]}]}
  - {name: c, mass: 0.5, com: [0.1, 0, 0], inertia: [0.005, 0.005, 0.005, 0, 0, 0]}
joints:
  - {name: j1, type: revolute, parent: world, child: a, axis: [0, 0, 1]}
  - {name: j2, type: revolute, parent: a.top, child: b, axis: [0, 1, 0]}
  - {name: j3, type: revolute, parent: b.tip, child: c, axis: [0, 1, 0]}
)";
  return path;
}

struct Session {
  Document doc;
  std::unique_ptr<Editor> editor;
  rs::render::TextureTarget target;
  int width, height;

  explicit Session(const std::string& scene, int w = 1280, int h = 900) : width(w), height(h) {
    doc.open(scene);
    rs::app::editor::EditorOptions o;
    o.show_frame_time = false;
    o.autosave_seconds = 0;
    editor = std::make_unique<Editor>(doc, *rs::test::GlFixture::get().renderer, o);
    target.resize(w, h, 0);
    frame({});
    frame({});
  }
  void frame(const rs::app::editor::FrameInput& input) {
    editor->frame(width, height, 1.0 / 60.0, &input);
    target.bind();
    editor->draw();
  }
  std::string run(const std::string& text) {
    rs::app::editor::ScriptRunner runner(rs::app::editor::parseScript(text));
    rs::app::editor::ScriptHost host;
    host.screenshot = [this](const std::string& path) { rs::render::writePng(target.read(), path); };
    rs::app::editor::FrameInput input;
    while (runner.next(*editor, input, host)) frame(input);
    return runner.failure();
  }
  const rs::Joint& joint(const std::string& name) const {
    for (const rs::Joint& j : doc.scene()->top.joints)
      if (j.name == name) return j;
    throw std::runtime_error("no joint " + name);
  }
  const rs::Link& link(const std::string& name) const {
    for (const rs::Link& l : doc.scene()->top.links)
      if (l.name == name) return l;
    throw std::runtime_error("no link " + name);
  }
};

TEST(EditorInspector, ZeroJointAxisIsRefusedWithTheReasonAndNothingChanges) {
  RSTATION_REQUIRE_GL();
  const std::string path = writeChain(outDir("zero_axis"));
  const std::string before = slurp(path);
  Session s(path);
  ASSERT_EQ(s.run(R"(
click "Tree/chain/joints"
click "Tree/chain/joints/j2"
expect "Inspector/title" equals "j2"
set "Inspector/axis" "0, 0, 0"
expect "Inspector/axis/error" contains "the axis must not be zero"
expect "Status" contains "the axis must not be zero"
)"), "");
  EXPECT_TRUE(s.joint("j2").axis.isApprox(rs::Vec3::UnitY()));
  EXPECT_FALSE(s.doc.dirty());
  EXPECT_FALSE(s.doc.canUndo());
  EXPECT_EQ(slurp(path), before);

  // A non-unit axis is normalised, as one undoable edit.
  ASSERT_EQ(s.run("set \"Inspector/axis\" \"0, 0, 2\"\nexpect \"Inspector/axis\" equals \"0, 0, 1\"\n"), "");
  EXPECT_TRUE(s.joint("j2").axis.isApprox(rs::Vec3::UnitZ()));
  EXPECT_TRUE(s.doc.canUndo());
  ASSERT_EQ(s.run("key ctrl+z\n"), "");
  EXPECT_TRUE(s.joint("j2").axis.isApprox(rs::Vec3::UnitY()));
}

TEST(EditorInspector, NegativeMassIsRefusedBesideTheField) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("negative_mass")));
  ASSERT_EQ(s.run(R"(
click "Tree/chain/b"
set "Inspector/mass" -1
expect "Inspector/mass/error" contains "mass must be positive"
)"), "");
  EXPECT_DOUBLE_EQ(s.link("b").inertia.mass, 1.0);
  EXPECT_FALSE(s.doc.canUndo());
}

TEST(EditorInspector, SettingAPortsXyzMovesTheCompiledFrame) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("port_xyz")));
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
  EXPECT_TRUE(s.link("b").ports[0].pose.p.isApprox(rs::Vec3(0.3, 0, 0)));
}

TEST(EditorInspector, InertiaFromMeshIsAppliedAsTheEngineComputesIt) {
  RSTATION_REQUIRE_GL();
  const std::string scene = std::string(RSTATION_SOURCE_DIR) + "/tests/render/data/mesh_arm.yaml";
  Session s(scene);
  ASSERT_TRUE(s.doc.hasScene());
  const rs::Link hand = s.link("hand");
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
  const rs::Link& after = s.link("hand");
  EXPECT_DOUBLE_EQ(after.inertia.mass, 0.5);
  EXPECT_TRUE(after.inertia.com.isApprox(expected.com, 1e-12));
  EXPECT_TRUE(after.inertia.I_com.isApprox(expected.I_com, 1e-12)) << after.inertia.I_com;
  EXPECT_TRUE(s.doc.compileErrors().empty());
  ASSERT_EQ(s.run("key ctrl+z\n"), "");
  EXPECT_TRUE(s.link("hand").inertia.com.isApprox(hand.inertia.com));
}

TEST(EditorInspector, LinearSpringAddedBetweenTwoPortsIsCompiledUntilUndone) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("spring")));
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
  Session s(writeChain(outDir("spring_refused")));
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
  Session s(writeChain(outDir("gear")));
  ASSERT_EQ(s.run(R"(
click "Tree/chain/c" right
click "Tree/chain/c/context/AddGear"
set "Dialog/AddGear/teeth" 40
set "Dialog/AddGear/module" 0.001
click "Dialog/AddGear/OK"
expect "Status" contains "a gear of 40 teeth"
)"), "");
  ASSERT_TRUE(s.link("c").gear);
  EXPECT_EQ(s.link("c").gear->teeth, 40);
  EXPECT_DOUBLE_EQ(s.link("c").gear->radius(), 0.02);
}

}  // namespace
