// Motion files: renaming joints in a file's text changes exactly the names (CSV header columns,
// a profile's `joints:` items) and no other byte; every joint name keeps where it is written, so
// a scene motion naming a joint the scene does not have is refused at its line and column.
#include "engine/model/motion_io.hpp"

#include "engine/model/scene_io.hpp"

#include "../../test_util.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rs {
namespace {

/// A fresh directory for one test, removed at its end.
struct TempDir : test::TempDir {
  TempDir() : test::TempDir("rstation_motion_io_") {}
};

const std::map<std::string, std::string> kUIntoArm{{"base/U", "base/arm/U"}};

TEST(MotionRename, CsvHeaderColumnChangesAndEveryOtherByteStays) {
  const std::string before =
      "# base/U in degrees, base/S in radians\r\n"
      "\n"
      "t, base/S ,base/U_deg,base/Ux\r\n"
      "0, 0, 10, 1\r\n"
      "1, 0.5, 20, 2\r\n";
  const std::string after = renameJointsInMotionText(before, true, kUIntoArm, "m.csv");
  EXPECT_EQ(after,
            "# base/U in degrees, base/S in radians\r\n"
            "\n"
            "t, base/S ,base/arm/U_deg,base/Ux\r\n"
            "0, 0, 10, 1\r\n"
            "1, 0.5, 20, 2\r\n");
  const Motion m = parseMotionText(after, true, "m.csv");
  EXPECT_EQ(m.joints(), (std::vector<std::string>{"base/S", "base/arm/U", "base/Ux"}));
  Eigen::VectorXd q, qd, qdd;
  m.sample(1.0, q, qd, qdd);
  EXPECT_NEAR(q[1], 20 * M_PI / 180, 1e-12);  // the _deg suffix still reads degrees
}

TEST(MotionRename, ProfileJointItemsChangeAndCommentsStay) {
  const std::string before =
      "# base/U: the elbow (the comment keeps its words)\n"
      "joints: [base/S, base/U, \"wrist/B\"]   # three joints\n"
      "start_deg: [0, 0, 0]\n"
      "segments:\n"
      "  - {to_deg: [10, 20, 30], duration: 1.0}   # base/U up\n";
  const std::map<std::string, std::string> renames{{"base/U", "base/arm/U"}, {"wrist/B", "hand/B"}};
  EXPECT_EQ(renameJointsInMotionText(before, false, renames, "p.yaml"),
            "# base/U: the elbow (the comment keeps its words)\n"
            "joints: [base/S, base/arm/U, \"hand/B\"]   # three joints\n"
            "start_deg: [0, 0, 0]\n"
            "segments:\n"
            "  - {to_deg: [10, 20, 30], duration: 1.0}   # base/U up\n");
}

TEST(MotionRename, ProfileBlockListAndANameYamlWouldMisreadUnquoted) {
  const std::string before =
      "joints:\n"
      "  - base/S    # waist\n"
      "  - 'base/U'  # elbow\n"
      "segments: [{to: [1, 2], duration: 1}]\n";
  const std::string after =
      renameJointsInMotionText(before, false, {{"base/S", "base/a: b"}, {"base/U", "arm/U"}}, "p.yaml");
  EXPECT_EQ(after,
            "joints:\n"
            "  - \"base/a: b\"    # waist\n"
            "  - 'arm/U'  # elbow\n"
            "segments: [{to: [1, 2], duration: 1}]\n");
  EXPECT_EQ(parseMotionText(after, false, "p.yaml").joints(), (std::vector<std::string>{"base/a: b", "arm/U"}));
}

TEST(MotionRename, ACsvColumnCannotTakeANameWithAComma) {
  try {
    renameJointsInMotionText("t,base/U\n0,1\n1,2\n", true, {{"base/U", "a,b"}}, "m.csv");
    FAIL() << "a comma in a CSV column name was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.diagnostics().front().mark.line, 1);
    EXPECT_EQ(e.diagnostics().front().mark.column, 3);
    EXPECT_NE(e.diagnostics().front().message.find("comma"), std::string::npos);
  }
}

TEST(MotionJointNames, EachNameKnowsItsLineAndColumn) {
  const std::string profile = "# c\njoints: [a/S,  'a/U']\nsegments: [{to: [1, 2], duration: 1}]\n";
  const Motion p = parseMotionText(profile, false, "p.yaml");
  EXPECT_EQ(p.jointMark(0).line, 2);
  EXPECT_EQ(p.jointMark(0).column, 10);
  EXPECT_EQ(p.jointMark(1).column, 16);  // the opening quote
  EXPECT_EQ(p.jointMark(1).file, "p.yaml");
  const Motion c = parseMotionText("#\nt,  a/S,a/U_deg\n0,1,2\n1,2,3\n", true, "m.csv");
  EXPECT_EQ(c.jointMark(0).line, 2);
  EXPECT_EQ(c.jointMark(0).column, 5);
  EXPECT_EQ(c.jointMark(1).column, 9);
}

/// A scene of one revolute joint `arm/j` (module `arm`) whose motion file names `names`.
std::string sceneWithMotion(const TempDir& dir, const std::string& joints_line) {
  dir.write("arm.yaml", R"(module: arm
links:
  - {name: a, mass: 1, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0], ports: [{name: o, xyz: [0, 0, 0]}]}
  - {name: b, mass: 1, com: [0.5, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}
joints:
  - {name: j, type: revolute, parent: a.o, child: b, axis: [0, 0, 1], limits: {lower_deg: -90, upper_deg: 90, velocity: 1.0}}
gateways:
  - {name: mount, port: a.o}
)");
  dir.write("move.yaml", "# a move\n" + joints_line + "\nstart: [0]\nsegments:\n  - {to: [0.5], duration: 1}\n");
  return dir.write("scene.yaml", R"(module: top
ground: world
links:
  - {name: world, ports: [{name: o, xyz: [0, 0, 0]}]}
joints:
  - {name: fix, type: fixed, parent: world.o, child: arm.mount}
modules:
  - {name: arm, file: arm.yaml}
motions:
  - {name: move, file: move.yaml}
)");
}

TEST(SceneMotion, AJointTheSceneDoesNotHaveIsRefusedAtItsLineWithAHint) {
  TempDir dir;
  const Scene scene = loadScene(sceneWithMotion(dir, "joints: [j]"));
  try {
    loadSceneMotion(scene, "move");
    FAIL() << "a motion naming joint 'j' loaded; the scene has 'arm/j'";
  } catch (const SceneError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const Diagnostic& d = e.diagnostics().front();
    EXPECT_NE(d.mark.file.find("move.yaml"), std::string::npos) << d.str();
    EXPECT_EQ(d.mark.line, 2);
    EXPECT_EQ(d.mark.column, 10);
    EXPECT_EQ(d.element, "motion 'move'");
    EXPECT_NE(d.message.find("no joint 'j'"), std::string::npos) << d.str();
    EXPECT_NE(d.message.find("did you mean 'arm/j'"), std::string::npos) << d.str();
  }
  EXPECT_EQ(loadSceneMotion(loadScene(sceneWithMotion(dir, "joints: [arm/j]")), "").joints().front(), "arm/j");
}

TEST(SceneMotion, EditedTextIsWhatLoads) {
  TempDir dir;
  Scene scene = loadScene(sceneWithMotion(dir, "joints: [j]"));
  scene.motions.front().edited_text = "joints: [arm/j]\nsegments: [{to: [0.25], duration: 2}]\n";
  const Motion m = loadSceneMotion(scene, "move");
  EXPECT_EQ(m.joints().front(), "arm/j");
  EXPECT_DOUBLE_EQ(m.duration(), 2.0);
}

}  // namespace
}  // namespace rs
