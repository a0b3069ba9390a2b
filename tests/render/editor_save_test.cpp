// Saving from the editor, headless and scripted on copies of the shipped HR120 files: the
// save dialog lists the files a save writes, and Save As after editing an included module
// writes the module to a new file unless told to overwrite it, so the scene that was opened
// stays as it was. Skipped without an OSMesa context.
#include "editor_test_util.hpp"

#include "app/editor/document.hpp"
#include "engine/model/scene_io.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <map>
#include <string>

namespace {

namespace fs = std::filesystem;
using rs::test::readText;
using rs::test::Session;

/// A fresh copy of scenes/hr120*.yaml and scenes/motions/ for one test, with each file's
/// bytes, inode and modification time as copied.
struct Hr120Copy {
  explicit Hr120Copy(const std::string& test) {
    dir = rs::test::freshDir("editor_save_test", test);
    fs::create_directories(dir + "/motions");
    rs::test::copyScenes(dir, {"hr120.yaml", "hr120_base.yaml", "hr120_wrist.yaml"});
    for (const auto& e : fs::directory_iterator(rs::test::scenePath("motions"))) fs::copy_file(e.path(), path("motions/" + e.path().filename().string()));
    for (const char* f : {"hr120.yaml", "hr120_base.yaml", "hr120_wrist.yaml", "motions/hr120_pick.yaml"}) {
      struct stat st {};
      ::stat(path(f).c_str(), &st);
      before[f] = {readText(path(f)), st};
    }
  }
  std::string path(const std::string& f) const { return dir + "/" + f; }
  /// True when `f` has its old bytes and was not written (same inode and modification time).
  bool untouched(const std::string& f) {
    struct stat st {};
    ::stat(path(f).c_str(), &st);
    const struct stat& b = before[f].second;
    return readText(path(f)) == before[f].first && st.st_ino == b.st_ino && st.st_mtim.tv_sec == b.st_mtim.tv_sec &&
           st.st_mtim.tv_nsec == b.st_mtim.tv_nsec;
  }
  std::string dir;
  std::map<std::string, std::pair<std::string, struct stat>> before;
};

/// The mass of the link base/lower_arm in `s`.
double lowerArmMass(const rs::Scene& s) { return rs::test::findLink(s, "base", "lower_arm").inertia.mass; }

// The reported case: open the module base for editing, set the lower arm's mass, Save As.
const char* const kEditMass =
    "click \"Tree/base\" right\nclick \"Tree/base/context/Open\"\nclick \"Tree/base/lower_arm\"\n"
    "set \"Inspector/mass\" 152.5\n";

TEST(EditorSave, SaveAsAfterEditingTheBaseWritesANewBaseFileAndLeavesTheOpenedSceneAsItWas) {
  RSTATION_REQUIRE_GL();
  Hr120Copy c("save_as_new_module_file");
  Session s(c.path("hr120.yaml"));
  const std::string mine = c.path("hr120_mine.yaml");
  ASSERT_EQ(s.run(std::string(kEditMass) + "menu \"File/Save As\"\nset \"Dialog/path\" \"" + mine +
                  "\"\n"
                  "expect \"Dialog/SaveFiles/list\" contains \"new      " + mine + "\"\n"
                  "expect \"Dialog/SaveFiles/list\" contains \"hr120_mine_base.yaml\"\n"
                  "expect \"Dialog/SaveFiles/module/base/saveas\" equals \"on\"\n"
                  "expect \"Dialog/SaveFiles/module/base/file\" equals \"" + c.path("hr120_mine_base.yaml") + "\"\n"
                  "click \"Dialog/SaveFiles/OK\"\nexpect \"Status\" contains \"saved\"\n"),
            "");
  for (const char* f : {"hr120.yaml", "hr120_base.yaml", "hr120_wrist.yaml", "motions/hr120_pick.yaml"})
    EXPECT_TRUE(c.untouched(f)) << f << " was written";
  ASSERT_TRUE(fs::exists(c.path("hr120_mine_base.yaml")));
  const rs::Scene mine_scene = rs::loadScene(mine);
  EXPECT_EQ(lowerArmMass(mine_scene), 152.5);
  EXPECT_EQ(rs::app::editor::findModule(mine_scene, "base")->file, "hr120_mine_base.yaml");
  EXPECT_EQ(lowerArmMass(rs::loadScene(c.path("hr120.yaml"))), 150.0);
  // The new base file keeps the original's comments (the parameter sources).
  EXPECT_EQ(readText(c.path("hr120_mine_base.yaml")).size(), c.before["hr120_base.yaml"].first.size());
  // The document now names the new files: another edit (the new document's module opened for
  // editing again) and a plain save go there.
  EXPECT_EQ(s.doc.path(), mine);
  EXPECT_EQ(rs::app::editor::findModule(*s.doc.scene(), "base")->source_path, c.path("hr120_mine_base.yaml"));
  ASSERT_EQ(s.run("click \"Tree/base\" right\nclick \"Tree/base/context/Open\"\nclick \"Tree/base/lower_arm\"\n"
                  "set \"Inspector/mass\" 153\nkey ctrl+s\nexpect \"Dialog/SaveFiles/list\" contains \"changed  " +
                  c.path("hr120_mine_base.yaml") + "\"\nclick \"Dialog/SaveFiles/OK\"\nexpect \"Status\" contains \"saved\"\n"),
            "");
  EXPECT_EQ(lowerArmMass(rs::loadScene(mine)), 153.0);
  EXPECT_TRUE(c.untouched("hr120_base.yaml"));
}

TEST(EditorSave, SaveAsWithOverwriteChosenRewritesOnlyTheMassLineOfTheOriginalModuleFile) {
  RSTATION_REQUIRE_GL();
  Hr120Copy c("save_as_overwrite");
  Session s(c.path("hr120.yaml"));
  const std::string mine = c.path("hr120_mine.yaml");
  ASSERT_EQ(s.run(std::string(kEditMass) + "menu \"File/Save As\"\nset \"Dialog/path\" \"" + mine +
                  "\"\nclick \"Dialog/SaveFiles/module/base/overwrite\"\n"
                  "expect \"Dialog/SaveFiles/module/base/overwrite\" equals \"on\"\n"
                  "expect \"Dialog/SaveFiles/list\" contains \"changed  " + c.path("hr120_base.yaml") + "\"\n"
                  "click \"Dialog/SaveFiles/OK\"\nexpect \"Status\" contains \"saved\"\n"),
            "");
  EXPECT_TRUE(c.untouched("hr120.yaml"));
  EXPECT_TRUE(c.untouched("hr120_wrist.yaml"));
  EXPECT_FALSE(fs::exists(c.path("hr120_mine_base.yaml")));
  std::string expected = c.before["hr120_base.yaml"].first;
  expected.replace(expected.find("    mass: 150.0"), 15, "    mass: 152.5");
  EXPECT_EQ(readText(c.path("hr120_base.yaml")), expected);
  EXPECT_EQ(lowerArmMass(rs::loadScene(mine)), 152.5);
}

TEST(EditorSave, CancellingTheSaveDialogWritesNothing) {
  RSTATION_REQUIRE_GL();
  Hr120Copy c("cancel");
  Session s(c.path("hr120.yaml"));
  ASSERT_EQ(s.run(std::string(kEditMass) + "key ctrl+s\nexpect \"Dialog/SaveFiles/list\" contains \"changed  " +
                  c.path("hr120_base.yaml") + "\"\nclick \"Dialog/SaveFiles/Cancel\"\nexpect \"Status\" contains \"nothing written\"\n"),
            "");
  for (const char* f : {"hr120.yaml", "hr120_base.yaml", "hr120_wrist.yaml"}) EXPECT_TRUE(c.untouched(f)) << f;
  EXPECT_TRUE(s.doc.dirty());
}

TEST(EditorSave, AFailedSaveAsLeavesEveryFileAsItWasAndTheDocumentUnsaved) {
  RSTATION_REQUIRE_GL();
  Hr120Copy c("failed");
  Session s(c.path("hr120.yaml"));
  const std::string mine = c.path("hr120_mine.yaml");
  ASSERT_EQ(s.run(std::string(kEditMass) + "menu \"File/Save As\"\nset \"Dialog/path\" \"" + mine +
                  "\"\nset \"Dialog/SaveFiles/module/base/file\" \"" + c.path("no/such/dir/base.yaml") +
                  "\"\nclick \"Dialog/SaveFiles/OK\"\nexpect \"Status\" contains \"save failed\"\n"),
            "");
  EXPECT_FALSE(fs::exists(mine));
  for (const char* f : {"hr120.yaml", "hr120_base.yaml", "hr120_wrist.yaml"}) EXPECT_TRUE(c.untouched(f)) << f;
  EXPECT_TRUE(s.doc.dirty());
  EXPECT_EQ(s.doc.path(), c.path("hr120.yaml"));
}

}  // namespace
