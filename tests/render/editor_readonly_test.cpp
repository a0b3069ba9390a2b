// A module included from a file is read-only until its menu's "Open module for editing": every
// editing path (an inspector field, a structure action of the tree's context menu, add link,
// port or joint) refuses alike, saying in the status bar which module holds the element, the
// file it comes from and how to open it, and changes nothing (the document stays clean). Headless
// and scripted; skipped without an OSMesa context.
#include "render_test_util.hpp"

#include "app/editor/document.hpp"
#include "app/editor/editor.hpp"
#include "app/editor/script.hpp"
#include "render/texture_target.hpp"

#include <gtest/gtest.h>

namespace {

using rs::app::editor::Document;
using rs::app::editor::Editor;

std::string scenePath(const std::string& name) { return std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name; }

/// An editor over a document drawing width × height frames into an offscreen target.
struct Session {
  Document doc;
  std::unique_ptr<Editor> editor;
  rs::render::TextureTarget target;
  int width, height;

  explicit Session(const std::string& scene, int w = 1280, int h = 720) : width(w), height(h) {
    EXPECT_TRUE(doc.open(scene)) << (doc.loadErrors().empty() ? "" : doc.loadErrors()[0].str());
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
  /// Runs script text to its end; returns the failure ("" when none).
  std::string run(const std::string& text) {
    rs::app::editor::ScriptRunner runner(rs::app::editor::parseScript(text));
    rs::app::editor::ScriptHost host;
    rs::app::editor::FrameInput input;
    while (runner.next(*editor, input, host)) frame(input);
    return runner.failure();
  }
  /// The mass of link `name` in module `module` of the document's scene.
  double mass(const std::string& module, const std::string& name) const {
    for (const rs::Link& l : rs::app::editor::findModule(*doc.scene(), module)->links)
      if (l.name == name) return l.inertia.mass;
    return -1.0;
  }
};

/// The status bar says the element, its module, the file and how to open the module.
constexpr const char* kSaysReadOnly = R"(
expect "Status" contains "read-only"
expect "Status" contains "included from hr120_base.yaml"
expect "Status" contains "right-click base › Open module for editing"
)";

TEST(EditorReadOnly, AnInspectorEditOfAFileModuleSaysHowToOpenItAndChangesNothing) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("hr120.yaml"));
  const double before = s.mass("base", "lower_arm");
  ASSERT_EQ(s.run(R"(
click "Tree/base/lower_arm"
expect "Inspector/readonly" contains "read-only"
set "Inspector/mass" 152.5
expect "Status" contains "base/lower_arm is in module 'base', read-only"
)" + std::string(kSaysReadOnly)), "");
  EXPECT_DOUBLE_EQ(s.mass("base", "lower_arm"), before) << "the mass is unchanged";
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
  Session s(scenePath("hr120.yaml"));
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
  Session s(scenePath("hr120.yaml"));
  ASSERT_EQ(s.run(R"(
click "Tree/base" right
click "Tree/base/context/Open"
click "Tree/base/lower_arm"
expect "Inspector/readonly" missing
set "Inspector/mass" 152.5
expect "Status" contains "mass"
)"), "");
  EXPECT_DOUBLE_EQ(s.mass("base", "lower_arm"), 152.5);
  EXPECT_TRUE(s.doc.dirty());
  ASSERT_EQ(s.run(R"(
click "Tree/base" right
click "Tree/base/context/AddLink"
frames 2
expect "Dialog/AddLink" exists
)"), "");
}

}  // namespace
