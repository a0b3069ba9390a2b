// The exported URDF against KDL, a kinematics and dynamics library RStation did not write:
// kdl_parser reads the file, and KDL's forward kinematics (ChainFkSolverPos_recursive) and
// inverse dynamics (ChainIdSolver_RNE) on the chain from the ground to the tool equal
// RStation's on the PUMA 560 and the HR120 at the high and intermediate levels, 1,000 random
// states each; the PUMA's forward dynamics equals KDL's ChainFdSolver_RNE. Skipped, saying so,
// when liborocos-kdl-dev or libkdl-parser-dev is missing.
#include "engine/exchange/urdf_export.hpp"

#include "engine/solve/forward_dynamics.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/rnea.hpp"
#include "tests/engine/exchange/exchange_test_util.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <iostream>

#ifdef RSTATION_HAVE_KDL
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>
#endif

namespace rs {
namespace {

using testing::compileAt;

TEST(UrdfExport, IsWellFormedWithOneLinkPerBodyAndTheJointsOfTheTree) {
  const auto c = compileAt("puma560.yaml", Level::High);
  ExportReport report;
  const std::string xml = exportUrdf(c.model, c.graph, c.options, report);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  int links = 0, revolute = 0;
  for (auto* e = doc.RootElement()->FirstChildElement(); e; e = e->NextSiblingElement()) {
    links += std::string(e->Name()) == "link";
    revolute += std::string(e->Name()) == "joint" && std::string(e->Attribute("type")) == "revolute";
  }
  EXPECT_EQ(links, c.model.nlinks);  // the flange is L6's origin: no extra link
  EXPECT_EQ(revolute, 6);
}

TEST(UrdfExport, ListsTheArmatureAndTheMissingEffortLimitsItCannotHold) {
  const auto c = compileAt("hr120.yaml", Level::Intermediate);
  ExportReport report;
  exportUrdf(c.model, c.graph, c.options, report);
  int armature = 0;
  for (const std::string& s : report.cannot_hold) armature += s.find("armature") != std::string::npos;
  EXPECT_GT(armature, 0);
}

TEST(UrdfExport, ListsClosedLoopsAndSpringsAtTheLowLevel) {
  const auto c = compileAt("hr120.yaml", Level::Low);
  ExportReport report;
  exportUrdf(c.model, c.graph, c.options, report);
  int loops = 0, springs = 0;
  for (const std::string& s : report.cannot_hold) {
    loops += s.rfind("closed loop through joint", 0) == 0;
    springs += s.find("spring") != std::string::npos;
  }
  EXPECT_EQ(loops, c.model.ncut);
  EXPECT_EQ(springs, static_cast<int>(c.model.springs.size()));
  EXPECT_GT(loops, 0);
}

#ifdef RSTATION_HAVE_KDL

struct KdlErrors {
  double fk = 0.0;   ///< worst tool position / rotation entry difference
  double tau = 0.0;  ///< worst per-joint |Δτ| / max |τ|
};

KdlErrors compareWithKdl(const std::string& scene, Level level) {
  const auto c = compileAt(scene, level);
  const Model& model = c.model;
  ExportReport report;
  const std::string xml = exportUrdf(model, c.graph, c.options, report);
  KDL::Tree tree;
  EXPECT_TRUE(kdl_parser::treeFromString(xml, tree));
  // The tool: the last named frame; a fixed link of its own unless it is its link's URDF origin.
  const int frame = model.findFrame(c.options.frames.back().second);
  const int link = model.frame_link[frame];
  const SE3 in_urdf = urdfFrameOf(model, link).inverse() * model.frame_pose[frame];
  const bool own_link = !in_urdf.isApprox(SE3(), 0.0);
  KDL::Chain chain;
  EXPECT_TRUE(tree.getChain(model.link_name[0], own_link ? c.options.frames.back().first : model.link_name[link], chain));
  EXPECT_EQ(static_cast<int>(chain.getNrOfJoints()), model.nq);
  std::vector<int> coord;  // KDL joint order → RStation coordinate
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s)
    if (chain.getSegment(s).getJoint().getType() != KDL::Joint::None)
      coord.push_back(model.findCoordinate(chain.getSegment(s).getJoint().getName()));
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainIdSolver_RNE id(chain, KDL::Vector(model.gravity.x(), model.gravity.y(), model.gravity.z()));
  KDL::JntArray q(model.nq), qd(model.nq), qdd(model.nq), tau(model.nq);
  KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  Data data(model);
  std::uint64_t rng = 11;
  KdlErrors e;
  for (int trial = 0; trial < 1000; ++trial) {
    VecX qr(model.nq);
    randomConfiguration(model, rng, qr);
    const VecX qdr = testing::randomVector(model.nq, rng, 2.0), qddr = testing::randomVector(model.nq, rng, 5.0);
    for (int i = 0; i < model.nq; ++i) {
      q(i) = qr[coord[i]];
      qd(i) = qdr[coord[i]];
      qdd(i) = qddr[coord[i]];
    }
    forwardKinematics(model, data, qr);
    const SE3 T = framePose(model, data, frame);
    KDL::Frame F;
    fk.JntToCart(q, F);
    for (int r = 0; r < 3; ++r) {
      e.fk = std::max(e.fk, std::abs(F.p(r) - T.p[r]));
      for (int s = 0; s < 3; ++s) e.fk = std::max(e.fk, std::abs(F.M(r, s) - T.R(r, s)));
    }
    rnea(model, data, qr, qdr, qddr);
    // URDF has no armature (listed in the report): KDL's torque is RStation's less A q̈.
    VecX expected = data.tau;
    if (model.armature.size() > 0) expected -= model.armature * qddr;
    EXPECT_GE(id.CartToJnt(q, qd, qdd, f_ext, tau), 0);
    const double scale = expected.cwiseAbs().maxCoeff();
    for (int i = 0; i < model.nq; ++i) e.tau = std::max(e.tau, std::abs(tau(i) - expected[coord[i]]) / scale);
  }
  std::cout << "[ kdl ] " << scene << " " << toString(level) << ": tool pose " << e.fk
            << ", worst per-joint relative torque error " << e.tau << "\n";
  return e;
}

TEST(UrdfKdl, PumaHighLevelToolPoseAndTorquesEqualKdls) {
  const KdlErrors e = compareWithKdl("puma560.yaml", Level::High);
  EXPECT_LT(e.fk, 1e-12);
  EXPECT_LT(e.tau, 1e-8);
}
TEST(UrdfKdl, Hr120HighLevelToolPoseAndTorquesEqualKdls) {
  const KdlErrors e = compareWithKdl("hr120.yaml", Level::High);
  EXPECT_LT(e.fk, 1e-12);
  EXPECT_LT(e.tau, 1e-8);
}
TEST(UrdfKdl, Hr120IntermediateLumpedInertiasGiveKdlsTorquesLessTheArmature) {
  const KdlErrors e = compareWithKdl("hr120.yaml", Level::Intermediate);
  EXPECT_LT(e.fk, 1e-12);
  EXPECT_LT(e.tau, 1e-8);
}

// Forward dynamics against KDL's ChainFdSolver_RNE (Featherstone's recursive Newton–Euler with
// KDL's own joint-space inertia, ChainDynParam): q̈ of the PUMA at the high level for random
// (q, q̇, τ) at 1,000 states, per joint to 1e-9 of the state's largest acceleration.
TEST(UrdfKdl, PumaHighLevelForwardDynamicsEqualsKdlsChainFdSolverRne) {
  const auto c = compileAt("puma560.yaml", Level::High);
  const Model& model = c.model;
  ExportReport report;
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromString(exportUrdf(model, c.graph, c.options, report), tree));
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain(model.link_name[0], "L6", chain));
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), model.nq);
  std::vector<int> coord;  // KDL joint order → RStation coordinate
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s)
    if (chain.getSegment(s).getJoint().getType() != KDL::Joint::None)
      coord.push_back(model.findCoordinate(chain.getSegment(s).getJoint().getName()));
  KDL::ChainFdSolver_RNE fd_kdl(chain, KDL::Vector(model.gravity.x(), model.gravity.y(), model.gravity.z()));
  KDL::JntArray q(model.nq), qd(model.nq), tau(model.nq), qdd(model.nq);
  KDL::Wrenches f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero());
  ForwardDynamics fd(model);
  std::uint64_t rng = 12;
  double worst = 0.0;
  VecX qdd_rs(model.nq);
  for (int trial = 0; trial < 1000; ++trial) {
    VecX qr(model.nq);
    randomConfiguration(model, rng, qr);
    const VecX qdr = testing::randomVector(model.nq, rng, 2.0), taur = testing::randomVector(model.nq, rng, 50.0);
    for (int i = 0; i < model.nq; ++i) {
      q(i) = qr[coord[i]];
      qd(i) = qdr[coord[i]];
      tau(i) = taur[coord[i]];
    }
    ASSERT_GE(fd_kdl.CartToJnt(q, qd, tau, f_ext, qdd), 0);
    fd.accelerations(qr, qdr, taur, nullptr, qdd_rs);
    const double scale = std::max(1.0, qdd_rs.cwiseAbs().maxCoeff());
    for (int i = 0; i < model.nq; ++i) worst = std::max(worst, std::abs(qdd(i) - qdd_rs[coord[i]]) / scale);
  }
  std::cout << "[ kdl ] PUMA high forward dynamics: worst per-joint |Δq̈| / max |q̈| " << worst << "\n";
  EXPECT_LT(worst, 1e-9);
}

#else

TEST(UrdfKdl, SkippedWithoutKdl) {
  GTEST_SKIP() << "KDL (liborocos-kdl-dev, libkdl-parser-dev) not found at configure time: the URDF "
                  "cross-validation is skipped; tools/setup installs them";
}

#endif

}  // namespace
}  // namespace rs
