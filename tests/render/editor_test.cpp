// The editor as a designer uses it, headless: scripted clicks, typing, combos and menus run
// frame by frame against an OSMesa context, with the document's state checked after each step
// and frames written to PNG (and one compared with a golden). Skipped without an OSMesa context.
#include "editor_test_util.hpp"

#include "app/editor/document.hpp"
#include "app/editor/editor.hpp"
#include "app/editor/script.hpp"
#include "engine/model/scene_io.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using rs::app::editor::Document;
using rs::test::scenePath;
using rs::test::Session;

/// Where the tests leave their frames (looked at by a person, not compared).
std::string outDir() { return rs::test::outputDir("editor_test"); }

TEST(EditorScript, ParsesCommandsAndRejectsUnknownOnesWithTheLine) {
  const auto cmds = rs::app::editor::parseScript("# c\nclick \"Tree/a b\"\n\nset \"Inspector/mass\" 1.5\n");
  ASSERT_EQ(cmds.size(), 2u);
  EXPECT_EQ(cmds[0].args[0], "Tree/a b");
  EXPECT_EQ(cmds[1].line, 4);
  try {
    rs::app::editor::parseScript("frames 1\nfly away\n", "s.txt");
    FAIL() << "an unknown verb must be refused";
  } catch (const rs::app::editor::ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("s.txt:2"), std::string::npos) << e.what();
  }
}

TEST(EditorDocument, UndoRedoRestoreTheSceneAndTheCleanState) {
  Document doc;
  ASSERT_TRUE(doc.open(scenePath("hr120.yaml")));
  EXPECT_FALSE(doc.dirty());
  const double before = rs::app::editor::findModule(*doc.scene(), "base")->links[2].inertia.mass;
  EXPECT_EQ(doc.edit("mass", [](rs::Scene& s) { rs::app::editor::findModule(s, "base")->links[2].inertia.mass = 7; }), "");
  EXPECT_TRUE(doc.dirty());
  EXPECT_DOUBLE_EQ(rs::app::editor::findModule(*doc.scene(), "base")->links[2].inertia.mass, 7);
  ASSERT_TRUE(doc.undo());
  EXPECT_DOUBLE_EQ(rs::app::editor::findModule(*doc.scene(), "base")->links[2].inertia.mass, before);
  EXPECT_FALSE(doc.dirty()) << "undoing back to the saved state leaves nothing unsaved";
  ASSERT_TRUE(doc.redo());
  EXPECT_DOUBLE_EQ(rs::app::editor::findModule(*doc.scene(), "base")->links[2].inertia.mass, 7);
  // A failing edit changes nothing.
  EXPECT_NE(doc.edit("bad", [](rs::Scene&) { throw std::runtime_error("no"); }), "");
  EXPECT_EQ(doc.undoLabel(), "mass");
}

TEST(EditorDocument, SaveAsWritesAFileThatLoadsWithTheEdit) {
  const fs::path dir = rs::test::freshDir("editor_test", "save_as");
  Document doc;
  ASSERT_TRUE(doc.open(scenePath("hr120.yaml")));
  doc.edit("mass", [](rs::Scene& s) {
    for (rs::Link& l : rs::app::editor::findModule(s, "base")->links)
      if (l.name == "lower_arm") l.inertia.mass = 152.5;
  });
  const std::string path = (dir / "hr120.yaml").string();
  EXPECT_EQ(doc.saveAs(path), "");
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.path(), path);
  const rs::Scene again = rs::loadScene(path);
  for (const rs::Link& l : rs::app::editor::findModule(again, "base")->links) {
    if (l.name == "lower_arm") {
      EXPECT_DOUBLE_EQ(l.inertia.mass, 152.5);
    }
  }
  // Saving into a directory that does not exist fails and says why; the document stays dirty-free.
  EXPECT_NE(doc.saveAs((dir / "no/such/dir/x.yaml").string()), "");
  EXPECT_EQ(doc.path(), path);
}

TEST(EditorDocument, AutosaveIsOfferedForRecoveryAndDiscarded) {
  const fs::path dir = rs::test::freshDir("editor_test", "autosave");
  rs::test::copyScenes(dir.string(), {"fourbar.yaml"});
  Document doc;
  ASSERT_TRUE(doc.open((dir / "fourbar.yaml").string())) << (doc.loadErrors().empty() ? "" : doc.loadErrors()[0].str());
  EXPECT_FALSE(doc.hasRecoverableAutosave());
  doc.edit("level", [](rs::Scene& s) { s.top.level = rs::Level::Low; });
  EXPECT_EQ(doc.autosave(), "");
  EXPECT_TRUE(fs::exists(Document::autosavePath(doc.path())));
  // As after a crash: a new session finds it, recovers it as an undoable, unsaved edit.
  Document next;
  ASSERT_TRUE(next.open((dir / "fourbar.yaml").string()));
  ASSERT_TRUE(next.hasRecoverableAutosave());
  EXPECT_EQ(next.recoverAutosave(), "");
  EXPECT_TRUE(next.dirty());
  EXPECT_EQ(next.scene()->top.level, rs::Level::Low);
  next.discardAutosave();
  EXPECT_FALSE(fs::exists(Document::autosavePath(next.path())));
}

