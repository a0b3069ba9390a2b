// A module included from a file is read-only until its menu's "Open module for editing": every
// editing path (an inspector field, a structure action of the tree's context menu, add link,
// port or joint) refuses alike, saying in the status bar which module holds the element, the
// file it comes from and how to open it, and changes nothing (the document stays clean). Headless
// and scripted; skipped without an OSMesa context.
#include "editor_test_util.hpp"

#include "app/editor/document.hpp"
#include "app/editor/editor.hpp"

#include <gtest/gtest.h>

namespace {

using rs::test::scenePath;
using rs::test::Session;

/// The scene is expected to open in every test here.
constexpr rs::test::SessionOptions kLoads{.expect_loads = true};

/// The status bar says the element, its module, the file and how to open the module.
constexpr const char* kSaysReadOnly = R"(
expect "Status" contains "read-only"
expect "Status" contains "included from hr120_base.yaml"
expect "Status" contains "right-click base › Open module for editing"
)";

TEST(EditorReadOnly, AnInspectorEditOfAFileModuleSaysHowToOpenItAndChangesNothing) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("hr120.yaml"), kLoads);
  const double before = s.link("base", "lower_arm").inertia.mass;
  ASSERT_EQ(s.run(R"(
click "Tree/base/lower_arm"
expect "Inspector/readonly" contains "read-only"
set "Inspector/mass" 152.5
expect "Status" contains "base/lower_arm is in module 'base', read-only"
)" + std::string(kSaysReadOnly)), "");
  EXPECT_DOUBLE_EQ(s.link("base", "lower_arm").inertia.mass, before) << "the mass is unchanged";
  EXPECT_FALSE(s.doc.dirty());
  EXPECT_FALSE(s.doc.canUndo());
  // The hint beside the fields is wrapped inside the inspector, not cut off at its edge.
  const rs::app::editor::WidgetInfo* hint = s.editor->widget("Inspector/readonly");
  const rs::app::editor::WidgetInfo* title = s.editor->widget("Inspector/title");
  ASSERT_TRUE(hint && title);
  EXPECT_LE(hint->x1, float(s.width)) << "within the display";
  EXPECT_GT(hint->y1 - hint->y0, 1.5f * (title->y1 - title->y0)) << "on more than one line";
}

TEST(EditorReadOnly, StructureActionsInAFileModuleRefuseTheSameWay) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("hr120.yaml"), kLoads);
  const std::size_t links = rs::app::editor::findModule(*s.doc.scene(), "base")->links.size();
  // Add link… into the module itself.
  ASSERT_EQ(s.run(R"(
click "Tree/base" right
click "Tree/base/context/AddLink"
frames 2
expect "Dialog/AddLink" missing
expect "Status" contains "module 'base' is read-only"
)" + std::string(kSaysReadOnly)), "");
  // Add port…, Add joint from this link…, Rename… on a link inside it.
  for (const char* action : {"AddPort", "AddJoint", "Rename", "Delete"}) {
    ASSERT_EQ(s.run(std::string(R"(
click "Tree/base/lower_arm" right
expect "Tree/base/lower_arm/context/readonly" contains "base/lower_arm is in module 'base', read-only"
click "Tree/base/lower_arm/context/)") + action + R"("
frames 2
expect "Dialog/)" + action + R"(" missing
expect "Status" contains "base/lower_arm is in module 'base', read-only"
)" + kSaysReadOnly), "") << action;
  }
  EXPECT_EQ(rs::app::editor::findModule(*s.doc.scene(), "base")->links.size(), links);
  EXPECT_FALSE(s.doc.dirty());
  EXPECT_FALSE(s.doc.canUndo());
}

TEST(EditorReadOnly, OpenedForEditingTheSameEditsApply) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("hr120.yaml"), kLoads);
  ASSERT_EQ(s.run(R"(
click "Tree/base" right
click "Tree/base/context/Open"
click "Tree/base/lower_arm"
expect "Inspector/readonly" missing
set "Inspector/mass" 152.5
expect "Status" contains "mass"
)"), "");
  EXPECT_DOUBLE_EQ(s.link("base", "lower_arm").inertia.mass, 152.5);
  EXPECT_TRUE(s.doc.dirty());
  ASSERT_EQ(s.run(R"(
click "Tree/base" right
click "Tree/base/context/AddLink"
frames 2
expect "Dialog/AddLink" exists
)"), "");
}

}  // namespace
