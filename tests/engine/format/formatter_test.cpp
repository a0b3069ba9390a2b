// The formatter: spanning tree and cut joints, joint orientation, levels and lumped inertia.
#include "engine/format/model.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/kinematics.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace rs {
namespace {

namespace fs = std::filesystem;

/// Writes a scene to a fresh temporary file and returns its path.
std::string writeScene(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("rstation_formatter_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

Model compileText(const std::string& name, const std::string& text, const LevelOverrides& levels = {}) {
  return compile(flatten(loadScene(writeScene(name, text)), levels));
}

const char* kForwardChain = R"(
module: chain
ground: base
links:
  - {name: base, ports: [{name: top, xyz: [0, 0, 0.5], rpy: [0.1, 0, 0]}]}
  - name: a
    mass: 1.0
    com: [0, 0, 0.2]
    inertia: [0.01, 0.01, 0.002, 0, 0, 0]
    ports: [{name: bottom, xyz: [0, 0.05, 0], rpy: [0, 0.2, 0]}, {name: end, xyz: [0.3, 0, 0.4], rpy: [0, 0, 0.3]}]
  - name: b
    mass: 0.5
    com: [0.1, 0, 0]
    inertia: [0.001, 0.004, 0.004, 0, 0, 0]
    ports: [{name: root, xyz: [-0.02, 0, 0.01], rpy: [0.3, 0, 0]}, {name: tool, xyz: [0.4, 0, 0], rpy: [0, 0, 0]}]
joints:
  - {name: j1, type: revolute, parent: base.top, child: a.bottom, axis: [0, 0, 1]}
  - {name: j2, type: prismatic, parent: a.end, child: b.root, axis: [1, 0, 0]}
)";

// The same chain with j2 written from b to a, with the opposite axis: the same mechanism.
const char* kReversedChain = R"(
module: chain
ground: base
links:
  - {name: base, ports: [{name: top, xyz: [0, 0, 0.5], rpy: [0.1, 0, 0]}]}
  - name: a
    mass: 1.0
    com: [0, 0, 0.2]
    inertia: [0.01, 0.01, 0.002, 0, 0, 0]
    ports: [{name: bottom, xyz: [0, 0.05, 0], rpy: [0, 0.2, 0]}, {name: end, xyz: [0.3, 0, 0.4], rpy: [0, 0, 0.3]}]
  - name: b
    mass: 0.5
    com: [0.1, 0, 0]
    inertia: [0.001, 0.004, 0.004, 0, 0, 0]
    ports: [{name: root, xyz: [-0.02, 0, 0.01], rpy: [0.3, 0, 0]}, {name: tool, xyz: [0.4, 0, 0], rpy: [0, 0, 0]}]
joints:
  - {name: j1, type: revolute, parent: base.top, child: a.bottom, axis: [0, 0, 1]}
  - {name: j2, type: prismatic, parent: b.root, child: a.end, axis: [-1, 0, 0]}
)";

TEST(Formatter, AJointWalkedFromChildToParentMovesTheChainTheSameWay) {
  // Walking j2 backwards, T_parent = T_child P_c exp(−S q) P_p⁻¹, must give the same poses
  // as the forward definition with the opposite axis (the relative motion is the same).
  const Model fwd = compileText("forward.yaml", kForwardChain);
  const Model rev = compileText("reversed.yaml", kReversedChain);
  Data df(fwd), dr(rev);
  const int tf = fwd.findFrame("b.tool"), tr = rev.findFrame("b.tool");
  ASSERT_GE(tf, 0);
  ASSERT_GE(tr, 0);
  for (double q1 : {-1.0, 0.0, 0.7}) {
    for (double q2 : {-0.2, 0.0, 0.35}) {
      VecX q(2);
      q << q1, q2;
      forwardKinematics(fwd, df, q);
      forwardKinematics(rev, dr, q);
      EXPECT_TRUE(framePose(fwd, df, tf).isApprox(framePose(rev, dr, tr), 1e-14));
    }
  }
}

TEST(Formatter, ParentsComeBeforeChildrenAndEveryLinkHasOneTreeJoint) {
  const Model m = compileText("forward.yaml", kForwardChain);
  EXPECT_EQ(m.nlinks, 3);
  EXPECT_EQ(m.link_parent[0], -1);
  for (int k = 1; k < m.nlinks; ++k) {
    EXPECT_LT(m.link_parent[k], k);
    EXPECT_GE(m.link_joint[k], 0);
  }
  EXPECT_EQ(m.ncut, 0);
}

// A main arm link carrying a motor rotor (transmission, on its own revolute joint) at an offset.
const char* kRotorOnArm = R"(
module: arm
ground: base
links:
  - {name: base}
  - name: arm
    mass: 2.0
    com: [0, 0, 0]
    inertia: [0.02, 0.03, 0.04, 0, 0, 0]
    ports: [{name: motor, xyz: [0.3, 0, 0], rpy: [0, 0, 0]}]
  - name: rotor
    role: transmission
    host: arm
    mass: 1.0
    com: [0, 0, 0.1]
    inertia: [0.002, 0.002, 0.001, 0, 0, 0]
joints:
  - {name: shoulder, type: revolute, parent: base, child: arm, axis: [0, 0, 1]}
  - {name: spin, type: revolute, role: transmission, host: arm, parent: arm.motor, child: rotor, axis: [0, 0, 1]}
)";