TEST(Editor, OpenSelectLinkChangeMassUndoRedo) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("hr120.yaml"));
  const double before = s.link("base", "lower_arm").inertia.mass;
  ASSERT_EQ(s.run(R"(
click "Tree/base" right
click "Tree/base/context/Open"
click "Tree/base/lower_arm"
expect "Inspector/title" equals "base/lower_arm"
)"), "");
  EXPECT_EQ(s.editor->selectedLink(), "base/lower_arm");
  ASSERT_EQ(s.run("set \"Inspector/mass\" 152.5\nscreenshot " + outDir() + "/mass_changed.png\n"), "");
  EXPECT_DOUBLE_EQ(s.link("base", "lower_arm").inertia.mass, 152.5);
  EXPECT_TRUE(s.doc.dirty());
  EXPECT_NE(s.editor->status().find("152.5"), std::string::npos) << s.editor->status();
  ASSERT_EQ(s.run("key ctrl+z\nexpect \"Inspector/mass\" equals \"" + std::to_string(int(before)) + "\"\n"), "");
  EXPECT_DOUBLE_EQ(s.link("base", "lower_arm").inertia.mass, before);
  EXPECT_FALSE(s.doc.dirty());
  ASSERT_EQ(s.run("menu \"Edit/Redo\"\nexpect \"Inspector/mass\" equals \"152.5\"\n"), "");
  EXPECT_DOUBLE_EQ(s.link("base", "lower_arm").inertia.mass, 152.5);
}

TEST(Editor, ANegativeMassIsRefusedWithTheReasonShown) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("hr120.yaml"));
  const double before = s.link("base", "lower_arm").inertia.mass;
  ASSERT_EQ(s.run(R"(
click "Tree/base" right
click "Tree/base/context/Open"
click "Tree/base/lower_arm"
set "Inspector/mass" -5
expect "Inspector/mass/error" contains "mass must be positive"
expect "Status" contains "not applied"
)"), "");
  EXPECT_DOUBLE_EQ(s.link("base", "lower_arm").inertia.mass, before);
  EXPECT_FALSE(s.doc.canUndo()) << "a refused value makes no edit";
}

TEST(Editor, WristAtTheLowLevelShowsItsGearTrainColouredByLevel) {
  RSTATION_REQUIRE_LLVMPIPE();
  Session s(scenePath("hr120.yaml"), {.width = 960, .height = 600});
  ASSERT_EQ(s.doc.compiled()->model.ngear, 0);
  ASSERT_EQ(s.run("combo \"Tree/wrist/level\" low\nexpect \"Tree/wrist/level\" equals \"low\"\n"), "");
  EXPECT_EQ(rs::app::editor::findModule(*s.doc.scene(), "wrist")->level, rs::Level::Low);
  const rs::Model& model = s.doc.compiled()->model;
  EXPECT_GT(model.ngear, 0) << "the wrist's gear meshes are constraints at the low level";
  EXPECT_NE(std::find(model.link_name.begin(), model.link_name.end(), "wrist/C4"), model.link_name.end())
      << "the wrist's gear bodies are bodies of their own";
  EXPECT_EQ(s.editor->selectedLink(), "") << "picking a level does not select the module's row";
  rs::render::Image frame = s.target.read();
  rs::render::writePng(frame, outDir() + "/wrist_low.png");
  // The menu bar's right end shows the scene's path, which is where the checkout is: painted over
  // in the menu bar's own colour before the comparison, so that the golden holds in any checkout.
  const std::uint8_t* bar = frame.at(290, 2);
  const std::array<std::uint8_t, 4> bar_colour{bar[0], bar[1], bar[2], bar[3]};
  for (int y = 0; y < 20; ++y)
    for (int x = 290; x < frame.width; ++x) std::copy(bar_colour.begin(), bar_colour.end(), frame.at(x, y));
  if (fs::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")) {  // goldens are made with it
    const rs::test::SnapshotResult r = rs::test::checkGolden("editor_hr120_wrist_low", frame);
    EXPECT_TRUE(r.passed) << r.message;
  }
  ASSERT_EQ(s.run("key ctrl+z\n"), "");
  EXPECT_EQ(s.doc.compiled()->model.ngear, 0);
}

TEST(Editor, RunningDynamicsGivesATorquePlotPerLevel) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("hr120.yaml"));
  ASSERT_EQ(s.run(R"(
combo "Tree/wrist/level" low
menu "Analyse/Dynamics"
wait
expect "Plots" contains "6 panels"
expect "Status" contains "4 level settings"
)"), "");
  EXPECT_EQ(s.editor->plotPanels(), 6);
  rs::render::writePng(s.target.read(), outDir() + "/dynamics.png");
}

