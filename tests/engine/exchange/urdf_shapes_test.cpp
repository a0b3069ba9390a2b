// Every <visual> and <collision> of a URDF link arrives in the scene with its origin (meshes
// and box, cylinder, sphere primitives), survives the scene file and URDF export → import, and
// the flange chosen at import is the end of the arm, not a finger (or the link asked for).
// The robots are small URDFs written for these tests in the shapes of published ones
// (tests/engine/exchange/data/iiwa_like.urdf, panda_like.urdf, kinova_like.urdf).
#include "engine/exchange/urdf_export.hpp"
#include "engine/exchange/urdf_import.hpp"
#include "engine/model/scene_io.hpp"
#include "tests/engine/exchange/exchange_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace rs {
namespace {

const std::string kData = std::string(RSTATION_SOURCE_DIR) + "/tests/engine/exchange/data/";
constexpr double kHalfPi = 1.5707963267948966;

const Link& linkNamed(const Scene& s, const std::string& name) {
  for (const Link& l : s.top.links)
    if (l.name == name) return l;
  throw std::runtime_error("no link " + name);
}

std::string flangeOf(const Scene& s) {
  for (const Gateway& g : s.top.gateways)
    if (g.name == "flange") return g.port;
  return "";
}

std::string importErrors(const std::string& file, const UrdfImportOptions& options) {
  try {
    importUrdf(kData + file, options);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

/// The two lists of shapes are the same shapes, in order, at the same offsets.
void expectSameShapes(const std::vector<MeshRef>& a, const std::vector<MeshRef>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].kind, b[i].kind) << what << " " << i;
    if (a[i].kind == ShapeKind::File) EXPECT_TRUE(std::filesystem::equivalent(a[i].resolved, b[i].resolved)) << what << " " << i;
    EXPECT_EQ(a[i].scale, b[i].scale) << what << " " << i;
    EXPECT_LT((a[i].size - b[i].size).cwiseAbs().maxCoeff(), 1e-15) << what << " " << i;
    EXPECT_TRUE(a[i].offset.isApprox(b[i].offset, 1e-14)) << what << " " << i;
  }
}

TEST(UrdfShapes, IiwaLikeLinkKeepsEveryVisualAtItsOrigin) {
  const Scene s = importUrdf(kData + "iiwa_like.urdf");
  const Link& l4 = linkNamed(s, "link_4");
  ASSERT_EQ(l4.visuals.size(), 3u);  // two meshes and a sphere, as written
  EXPECT_EQ(l4.visuals[0].kind, ShapeKind::File);
  EXPECT_EQ(std::filesystem::path(l4.visuals[0].resolved).filename(), "box.stl");
  EXPECT_EQ(l4.visuals[0].scale, Vec3(0.08, 0.08, 0.15));
  EXPECT_EQ(l4.visuals[1].kind, ShapeKind::File);
  EXPECT_EQ(std::filesystem::path(l4.visuals[1].resolved).filename(), "upper.stl");
  EXPECT_TRUE(l4.visuals[1].offset.p.isApprox(Vec3(0, 0.02, 0.1)));
  EXPECT_TRUE(l4.visuals[1].offset.R.isApprox(rotationFromRpy(Vec3(0, 0, kHalfPi)), 1e-15));
  EXPECT_EQ(l4.visuals[2].kind, ShapeKind::Sphere);
  EXPECT_EQ(l4.visuals[2].size.x(), 0.05);
  EXPECT_TRUE(l4.visuals[2].offset.p.isApprox(Vec3(0, 0, 0.2)));
  // 17 visuals over the robot: 2 on the base, 2 on link_2, 3 on link_4, 1 on each other link and the cover.
  int visuals = 0;
  for (const Link& l : s.top.links) visuals += int(l.visuals.size());
  EXPECT_EQ(visuals, 2 + 2 + 3 + 5 * 1 + 1);
}

