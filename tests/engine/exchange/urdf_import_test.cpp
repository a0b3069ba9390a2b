// URDF import: what a URDF says arrives in the scene (joint kinds, limits, inertias turned
// into link axes, meshes found by package:// and relative paths); import → export → import
// gives the same model; bad input fails naming the file, the line and the element.
#include "engine/exchange/urdf_import.hpp"

#include "engine/exchange/urdf_export.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/rnea.hpp"
#include "tests/engine/exchange/exchange_test_util.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace rs {
namespace {

const std::string kData = std::string(RSTATION_SOURCE_DIR) + "/tests/engine/exchange/data/";

UrdfImportOptions withPackages() {
  UrdfImportOptions o;
  o.search_path = {kData + "meshes"};
  return o;
}

/// The problems a bad URDF raises, joined.
std::string importErrors(const std::string& file, const UrdfImportOptions& options = {}) {
  try {
    importUrdf(kData + file, options);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

ExportOptions framesOf(const Scene& scene, const FlatGraph& graph) {
  ExportOptions o;
  o.name = scene.top.name;
  for (size_t i = 0; i < scene.top.gateways.size(); ++i) o.frames.emplace_back(scene.top.gateways[i].name, graph.modules[0].gateways[i]);
  return o;
}

TEST(UrdfImport, ReadsJointKindsLimitsAndTheRootAsGround) {
  const Scene s = importUrdf(kData + "arm.urdf", withPackages());
  EXPECT_EQ(s.top.name, "arm");
  EXPECT_EQ(s.ground, "base_link");
  const Model m = compile(flatten(s));
  ASSERT_EQ(m.nq, 3);
  EXPECT_EQ(m.q_type[m.findCoordinate("slide")], JointType::Prismatic);
  const int shoulder = m.findCoordinate("shoulder");
  EXPECT_TRUE(std::isinf(m.q_lower[shoulder]));  // continuous
  EXPECT_DOUBLE_EQ(m.q_effort[shoulder], 80.0);
  EXPECT_DOUBLE_EQ(m.q_upper[m.findCoordinate("waist_joint")], 2.9);
  ASSERT_EQ(s.top.gateways.size(), 2u);
  EXPECT_EQ(s.top.gateways[1].port, "tool0");
}

TEST(UrdfImport, TurnsTheInertialFramesTensorIntoLinkAxes) {
  // I_link = R I' Rᵀ keeps the principal moments and the trace.
  const Scene s = importUrdf(kData + "arm.urdf", withPackages());
  const Link& upper = *std::find_if(s.top.links.begin(), s.top.links.end(), [](const Link& l) { return l.name == "upper"; });
  Mat3 I_urdf;
  I_urdf << 0.01, 0.001, 0, 0.001, 0.04, 0.002, 0, 0.002, 0.04;
  EXPECT_NEAR(upper.inertia.I_com.trace(), I_urdf.trace(), 1e-15);
  EXPECT_NEAR(upper.inertia.I_com.determinant(), I_urdf.determinant(), 1e-18);
  EXPECT_GT((upper.inertia.I_com - I_urdf).cwiseAbs().maxCoeff(), 1e-3);  // it was turned
  EXPECT_TRUE(upper.inertia.com.isApprox(Vec3(0.2, 0, 0)));
}

TEST(UrdfImport, FindsPackageAndRelativeMeshes) {
  const Scene s = importUrdf(kData + "arm.urdf", withPackages());
  int meshes = 0;
  for (const Link& l : s.top.links)
    for (const MeshRef& m : l.visuals) {
      ++meshes;
      EXPECT_TRUE(std::filesystem::exists(m.resolved)) << m.resolved;
    }
  EXPECT_EQ(meshes, 2);
}

TEST(UrdfImport, ImportExportImportGivesTheSameModel) {
  const Scene first = importUrdf(kData + "arm.urdf", withPackages());
  const FlatGraph g1 = flatten(first);
  const Model a = compile(g1);
  ExportOptions o = framesOf(first, g1);
  const std::string dir = testing::scratchDir("roundtrip");
  o.output_dir = dir;
  ExportReport report;
  const std::string urdf = exportUrdf(a, g1, o, report);
  std::ofstream(dir + "/arm.urdf") << urdf;
  const Scene second = importUrdf(dir + "/arm.urdf");
  const Model b = compile(flatten(second));
  ASSERT_EQ(a.nlinks, b.nlinks);
  ASSERT_EQ(a.nq, b.nq);
  EXPECT_EQ(a.link_name, b.link_name);
  EXPECT_EQ(a.q_name, b.q_name);
  for (int k = 0; k < a.nlinks; ++k) {
    EXPECT_TRUE(a.link_M[k].isApprox(b.link_M[k], 1e-15)) << a.link_name[k];
    EXPECT_LT((a.link_S[k] - b.link_S[k]).cwiseAbs().maxCoeff(), 1e-15) << a.link_name[k];
    EXPECT_LT((a.link_inertia[k] - b.link_inertia[k]).cwiseAbs().maxCoeff(), 1e-15) << a.link_name[k];
  }
  for (int i = 0; i < a.nq; ++i) {
    EXPECT_EQ(a.q_lower[i], b.q_lower[i]);
    EXPECT_EQ(a.q_upper[i], b.q_upper[i]);
    EXPECT_EQ(a.q_effort[i], b.q_effort[i]);
    EXPECT_EQ(a.q_velocity[i], b.q_velocity[i]);
  }
  int meshes = 0;
  for (const Link& l : second.top.links) meshes += static_cast<int>(l.visuals.size());
  EXPECT_EQ(meshes, 2);
}

/// Exports a scene to URDF, imports it again and compares torques and the tool pose.
void expectSameDynamicsThroughUrdf(const std::string& scene, const std::string& tool_in_urdf) {
  // Link frames move onto the joint axes in URDF (urdf_export.hpp); the dynamics may not.
  const auto c = testing::compileAt(scene, Level::High);
  const std::string dir = testing::scratchDir("roundtrip_" + scene);
  ExportReport report;
  std::ofstream(dir + "/robot.urdf") << exportUrdf(c.model, c.graph, c.options, report);
  UrdfImportOptions published;
  published.unphysical_inertia_is_warning = true;  // the PUMA's published L1 and L3
  const Scene back = importUrdf(dir + "/robot.urdf", published);
  const Model m = compile(flatten(back));
  ASSERT_EQ(m.nq, c.model.nq);
  Data d1(c.model), d2(m);
  std::uint64_t rng = 3;
  const int f1 = c.model.findFrame(c.options.frames.back().second);
  const int f2 = m.findFrame(tool_in_urdf);
  ASSERT_GE(f2, 0);
  for (int trial = 0; trial < 100; ++trial) {
    VecX q(m.nq);
    randomConfiguration(c.model, rng, q);
    const VecX qd = testing::randomVector(m.nq, rng, 2.0), qdd = testing::randomVector(m.nq, rng, 5.0);
    rnea(c.model, d1, q, qd, qdd);
    rnea(m, d2, q, qd, qdd);
    EXPECT_LT((d1.tau - d2.tau).cwiseAbs().maxCoeff(), 1e-10 * d1.tau.cwiseAbs().maxCoeff());
    forwardKinematics(c.model, d1, q);
    forwardKinematics(m, d2, q);
    EXPECT_TRUE(framePose(c.model, d1, f1).isApprox(framePose(m, d2, f2), 1e-12));
  }
}

TEST(UrdfImport, Hr120ExportedAndImportedAgainHasTheSameTorquesAndToolPose) {
  expectSameDynamicsThroughUrdf("hr120.yaml", "tool");
}
TEST(UrdfImport, PumaExportedAndImportedAgainHasTheSameTorquesAndToolPose) {
  expectSameDynamicsThroughUrdf("puma560.yaml", "L6");  // the flange is L6's origin
}

// ---- mimic joints: a belt between pulleys on the two child links (urdf_import.hpp)

/// A two-finger gripper on a turning wrist: `right` mimics `left` (q_r = k q_l + c). The
/// fingers' axes are +z and `right_axis` in the palm, 0.06 m apart; line 16 is the <mimic>.
std::string gripperUrdf(double k, double c, const std::string& right_axis = "0 0 1", const std::string& leader = "left",
                        const std::string& right_parent = "palm") {
  std::ostringstream u;
  u.precision(17);
  u << "<robot name=\"gripper\">\n"                                                           // 1
       "  <link name=\"base\"/><link name=\"palm\"/><link name=\"finger_l\"/><link name=\"finger_r\"/>\n"
       "  <joint name=\"wrist\" type=\"continuous\">\n"                                         // 3
       "    <parent link=\"base\"/><child link=\"palm\"/><axis xyz=\"1 0 0\"/>\n"
       "    <origin xyz=\"0 0 0.1\" rpy=\"0.1 0.2 0.3\"/>\n"
       "  </joint>\n"
       "  <joint name=\"left\" type=\"revolute\">\n"                                            // 7
       "    <parent link=\"palm\"/><child link=\"finger_l\"/><axis xyz=\"0 0 1\"/>\n"
       "    <origin xyz=\"0 0.03 0.05\" rpy=\"0 0 0\"/>\n"
       "    <limit lower=\"-3\" upper=\"3\" effort=\"5\" velocity=\"2\"/>\n"
       "  </joint>\n"
       "  <joint name=\"right\" type=\"revolute\">\n"                                           // 12
       "    <parent link=\"" << right_parent << "\"/><child link=\"finger_r\"/><axis xyz=\"" << right_axis << "\"/>\n"
       "    <origin xyz=\"0.01 -0.03 0.05\" rpy=\"0 0 0.4\"/>\n"
       "    <limit lower=\"-3\" upper=\"3\" effort=\"5\" velocity=\"2\"/>\n"
       "    <mimic joint=\"" << leader << "\" multiplier=\"" << k << "\" offset=\"" << c << "\"/>\n"  // 16
       "  </joint>\n"
       "</robot>\n";
  return u.str();
}

/// Writes `text` to a scratch file and imports it.
Scene importText(const std::string& name, const std::string& text) {
  const std::string path = testing::scratchDir("mimic") + "/" + name + ".urdf";
  std::ofstream(path) << text;
  return importUrdf(path);
}

struct MimicCase {
  double k, c;
  std::string right_axis;
};
const MimicCase kMimicCases[] = {{2.0, 0.0, "0 0 1"}, {-0.5, 0.0, "0 0 1"}, {2.0, 0.3, "0 0 -1"}, {-0.5, -0.2, "0 0 -1"}};

std::string caseName(const MimicCase& mc) {
  std::ostringstream s;
  s << "k " << mc.k << ", c " << mc.c << ", right axis " << mc.right_axis;
  return s.str();
}

TEST(UrdfImportMimic, AMimicJointIsABeltThatTakesAwayOneDegreeOfFreedom) {
  for (const MimicCase& mc : kMimicCases) {
    SCOPED_TRACE(caseName(mc));
    const Scene s = importText("dof", gripperUrdf(mc.k, mc.c, mc.right_axis));
    ASSERT_EQ(s.top.meshes.size(), 1u);
    EXPECT_EQ(s.top.meshes[0].type, MeshType::Belt);
    EXPECT_EQ(s.top.meshes[0].mark.line, 16);
    const Model m = compile(flatten(s));
    EXPECT_EQ(m.nq, 3);
    EXPECT_EQ(m.dof, 2);  // wrist and left; right follows the belt
    ASSERT_EQ(m.ngear, 1);
    EXPECT_EQ(m.independent, (std::vector<int>{m.findCoordinate("wrist"), m.findCoordinate("left")}));
    EXPECT_EQ(m.dependent, (std::vector<int>{m.findCoordinate("right")}));
    EXPECT_EQ(m.actuated, Actuated::Exact);
    // The same scene above the low level: the belt is absent and the follower is driven again.
    LevelOverrides high{{"gripper", Level::High}};
    EXPECT_EQ(compile(flatten(s, high)).dof, 3);
  }
}

TEST(UrdfImportMimic, TheFollowerTurnsKTimesTheLeaderPlusTheOffset) {
  // Forward kinematics of the imported scene: with the leader at q the follower is at k q + c,
  // and the follower's finger sits where the URDF's numbers put it: palm · origin · Rot(axis, k q + c).
  for (const MimicCase& mc : kMimicCases) {
    SCOPED_TRACE(caseName(mc));
    const Scene s = importText("fk", gripperUrdf(mc.k, mc.c, mc.right_axis));
    const Model m = compile(flatten(s));
    Data d(m);
    const int wrist = m.findCoordinate("wrist"), left = m.findCoordinate("left"), right = m.findCoordinate("right");
    const Vec3 axis = mc.right_axis == "0 0 1" ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ());
    const SE3 origin = poseFromXyzRpy(Vec3(0.01, -0.03, 0.05), Vec3(0, 0, 0.4));
    for (double q : {-1.3, -0.4, 0.0, 0.25, 0.9, 1.7}) {
      VecX x = m.q_init;
      x[wrist] = 0.7;
      x[left] = q;
      x[right] = 0.0;  // the loop solver finds it
      ASSERT_TRUE(solveLoops(m, d, x, 1e-14, 50).converged);
      EXPECT_NEAR(x[right], mc.k * q + mc.c, 1e-12) << "q = " << q;
      forwardKinematics(m, d, x);
      const SE3 palm = framePose(m, d, m.findFrame("palm"));
      const SE3 expected = palm * origin * SE3(Eigen::AngleAxisd(mc.k * q + mc.c, axis).toRotationMatrix(), Vec3::Zero());
      EXPECT_TRUE(framePose(m, d, m.findFrame("finger_r")).isApprox(expected, 1e-12)) << "q = " << q;
    }
  }
}

TEST(UrdfImportMimic, ImportExportImportKeepsTheMimicsMultiplierAndOffset) {
  for (const MimicCase& mc : kMimicCases) {
    SCOPED_TRACE(caseName(mc));
    const Scene first = importText("roundtrip", gripperUrdf(mc.k, mc.c, mc.right_axis));
    const FlatGraph g1 = flatten(first);
    const Model a = compile(g1);
    ExportReport report;
    const std::string urdf = exportUrdf(a, g1, framesOf(first, g1), report);
    for (const std::string& line : report.cannot_hold) EXPECT_EQ(line.find("gear loop"), std::string::npos) << line;
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(urdf.c_str()), tinyxml2::XML_SUCCESS);
    int mimics = 0;
    for (auto* j = doc.RootElement()->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
      if (auto* mim = j->FirstChildElement("mimic")) {
        ++mimics;
        EXPECT_STREQ(j->Attribute("name"), "right");
        EXPECT_STREQ(mim->Attribute("joint"), "left");
        EXPECT_NEAR(mim->DoubleAttribute("multiplier"), mc.k, 1e-12 * std::abs(mc.k));
        EXPECT_NEAR(mim->DoubleAttribute("offset"), mc.c, 1e-12);
      }
    EXPECT_EQ(mimics, 1);
    const Scene second = importText("roundtrip_back", urdf);
    const Model b = compile(flatten(second));
    EXPECT_EQ(b.dof, a.dof);
    ASSERT_EQ(b.ngear, 1);
    EXPECT_EQ(b.q_name, a.q_name);
    ExportReport again;
    const FlatGraph g2 = flatten(second);
    const std::string urdf2 = exportUrdf(b, g2, framesOf(second, g2), again);
    tinyxml2::XMLDocument doc2;
    ASSERT_EQ(doc2.Parse(urdf2.c_str()), tinyxml2::XML_SUCCESS);
    for (auto* j = doc2.RootElement()->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
      if (auto* mim = j->FirstChildElement("mimic")) {
        EXPECT_NEAR(mim->DoubleAttribute("multiplier"), mc.k, 1e-12 * std::abs(mc.k));
        EXPECT_NEAR(mim->DoubleAttribute("offset"), mc.c, 1e-12);
      }
  }
}

TEST(UrdfImportMimic, TheSceneFileKeepsTheBelt) {
  // What `rstation import` writes loads back with the same coupling.
  const Scene s = importText("saved", gripperUrdf(-0.5, 0.3, "0 0 -1"));
  const std::string path = testing::scratchDir("mimic") + "/saved.yaml";
  saveScene(s, path);
  const Model a = compile(flatten(s)), b = compile(flatten(loadScene(path)));
  ASSERT_EQ(b.ngear, 1);
  EXPECT_EQ(b.dof, a.dof);
  EXPECT_EQ(b.gear_loops[0].q, a.gear_loops[0].q);
  for (size_t n = 0; n < a.gear_loops[0].k.size(); ++n) EXPECT_NEAR(b.gear_loops[0].k[n], a.gear_loops[0].k[n], 1e-15);
  EXPECT_NEAR(b.gear_loops[0].offset, a.gear_loops[0].offset, 1e-15);
}

TEST(UrdfImportMimic, AMimicOnAnotherParentLinkStaysDrivenAndSaysWhy) {
  // right hangs from finger_l, left from the palm: no link holds both axes for a belt.
  const Scene s = importText("other_parent", gripperUrdf(2.0, 0.0, "0 0 1", "left", "finger_l"));
  EXPECT_TRUE(s.top.meshes.empty());
  std::string all;
  for (const Diagnostic& d : s.warnings) all += d.str() + "\n";
  EXPECT_NE(all.find(":16:1: joint 'right': mimic of joint 'left'"), std::string::npos) << all;
  EXPECT_NE(all.find("do not share a parent link ('finger_l' and 'palm')"), std::string::npos) << all;
  EXPECT_EQ(compile(flatten(s)).dof, 3);
  const Scene tilted = importText("tilted", gripperUrdf(2.0, 0.0, "0 1 0"));
  EXPECT_TRUE(tilted.top.meshes.empty());
  all.clear();
  for (const Diagnostic& d : tilted.warnings) all += d.str() + "\n";
  EXPECT_NE(all.find("are not parallel (at 90°"), std::string::npos) << all;
}

TEST(UrdfImportErrors, AMimicOfAnUnknownJointNamesTheElementAndTheLine) {
  try {
    importText("unknown_leader", gripperUrdf(2.0, 0.0, "0 0 1", "lefft"));
    FAIL() << "no error";
  } catch (const SceneError& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("unknown_leader.urdf:16:1: joint 'right': <mimic> names joint 'lefft', which this URDF does not "
                        "have (did you mean 'left'?)"),
              std::string::npos)
        << text;
  }
}

TEST(UrdfImportErrors, ALinkWithTwoParentsIsALoopNamedWithBothJointsAndTheLine) {
  const std::string e = importErrors("loop.urdf");
  EXPECT_NE(e.find("loop.urdf:14:1: joint 'j3'"), std::string::npos) << e;
  EXPECT_NE(e.find("already has a parent joint, 'j2' at line 10"), std::string::npos) << e;
}

TEST(UrdfImportErrors, AMissingMeshNamesTheFileTheLineAndWhereItLooked) {
  const std::string e = importErrors("missing_mesh.urdf");
  EXPECT_NE(e.find("missing_mesh.urdf:6:1: link 'a': mesh 'package://nowhere/meshes/a.stl' not found"), std::string::npos) << e;
  UrdfImportOptions lenient;
  lenient.missing_mesh_is_warning = true;
  const Scene s = importUrdf(kData + "missing_mesh.urdf", lenient);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_EQ(s.warnings[0].mark.line, 6);
}

TEST(UrdfImportErrors, AZeroAxisIsAnErrorOnItsLine) {
  const std::string e = importErrors("zero_axis.urdf");
  EXPECT_NE(e.find("zero_axis.urdf:7:1: joint 'j1': axis 0 0 0 has zero length"), std::string::npos) << e;
  EXPECT_EQ(e.find("root"), std::string::npos) << "one error, not a cascade: " << e;
}

TEST(UrdfImportErrors, AnInertiaThatIsNotPositiveDefiniteIsAnError) {
  const std::string e = importErrors("bad_inertia.urdf");
  EXPECT_NE(e.find("bad_inertia.urdf:5:1: link 'a': inertia is not physical"), std::string::npos) << e;
}

TEST(UrdfImportErrors, UnknownTagsAreWarningsNamingTheTagAndLine) {
  const Scene s = importUrdf(kData + "unknown_tags.urdf");
  std::string all;
  for (const Diagnostic& d : s.warnings) all += d.str() + "\n";
  EXPECT_NE(all.find("unknown_tags.urdf:5:1: link 'a': unknown tag <sensor_thing> in <link>"), std::string::npos) << all;
  EXPECT_NE(all.find("unknown_tags.urdf:7:1: <gazebo>: not imported"), std::string::npos) << all;
  EXPECT_NE(all.find("unknown_tags.urdf:8:1: <frobnicate>: unknown URDF tag"), std::string::npos) << all;
  EXPECT_NE(all.find("unknown_tags.urdf:11:1: joint 'j1': unknown tag <springiness>"), std::string::npos) << all;
}

TEST(UrdfImportErrors, MalformedXmlNamesTheLine) {
  const std::string dir = testing::scratchDir("malformed");
  std::ofstream(dir + "/bad.urdf") << "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n";
  try {
    importUrdf(dir + "/bad.urdf");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_GT(e.diagnostics()[0].mark.line, 0) << e.what();
  }
}

}  // namespace
}  // namespace rs