TEST(Editor, ABadFileOpensWithItsErrorsListedAndNothingLost) {
  RSTATION_REQUIRE_GL();
  const fs::path bad = fs::path(outDir()) / "bad.yaml";
  const std::string text = "module: bad\nground: world\nlinks:\n  - name: world\n  - name: arm\n    mass: -3\n"
                           "joints:\n  - {name: j, type: revolute, parent: world, child: nowhere}\n";
  { std::ofstream(bad) << text; }
  Session s(bad.string());
  EXPECT_FALSE(s.doc.hasScene());
  ASSERT_FALSE(s.doc.loadErrors().empty());
  ASSERT_EQ(s.run(R"(
expect "Errors/0" contains "bad.yaml:"
expect "Status" contains "cannot open"
expect "Tree/empty" exists
)"), "");
  rs::render::writePng(s.target.read(), outDir() + "/bad_file.png");
  std::ifstream in(bad);
  const std::string after((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(after, text) << "the file is left as it was";
  // The editor goes on: a good file opens from the File menu.
  ASSERT_EQ(s.run("menu \"File/Open\"\nset \"Dialog/path\" \"" + scenePath("hr120.yaml") +
                  "\"\nexpect \"Status\" contains \"opened\"\n"), "");
  EXPECT_TRUE(s.doc.hasScene());
}

TEST(Editor, UnsavedChangesArePromptedBeforeQuitting) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("hr120.yaml"));
  ASSERT_EQ(s.run("click \"Tree/base\" right\nclick \"Tree/base/context/Open\"\nclick \"Tree/base/lower_arm\"\nset \"Inspector/mass\" 151\nquit\nexpect \"Prompt/message\" exists\n"), "");
  EXPECT_FALSE(s.editor->quitConfirmed());
  ASSERT_EQ(s.run("click \"Prompt/Cancel\"\nframes 1\n"), "");
  EXPECT_FALSE(s.editor->quitConfirmed());
  EXPECT_TRUE(s.doc.dirty());
  ASSERT_EQ(s.run("quit\nclick \"Prompt/Discard\"\nframes 1\n"), "");
  EXPECT_TRUE(s.editor->quitConfirmed());
}

TEST(Editor, PickingInTheViewportSelectsTheLinkUnderThePointer) {
  RSTATION_REQUIRE_GL();
  Session s(scenePath("puma560.yaml"));
  // Orbit, zoom and pan move the camera; a click on the robot's middle then picks a link.
  ASSERT_EQ(s.run("drag \"Viewport\" 40 0\nscroll \"Viewport\" 1\nmenu \"View/Iso\"\nframes 1\n"), "");
  std::string picked;
  for (float fy : {0.5f, 0.45f, 0.55f, 0.4f, 0.6f}) {
    ASSERT_EQ(s.run("click \"Viewport\" at 0.5 " + std::to_string(fy) + "\nframes 1\n"), "");
    picked = s.editor->selectedLink();
    if (!picked.empty()) break;
  }
  EXPECT_FALSE(picked.empty()) << "no link under the viewport's centre line";
  EXPECT_NE(s.editor->status().find("picked"), std::string::npos) << s.editor->status();
}

TEST(EditCommand, HeadlessScriptWritesTheFrame) {
  RSTATION_REQUIRE_GL();
  const std::string script = outDir() + "/cli_script.txt";
  {
    std::ofstream(script) << "click \"Tree/base\" right\nclick \"Tree/base/context/Open\"\nclick \"Tree/base/lower_arm\"\nset \"Inspector/mass\" 152.5\n"
                             "expect \"Status\" contains \"152.5\"\nkey ctrl+z\n";
  }
  const std::string png = outDir() + "/cli_frame.png";
  fs::remove(png);
  const std::string cmd = std::string(RSTATION_BINARY_DIR) + "/app/rstation edit " + scenePath("hr120.yaml") +
                          " --headless --script " + script + " --screenshot " + png + " --size 960x600 > " + outDir() +
                          "/cli_out.txt 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ASSERT_TRUE(fs::exists(png));
  const rs::render::Image img = rs::render::readPng(png);
  EXPECT_EQ(img.width, 960);
  EXPECT_EQ(img.height, 600);
  // A failing expectation fails the command with the script's line.
  { std::ofstream(script) << "expect \"Status\" contains \"no such words\"\n"; }
  EXPECT_NE(std::system(cmd.c_str()), 0);
}

TEST(EditCommand, SettingTheLevelOfAModuleTheSceneLacksIsBadUsageNamingIt) {
  RSTATION_REQUIRE_GL();
  const std::string log = outDir() + "/cli_bad_set.txt";
  const std::string cmd = std::string(RSTATION_BINARY_DIR) + "/app/rstation edit " + scenePath("hr120.yaml") +
                          " --headless --set elbow=low > " + log + " 2>&1";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2) << cmd;
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("no module 'elbow'"), std::string::npos) << text;
}

}  // namespace