TEST(UrdfShapes, CollisionShapesAreKeptApartFromTheVisualsUnlessTheyAreTheSame) {
  const Scene s = importUrdf(kData + "iiwa_like.urdf");
  const Link& l2 = linkNamed(s, "link_2");
  ASSERT_EQ(l2.collisions.size(), 2u);
  EXPECT_EQ(l2.collisions[0].kind, ShapeKind::Box);
  EXPECT_EQ(l2.collisions[0].size, Vec3(0.1, 0.1, 0.25));
  EXPECT_TRUE(l2.collisions[0].offset.p.isApprox(Vec3(0, 0, 0.1)));
  EXPECT_EQ(l2.collisions[1].kind, ShapeKind::Sphere);
  EXPECT_EQ(&l2.collided(), &l2.collisions);
  const Link& base = linkNamed(s, "link_0");
  ASSERT_EQ(base.collisions.size(), 1u);
  EXPECT_EQ(base.collisions[0].kind, ShapeKind::Cylinder);
  EXPECT_EQ(base.collisions[0].size, Vec3(0.12, 0.16, 0));
  // link_1's collision repeats its visual: not stored twice, it collides with its visuals.
  const Link& l1 = linkNamed(s, "link_1");
  EXPECT_TRUE(l1.collisions.empty());
  EXPECT_EQ(&l1.collided(), &l1.visuals);
}

TEST(UrdfShapes, KinovaLikeLinksKeepTheirRingVisuals) {
  const Scene s = importUrdf(kData + "kinova_like.urdf");
  for (const char* name : {"j2_link_base", "j2_link_1", "j2_link_2", "j2_link_3"}) {
    const Link& l = linkNamed(s, name);
    ASSERT_EQ(l.visuals.size(), 2u) << name;
    EXPECT_EQ(l.visuals[1].scale, Vec3(0.09, 0.09, 0.01)) << name;  // the ring
  }
  EXPECT_TRUE(linkNamed(s, "j2_link_2").visuals[1].offset.isApprox(
      poseFromXyzRpy(Vec3(-0.045, -0.045, -0.01), Vec3(3.141592653589793, 0, 0)), 1e-15));
}

