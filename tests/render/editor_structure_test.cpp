// Structural editing in the editor as a designer does it, headless: ctrl+click to select,
// right-click for the context menu, the dialogs, undo; the document and the saved file are
// checked after each step. Skipped without an OSMesa context.
#include "editor_test_util.hpp"

#include "app/editor/document.hpp"
#include "engine/model/scene_io.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using rs::test::scenePath;
using rs::test::Session;
using rs::test::writeChain;

/// A fresh directory for one test's files (looked at by a person, not compared).
std::string outDir(const std::string& test) { return rs::test::freshDir("editor_structure_test", test); }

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