TEST(Formatter, IntermediateLevelLumpsTransmissionMassByTheParallelAxisTheorem) {
  const Model m = compileText("rotor.yaml", kRotorOnArm, {{"", Level::Intermediate}});
  ASSERT_EQ(m.nlinks, 2);  // the rotor is not a body of its own
  const int arm = 1;
  EXPECT_DOUBLE_EQ(m.link_mass[arm], 3.0);
  // Independent sum about the arm's origin: the rotor's centre is at r = (0.3, 0, 0.1).
  const Vec3 r(0.3, 0.0, 0.1);
  const double mr = 1.0;
  Mat3 I_expected = Vec3(0.02, 0.03, 0.04).asDiagonal();
  I_expected += Mat3(Vec3(0.002, 0.002, 0.001).asDiagonal()) + mr * (r.squaredNorm() * Mat3::Identity() - r * r.transpose());
  const Mat6& J = m.link_inertia[arm];
  EXPECT_TRUE((J.topLeftCorner<3, 3>().isApprox(I_expected, 1e-14)));
  EXPECT_TRUE((J.topRightCorner<3, 3>().isApprox(skew(mr * r), 1e-14)));  // first moment m·[c]
  EXPECT_TRUE((J.bottomRightCorner<3, 3>().isApprox(3.0 * Mat3::Identity(), 1e-14)));
}

TEST(Formatter, HighLevelKeepsOnlyTheMainLinkInertia) {
  const Model m = compileText("rotor.yaml", kRotorOnArm, {{"", Level::High}});
  ASSERT_EQ(m.nlinks, 2);
  EXPECT_DOUBLE_EQ(m.link_mass[1], 2.0);
  EXPECT_EQ(m.dropped_links, 1);
  EXPECT_EQ(m.dropped_joints, 1);
}

TEST(Formatter, LowLevelMakesTheRotorABodyWithItsOwnCoordinate) {
  const Model m = compileText("rotor.yaml", kRotorOnArm, {{"", Level::Low}});
  EXPECT_EQ(m.nlinks, 3);
  EXPECT_EQ(m.nq, 2);
  EXPECT_GE(m.findCoordinate("spin"), 0);
  EXPECT_DOUBLE_EQ(m.link_mass[1], 2.0);
}

TEST(Formatter, ALinkNotConnectedToTheGroundIsAnErrorNamingIt) {
  const char* text = R"(
module: loose
ground: base
links:
  - {name: base}
  - {name: a, mass: 1, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}
  - {name: floating, mass: 1, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}
joints:
  - {name: j1, type: revolute, parent: base, child: a}
)";
  try {
    compileText("loose.yaml", text);
    FAIL() << "a floating link compiled";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("floating"), std::string::npos) << what;
    EXPECT_NE(what.find("not connected to the ground"), std::string::npos) << what;
    EXPECT_NE(what.find("loose.yaml"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// An arm on joint j driven through a 12:120 spur pair by a motor rotor on the base.
const char* kGearedArm = R"(
module: geared
ground: base
links:
  - {name: base, ports: [{name: m, xyz: [0.066, 0, 0]}]}
  - {name: arm, mass: 2.0, com: [0.2, 0, 0], inertia: [0.001, 0.02, 0.02, 0, 0, 0], gear: {teeth: 120, module: 0.001}}
  - {name: rotor, role: transmission, host: base, mass: 0.5, com: [0, 0, 0], inertia: [1e-4, 1e-4, 2e-4, 0, 0, 0],
     gear: {teeth: 12, module: 0.001}, motor: {rotor_inertia: 2e-4}}
joints:
  - {name: j, type: revolute, parent: base, child: arm, axis: [0, 0, 1], actuation: transmission}
  - {name: spin, type: revolute, role: transmission, host: base, parent: base.m, child: rotor, axis: [0, 0, 1],
     actuation: motor}
meshes:
  - {name: g, type: spur, a: rotor, b: arm}
)";

TEST(Formatter, IntermediateLevelAddsTheReflectedRotorInertiaNSquaredIaOnTheDrivenJoint) {
  const Model m = compileText("geared.yaml", kGearedArm, {{"", Level::Intermediate}});
  ASSERT_EQ(m.nq, 1);
  ASSERT_EQ(m.armature.rows(), 1);
  EXPECT_NEAR(m.armature(0, 0), 10.0 * 10.0 * 2e-4, 1e-15);  // N = 120/12
}

TEST(Formatter, HighAndLowLevelsCarryNoArmature) {
  EXPECT_EQ(compileText("geared.yaml", kGearedArm, {{"", Level::High}}).armature.size(), 0);
  EXPECT_EQ(compileText("geared.yaml", kGearedArm, {{"", Level::Low}}).armature.size(), 0);
}

}  // namespace
}  // namespace rs
