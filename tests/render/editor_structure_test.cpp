// Structural editing in the editor as a designer does it, headless: ctrl+click to select,
// right-click for the context menu, the dialogs, undo; the document and the saved file are
// checked after each step. Skipped without an OSMesa context.
#include "render_test_util.hpp"

#include "app/editor/document.hpp"
#include "app/editor/editor.hpp"
#include "app/editor/script.hpp"
#include "engine/model/scene_io.hpp"
#include "render/texture_target.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using rs::app::editor::Document;
using rs::app::editor::Editor;

std::string scenePath(const std::string& name) { return std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name; }

/// A fresh directory for one test's files (looked at by a person, not compared).
std::string outDir(const std::string& test) {
  const fs::path d = fs::path(RSTATION_BINARY_DIR) / "editor_structure_test" / test;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

/// A chain world -j1-> a -j2-> b -j3-> c, written to `dir`/chain.yaml.
std::string writeChain(const std::string& dir) {
  const std::string path = dir + "/chain.yaml";
  std::ofstream(path) << R"(module: chain
ground: world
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

/// An editor over a document drawing width × height frames into an offscreen target.
struct Session {
  Document doc;
  std::unique_ptr<Editor> editor;
  rs::render::TextureTarget target;
  int width, height;

  explicit Session(const std::string& scene, int w = 1280, int h = 720) : width(w), height(h) {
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
  const rs::Joint& joint(const std::string& module, const std::string& name) const {
    for (const rs::Joint& j : rs::app::editor::findModule(*doc.scene(), module)->joints)
      if (j.name == name) return j;
    throw std::runtime_error("no joint " + name);
  }
};

TEST(EditorStructure, GroupThreeElementsWithOneGatewaySaveReloadAndUndo) {
  RSTATION_REQUIRE_GL();
  const std::string dir = outDir("group");
  const std::string path = writeChain(dir);
  Session s(path);
  ASSERT_TRUE(s.doc.hasScene());
  ASSERT_EQ(s.run(R"(
click "Tree/chain/b"
click "Tree/chain/c" ctrl
click "Tree/chain/joints"
click "Tree/chain/joints/j3" ctrl
click "Tree/chain/c" right
expect "Tree/chain/c/context/Group" contains "Group 3 elements"
click "Tree/chain/c/context/Group"
set "Dialog/Group/name" forearm
expect "Dialog/Group/gateway/b" equals "on"
expect "Dialog/Group/gateway/b.tip" equals "off"
screenshot )" + dir + R"(/group_dialog.png
click "Dialog/Group/OK"
expect "Tree/forearm" exists
expect "Status" contains "group into module 'forearm'"
)"), "");
  const rs::Module* g = rs::app::editor::findModule(*s.doc.scene(), "forearm");
  ASSERT_NE(g, nullptr);
  EXPECT_EQ(g->links.size(), 2u);
  EXPECT_EQ(g->joints.size(), 1u);
  ASSERT_EQ(g->gateways.size(), 1u);
  EXPECT_EQ(s.joint("", "j2").child, "forearm.b");
  EXPECT_TRUE(s.doc.compileErrors().empty());
  rs::render::writePng(s.target.read(), dir + "/grouped.png");

  // Saved and read back: the module and its gateway are in the file.
  ASSERT_EQ(s.run("key ctrl+s\nexpect \"Status\" contains \"saved\"\n"), "");
  const rs::Scene again = rs::loadScene(path);
  const rs::Module* m = rs::app::editor::findModule(again, "forearm");
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->gateways.size(), 1u);
  EXPECT_EQ(m->gateways[0].name, "b");
  EXPECT_EQ(m->gateways[0].port, "b");

  // Undo restores the tree.
  ASSERT_EQ(s.run("key ctrl+z\nexpect \"Tree/forearm\" missing\nexpect \"Tree/chain/b\" exists\n"), "");
  EXPECT_EQ(rs::app::editor::findModule(*s.doc.scene(), "forearm"), nullptr);
  EXPECT_EQ(s.joint("", "j2").child, "b");
}

TEST(EditorStructure, GroupingWithoutANeededGatewayIsRefusedNamingThePort) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("refused")));
  ASSERT_EQ(s.run(R"(
click "Tree/chain/b"
click "Tree/chain/c" ctrl
click "Tree/chain/joints"
click "Tree/chain/joints/j3" ctrl
click "Tree/chain/b" right
click "Tree/chain/b/context/Group"
click "Dialog/Group/gateway/b"
expect "Dialog/Group/gateway/b" equals "off"
click "Dialog/Group/OK"
expect "Dialog/Group/error" contains "joint 'j2' child 'b'"
click "Dialog/Group/Cancel"
expect "Dialog/Group" missing
)"), "");
  EXPECT_FALSE(s.doc.canUndo()) << "a refused grouping makes no edit";
}

TEST(EditorStructure, RenamingALinkUpdatesTheJointThatNamesIt) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("rename")));
  ASSERT_EQ(s.run(R"(
click "Tree/chain/b" right
click "Tree/chain/b/context/Rename"
set "Dialog/Rename/name" upper_arm
click "Dialog/Rename/OK"
expect "Tree/chain/upper_arm" exists
)"), "");
  EXPECT_EQ(s.joint("", "j2").child, "upper_arm");
  EXPECT_EQ(s.joint("", "j3").parent, "upper_arm.tip");
  ASSERT_EQ(s.run("key ctrl+z\nexpect \"Tree/chain/b\" exists\n"), "");
  EXPECT_EQ(s.joint("", "j2").child, "b");
}

TEST(EditorStructure, DeletingALinkShowsItsDependents) {
  RSTATION_REQUIRE_GL();
  Session s(writeChain(outDir("delete")));
  ASSERT_EQ(s.run(R"(
click "Tree/chain/b" right
click "Tree/chain/b/context/Delete"
expect "Dialog/Delete/dependents" contains "joint 'j2'"
expect "Dialog/Delete/dependents" contains "joint 'j3'"
expect "Dialog/Delete/OK" equals "Delete with dependents"
click "Dialog/Delete/Cancel"
)"), "");
  EXPECT_EQ(s.doc.scene()->top.links.size(), 4u);
  ASSERT_EQ(s.run(R"(
click "Tree/chain/b" right
click "Tree/chain/b/context/Delete"
click "Dialog/Delete/OK"
expect "Tree/chain/b" missing
)"), "");
  EXPECT_EQ(s.doc.scene()->top.links.size(), 3u);
  EXPECT_EQ(s.doc.scene()->top.joints.size(), 1u);
}

TEST(EditorStructure, AModuleFromAFileIsReadOnlyUntilOpened) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("hr120.yaml"));
  auto mass = [&] {
    for (const rs::Link& l : rs::app::editor::findModule(*s.doc.scene(), "base")->links)
      if (l.name == "lower_arm") return l.inertia.mass;
    return -1.0;
  };
  const double before = mass();
  ASSERT_EQ(s.run(R"(
click "Tree/base/lower_arm"
set "Inspector/mass" 150
click "Tree/base/lower_arm" right
expect "Tree/base/lower_arm/context/Open" contains "Open module 'base'"
key escape
)"), "");
  EXPECT_DOUBLE_EQ(mass(), before) << "closed: the field does not take input";
  ASSERT_EQ(s.run(R"(
click "Tree/base" right
click "Tree/base/context/Open"
click "Tree/base/lower_arm"
set "Inspector/mass" 150
)"), "");
  EXPECT_DOUBLE_EQ(mass(), 150);
}

}  // namespace