TEST(UrdfShapes, EveryShapeSurvivesTheSceneFile) {
  const Scene first = importUrdf(kData + "iiwa_like.urdf");
  const std::string dir = testing::scratchDir("shapes_scene");
  saveScene(first, dir + "/iiwa_like.yaml");
  const Scene second = loadScene(dir + "/iiwa_like.yaml");
  for (const Link& l : first.top.links) {
    const Link& m = linkNamed(second, l.name);
    expectSameShapes(l.visuals, m.visuals, l.name + " visuals");
    expectSameShapes(l.collisions, m.collisions, l.name + " collisions");
  }
  // One shape is written as one map (the format before lists), several as a list.
  std::ifstream in(dir + "/iiwa_like.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("collision:\n"), std::string::npos);
  EXPECT_NE(text.find("sphere: 0.05"), std::string::npos);
  EXPECT_NE(text.find("cylinder: [0.12, 0.16]"), std::string::npos);
}

TEST(UrdfShapes, EveryShapeSurvivesUrdfExportAndImport) {
  const Scene first = importUrdf(kData + "iiwa_like.urdf");
  const FlatGraph g = flatten(first);
  const Model m = compile(g);
  ExportOptions o;
  o.name = first.top.name;
  const std::string dir = testing::scratchDir("shapes_urdf");
  o.output_dir = dir;
  ExportReport report;
  std::ofstream(dir + "/iiwa_like.urdf") << exportUrdf(m, g, o, report);
  const Scene second = importUrdf(dir + "/iiwa_like.urdf");
  for (const Link& l : first.top.links) {
    const Link& back = linkNamed(second, l.name);
    // The URDF frame of a link sits on its joint axis (urdf_export.hpp): offsets move with it.
    const int k = int(std::find(m.link_name.begin(), m.link_name.end(), l.name) - m.link_name.begin());
    ASSERT_LT(k, m.nlinks) << l.name;
    const SE3 F = urdfFrameOf(m, k);
    std::vector<MeshRef> moved = back.visuals, moved_c = back.collisions;
    for (MeshRef& x : moved) x.offset = F * x.offset;
    for (MeshRef& x : moved_c) x.offset = F * x.offset;
    expectSameShapes(l.visuals, moved, l.name + " visuals");
    expectSameShapes(l.collisions, moved_c, l.name + " collisions");
  }
}

TEST(UrdfShapes, ScenePrimitivesAndShapeListsLoadAndBadOnesAreErrorsNamingTheLine) {
  const std::string dir = testing::scratchDir("shapes_yaml");
  const std::string head =
      "module: s\nground: base\nlinks:\n"
      "  - name: base\n"
      "  - name: L1\n"
      "    mass: 1\n    com: [0, 0, 0]\n    inertia: [0.01, 0.01, 0.01, 0, 0, 0]\n";
  const std::string tail =
      "joints:\n  - {name: j1, type: revolute, parent: base, child: L1, axis: [0, 0, 1]}\n";
  std::ofstream(dir + "/good.yaml") << head
      << "    mesh:\n      - {box: [0.1, 0.2, 0.3], xyz: [0, 0, 0.1]}\n      - {cylinder: [0.05, 0.4], rpy_deg: [90, 0, 0]}\n"
      << "    collision: {sphere: 0.2}\n" << tail;
  const Scene s = loadScene(dir + "/good.yaml");
  const Link& l = linkNamed(s, "L1");
  ASSERT_EQ(l.visuals.size(), 2u);
  EXPECT_EQ(l.visuals[0].kind, ShapeKind::Box);
  EXPECT_EQ(l.visuals[0].size, Vec3(0.1, 0.2, 0.3));
  EXPECT_EQ(l.visuals[1].kind, ShapeKind::Cylinder);
  EXPECT_EQ(l.visuals[1].size, Vec3(0.05, 0.4, 0));
  ASSERT_EQ(l.collisions.size(), 1u);
  EXPECT_EQ(l.collisions[0].kind, ShapeKind::Sphere);
  EXPECT_EQ(flatten(s).links[1].collided().size(), 1u);  // flattening copies both lists

  std::ofstream(dir + "/bad.yaml") << head << "    mesh: [{box: [0.1, 0, 0.3]}, {sphere: 1, file: x.stl}]\n" << tail;  // line 9
  try {
    loadScene(dir + "/bad.yaml");
    ADD_FAILURE() << "loaded";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:9:"), std::string::npos) << what;
    EXPECT_NE(what.find("mesh 1 of link 'L1': a box's sizes must be positive"), std::string::npos) << what;
    EXPECT_NE(what.find("mesh 2 of link 'L1' gives more than one of file, box, cylinder, sphere"), std::string::npos) << what;
  }
}

TEST(UrdfFlange, PandaLikeFlangeIsTheHandNotAFinger) {
  UrdfImportNotes notes;
  const Scene s = importUrdf(kData + "panda_like.urdf", {}, &notes);
  EXPECT_EQ(flangeOf(s), "panda_hand");
  EXPECT_EQ(notes.flange, "panda_hand");
  // The fingers end the longest chains; the reason names why the longest one is left out.
  EXPECT_NE(notes.flange_reason.find("not on a gripper"), std::string::npos) << notes.flange_reason;
  EXPECT_NE(notes.flange_reason.find("finger"), std::string::npos) << notes.flange_reason;
}

TEST(UrdfFlange, KinovaLikeFlangeIsTheEndEffectorNotAFingerTip) {
  UrdfImportNotes notes;
  const Scene s = importUrdf(kData + "kinova_like.urdf", {}, &notes);
  EXPECT_EQ(flangeOf(s), "j2_end_effector");
  EXPECT_NE(notes.flange_reason.find("j2_link_finger_tip"), std::string::npos) << notes.flange_reason;
}

TEST(UrdfFlange, AnArmWithoutAGripperKeepsTheEndOfItsLongestChain) {
  UrdfImportNotes notes;
  const Scene s = importUrdf(kData + "iiwa_like.urdf", {}, &notes);
  EXPECT_EQ(flangeOf(s), "link_ee");
  EXPECT_EQ(notes.flange_reason, "the end of the longest chain");
}

TEST(UrdfFlange, TheFlangeAskedForIsUsed) {
  UrdfImportOptions o;
  o.flange = "panda_link4";
  UrdfImportNotes notes;
  const Scene s = importUrdf(kData + "panda_like.urdf", o, &notes);
  EXPECT_EQ(flangeOf(s), "panda_link4");
  EXPECT_EQ(notes.flange_reason, "as asked");
}

TEST(UrdfFlange, AFlangeThatIsNoLinkIsAnErrorWithDidYouMean) {
  UrdfImportOptions o;
  o.flange = "panda_hnd";
  const std::string e = importErrors("panda_like.urdf", o);
  EXPECT_NE(e.find("panda_like.urdf:"), std::string::npos) << e;
  EXPECT_NE(e.find("'panda_hnd', is not a link of this URDF (did you mean 'panda_hand'?)"), std::string::npos) << e;
  o.flange = "panda_link0";
  EXPECT_NE(importErrors("panda_like.urdf", o).find("is the root link"), std::string::npos);
}

}  // namespace
}  // namespace rs
