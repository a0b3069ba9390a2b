// URDF import: what a URDF says arrives in the scene (joint kinds, limits, inertias turned
// into link axes, meshes found by package:// and relative paths); import → export → import
// gives the same model; bad input fails naming the file, the line and the element.
#include "engine/exchange/urdf_import.hpp"

#include "engine/exchange/urdf_export.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/rnea.hpp"
#include "tests/engine/exchange/exchange_test_util.hpp"

#include <gtest/gtest.h>

#include <fstream>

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
    if (l.mesh) {
      ++meshes;
      EXPECT_TRUE(std::filesystem::exists(l.mesh->resolved)) << l.mesh->resolved;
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
  for (const Link& l : second.top.links) meshes += l.mesh.has_value();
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
