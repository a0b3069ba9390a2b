// flatten(): scopes and full names, gateways, library joints, levels, and the problems it
// reports. Scenes are built in code here; tests/engine/model/scene_io_test.cpp reads files.
#include "engine/model/graph.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace rs {
namespace {

Port port(const std::string& name, const SE3& pose = SE3()) {
  Port p;
  p.name = name;
  p.pose = pose;
  return p;
}

Link link(const std::string& name, std::vector<Port> ports = {}, double mass = 0.0) {
  Link l;
  l.name = name;
  l.ports = std::move(ports);
  if (mass > 0) {
    l.has_inertia = true;
    l.inertia.mass = mass;
    l.inertia.I_com = Mat3::Identity() * 0.01;
  }
  return l;
}

Joint joint(const std::string& name, const std::string& parent, const std::string& child,
            JointType type = JointType::Revolute, const Vec3& axis = Vec3::UnitZ()) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.child = child;
  j.type = type;
  j.axis = axis;
  return j;
}

Gateway gateway(const std::string& name, const std::string& ref) {
  Gateway g;
  g.name = name;
  g.port = ref;
  return g;
}

// A wrist module: L5 -j5-> L6, showing L5's origin as "mount" and L6.tool as "flange".
Module wrist(const std::string& name = "wrist") {
  Module m;
  m.name = name;
  m.links = {link("L5", {}, 1.0), link("L6", {port("tool", SE3::Translation(Vec3(0, 0, 0.1)))}, 0.5)};
  m.joints = {joint("j6", "L5", "L6")};
  m.gateways = {gateway("mount", "L5"), gateway("flange", "L6.tool")};
  return m;
}

// Top module "robot": base -j1-> arm (with the wrist inside arm), the wrist mounted on L2.
Scene twoLevelScene() {
  Scene s;
  s.ground = "base";
  s.top.name = "robot";
  s.top.links = {link("base", {port("top", SE3::Translation(Vec3(0, 0, 0.5)))})};
  Module arm;
  arm.name = "arm";
  arm.links = {link("L2", {port("elbow", SE3::Translation(Vec3(0.3, 0, 0)))}, 2.0)};
  arm.modules = {wrist()};
  arm.joints = {joint("j5", "L2.elbow", "wrist.mount")};
  arm.gateways = {gateway("base", "L2"), gateway("tool", "wrist.flange")};
  s.top.modules = {arm};
  s.top.joints = {joint("j1", "base.top", "arm.base")};
  return s;
}

// The diagnostics of a scene that must not flatten.
std::vector<Diagnostic> problems(const Scene& s, const LevelOverrides& o = {}) {
  try {
    flatten(s, o);
  } catch (const SceneError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "flatten did not throw";
  return {};
}

// True when one diagnostic's message holds every fragment.
bool anyMessageHas(const std::vector<Diagnostic>& ds, const std::vector<std::string>& fragments) {
  return std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) {
    return std::all_of(fragments.begin(), fragments.end(),
                       [&](const std::string& f) { return d.message.find(f) != std::string::npos; });
  });
}

std::string all(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const Diagnostic& d : ds) out += d.str() + "\n";
  return out;
}

const FlatJoint& jointNamed(const FlatGraph& g, const std::string& name) {
  for (const FlatJoint& j : g.joints)
    if (j.name == name) return j;
  throw std::runtime_error("no joint " + name);
}

TEST(Flatten, TopElementsKeepPlainNamesAndInnerElementsCarryTheirModulePath) {
  const FlatGraph g = flatten(twoLevelScene());
  EXPECT_GE(g.findLink("base"), 0);
  EXPECT_GE(g.findLink("arm/L2"), 0);
  EXPECT_GE(g.findLink("arm/wrist/L6"), 0);
  EXPECT_EQ(g.findLink("L6"), -1);
  EXPECT_EQ(g.ground, g.findLink("base"));
  ASSERT_EQ(g.modules.size(), 3u);
  EXPECT_EQ(g.modules[0].path, "");
  EXPECT_EQ(g.findModule("arm/wrist"), 2);
  EXPECT_EQ(g.modules[2].parent, 1);
  EXPECT_EQ(jointNamed(g, "arm/wrist/j6").module, 2);
  const std::vector<std::string> expected = {"arm/wrist/L5", "arm/wrist/L6.tool"};
  EXPECT_EQ(g.modules[2].gateways, expected);
  const std::vector<std::string> arm_gateways = {"arm/L2", "arm/wrist/L6.tool"};
  EXPECT_EQ(g.modules[1].gateways, arm_gateways);
}

TEST(Flatten, GatewayChainsThroughASubSubModuleToTheInnerPort) {
  Scene s = twoLevelScene();
  s.top.links.push_back(link("tool"));
  s.top.joints.push_back(joint("jt", "arm.tool", "tool", JointType::Fixed));
  const FlatGraph g = flatten(s);
  const FlatJoint& jt = jointNamed(g, "jt");
  EXPECT_EQ(jt.parent_link, g.findLink("arm/wrist/L6"));
  EXPECT_TRUE(jt.parent_port.isApprox(SE3::Translation(Vec3(0, 0, 0.1)), 0.0));
  EXPECT_EQ(jt.child_link, g.findLink("tool"));
  EXPECT_TRUE(jt.child_port.isApprox(SE3(), 0.0));  // a bare link name is its origin frame
  const FlatJoint& j5 = jointNamed(g, "arm/j5");
  EXPECT_EQ(j5.child_link, g.findLink("arm/wrist/L5"));
  EXPECT_TRUE(j5.parent_port.isApprox(SE3::Translation(Vec3(0.3, 0, 0)), 0.0));
}

TEST(Flatten, SphericalJointIsThreeRevolutesAboutOrthogonalAxesWithTwoMasslessLinks) {
  Scene s;
  s.ground = "base";
  s.top.name = "ball";
  const SE3 socket(rotationFromRpy(Vec3(0.3, -0.2, 1.1)), Vec3(0.1, 0.2, 0.3));
  s.top.links = {link("base", {port("socket", socket)}),
                 link("ball", {port("stem", SE3::Translation(Vec3(0, 0, -0.05)))}, 1.0)};
  s.top.joints = {joint("J", "base.socket", "ball.stem", JointType::Spherical)};
  const FlatGraph g = flatten(s);
  ASSERT_EQ(g.joints.size(), 3u);
  const FlatJoint& jx = jointNamed(g, "J~x");
  const FlatJoint& jy = jointNamed(g, "J~y");
  const FlatJoint& jz = jointNamed(g, "J~z");
  for (const FlatJoint* j : {&jx, &jy, &jz}) EXPECT_EQ(j->type, JointType::Revolute);
  const int m1 = g.findLink("J~1"), m2 = g.findLink("J~2");
  ASSERT_GE(m1, 0);
  ASSERT_GE(m2, 0);
  EXPECT_FALSE(g.links[m1].has_inertia);
  EXPECT_FALSE(g.links[m2].has_inertia);
  // The chain base.socket -> J~1 -> J~2 -> ball.stem.
  EXPECT_EQ(jx.parent_link, g.findLink("base"));
  EXPECT_TRUE(jx.parent_port.isApprox(socket, 0.0));
  EXPECT_EQ(jx.child_link, m1);
  EXPECT_EQ(jy.parent_link, m1);
  EXPECT_EQ(jy.child_link, m2);
  EXPECT_EQ(jz.parent_link, m2);
  EXPECT_EQ(jz.child_link, g.findLink("ball"));
  EXPECT_TRUE(jz.child_port.isApprox(SE3::Translation(Vec3(0, 0, -0.05)), 0.0));
  // The intermediate frames coincide with the socket at q = 0, so the axes, each in its own
  // parent frame, are the socket's x, y, z: orthonormal.
  EXPECT_TRUE(jy.parent_port.isApprox(SE3(), 0.0));
  EXPECT_TRUE(jz.parent_port.isApprox(SE3(), 0.0));
  Mat3 axes;
  axes << jx.axis, jy.axis, jz.axis;
  EXPECT_LT((axes.transpose() * axes - Mat3::Identity()).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(axes.determinant(), 1.0);
}

TEST(Flatten, UniversalJointIsTwoRevolutesAboutXAndYWithOneMasslessLink) {
  Scene s;
  s.ground = "base";
  s.top.name = "cardan";
  s.top.links = {link("base"), link("shaft", {}, 1.0)};
  s.top.joints = {joint("U", "base", "shaft", JointType::Universal)};
  const FlatGraph g = flatten(s);
  ASSERT_EQ(g.joints.size(), 2u);
  EXPECT_EQ(jointNamed(g, "U~x").axis, Vec3::UnitX());
  EXPECT_EQ(jointNamed(g, "U~y").axis, Vec3::UnitY());
  EXPECT_EQ(g.links.size(), 3u);
  EXPECT_EQ(jointNamed(g, "U~y").parent_link, g.findLink("U~1"));
}

TEST(Flatten, LibraryJointInsideAModuleExpandsUnderThatModulesPath) {
  Scene s = twoLevelScene();
  s.top.modules[0].modules[0].joints[0].type = JointType::Spherical;
  const FlatGraph g = flatten(s);
  EXPECT_GE(g.findLink("arm/wrist/j6~1"), 0);
  EXPECT_EQ(jointNamed(g, "arm/wrist/j6~z").module, g.findModule("arm/wrist"));
}

TEST(Flatten, LibraryJointNamesThatCollideWithWrittenNamesAreAnError) {
  Scene s;
  s.ground = "base";
  s.top.name = "m";
  s.top.links = {link("base"), link("J~1"), link("ball", {}, 1.0)};
  s.top.joints = {joint("J", "base", "ball", JointType::Spherical)};
  const auto ds = problems(s);
  EXPECT_TRUE(anyMessageHas(ds, {"link name 'J~1' is used twice"})) << all(ds);
}

TEST(Flatten, ModulesInheritTheirParentsLevelUnlessTheyOrAnOverrideSetOne) {
  Scene s = twoLevelScene();
  {
    const FlatGraph g = flatten(s);
    for (const FlatModule& m : g.modules) EXPECT_EQ(m.level, Level::High) << m.path;  // top default
  }
  s.top.modules[0].level = Level::Low;  // arm
  {
    const FlatGraph g = flatten(s);
    EXPECT_EQ(g.modules[0].level, Level::High);
    EXPECT_EQ(g.modules[g.findModule("arm")].level, Level::Low);
    EXPECT_EQ(g.modules[g.findModule("arm/wrist")].level, Level::Low);  // inherited
  }
  {
    const FlatGraph g = flatten(s, {{"arm/wrist", Level::Kinematic}, {"", Level::Intermediate}});
    EXPECT_EQ(g.modules[0].level, Level::Intermediate);
    EXPECT_EQ(g.modules[g.findModule("arm")].level, Level::Low);  // its own level stands
    EXPECT_EQ(g.modules[g.findModule("arm/wrist")].level, Level::Kinematic);
  }
  {
    Scene t = twoLevelScene();
    const FlatGraph g = flatten(t, {{"robot", Level::Low}});  // the top by its name
    for (const FlatModule& m : g.modules) EXPECT_EQ(m.level, Level::Low) << m.path;
  }
}

TEST(Flatten, OverrideNamingAnUnknownModuleIsAnErrorWithASuggestion) {
  const auto ds = problems(twoLevelScene(), {{"arm/wirst", Level::Low}});
  EXPECT_TRUE(anyMessageHas(ds, {"unknown module 'arm/wirst'", "did you mean 'arm/wrist'"})) << all(ds);
}

TEST(Flatten, ActuationDefaultsToDirectForMainJointsAndPassiveForTransmissionJoints) {
  Scene s;
  s.ground = "base";
  s.top.name = "m";
  Link gear = link("gear", {}, 0.1);
  gear.role = Role::Transmission;
  gear.host = "L1";
  s.top.links = {link("base"), link("L1", {}, 1.0), gear};
  Joint jg = joint("jg", "L1", "gear");
  jg.role = Role::Transmission;
  jg.host = "L1";
  s.top.joints = {joint("j1", "base", "L1"), jg};
  const FlatGraph g = flatten(s);
  EXPECT_EQ(jointNamed(g, "j1").actuation, Actuation::Direct);
  EXPECT_EQ(jointNamed(g, "jg").actuation, Actuation::Passive);
  EXPECT_EQ(jointNamed(g, "jg").host, g.findLink("L1"));
  EXPECT_EQ(g.links[g.findLink("gear")].host, g.findLink("L1"));
}

TEST(Flatten, TransmissionElementWithoutAMainHostIsAnError) {
  Scene s;
  s.ground = "base";
  s.top.name = "m";
  Link g1 = link("g1", {}, 0.1);
  g1.role = Role::Transmission;  // no host
  Link g2 = link("g2", {}, 0.1);
  g2.role = Role::Transmission;
  g2.host = "g1";  // a transmission link
  Link g3 = link("g3", {}, 0.1);
  g3.role = Role::Transmission;
  g3.host = "L9";  // missing
  s.top.links = {link("base"), g1, g2, g3};
  const auto ds = problems(s);
  EXPECT_TRUE(anyMessageHas(ds, {"link 'g1'", "names no host"})) << all(ds);
  EXPECT_TRUE(anyMessageHas(ds, {"link 'g2'", "must be a main link"})) << all(ds);
  EXPECT_TRUE(anyMessageHas(ds, {"link 'g3'", "'L9'"})) << all(ds);
}

TEST(Flatten, PortThatIsTheChildOfTwoJointsIsAnErrorNamingBoth) {
  Scene s;
  s.ground = "base";
  s.top.name = "m";
  s.top.links = {link("base"), link("a", {}, 1.0), link("b", {port("p")}, 1.0)};
  s.top.joints = {joint("ja", "base", "b.p"), joint("jb", "a", "b.p")};
  const auto ds = problems(s);
  EXPECT_TRUE(anyMessageHas(ds, {"port 'b.p' connected twice", "'ja'", "'jb'"})) << all(ds);
}

TEST(Flatten, GatewayConnectedTwiceFromOutsideIsAnErrorNamingBothJoints) {
  Scene s = twoLevelScene();
  s.top.links.push_back(link("tool", {}, 1.0));
  s.top.links.push_back(link("camera", {}, 1.0));
  s.top.joints.push_back(joint("jt", "arm.tool", "tool", JointType::Fixed));
  s.top.joints.push_back(joint("jc", "arm.tool", "camera", JointType::Fixed));
  const auto ds = problems(s);
  EXPECT_TRUE(anyMessageHas(ds, {"gateway 'arm.tool' connected twice", "'jt'", "'jc'"})) << all(ds);
}

TEST(Flatten, ReferenceToAnInnerElementOfASubModuleNamesBothAndListsTheGateways) {
  Scene s = twoLevelScene();
  s.top.modules[0].joints[0].child = "wrist.L5";
  s.top.modules[0].gateways[1].port = "wrist.L6.tool";
  const auto ds = problems(s);
  EXPECT_TRUE(anyMessageHas(ds, {"joint 'arm/j5'", "link 'L5'", "inside module 'arm/wrist'", "'mount', 'flange'"}))
      << all(ds);
  EXPECT_TRUE(anyMessageHas(ds, {"gateway 'arm/tool'", "port 'L6.tool'", "inside module 'arm/wrist'"})) << all(ds);
}

TEST(Flatten, DanglingReferencesSuggestTheClosestName) {
  Scene s = twoLevelScene();
  s.top.joints[0].parent = "bsae.top";
  s.top.joints[0].child = "arm.bas";
  const auto ds = problems(s);
  EXPECT_TRUE(anyMessageHas(ds, {"'bsae'", "did you mean 'base'"})) << all(ds);
  EXPECT_TRUE(anyMessageHas(ds, {"no gateway 'bas'", "did you mean 'base'"})) << all(ds);
}

TEST(Flatten, DuplicateNamesWithinAModuleAreErrors) {
  Scene s = twoLevelScene();
  s.top.links.push_back(link("base"));
  s.top.links[0].ports.push_back(port("top"));
  s.top.joints.push_back(joint("j1", "base", "arm.base"));
  s.top.modules.push_back(wrist("arm"));
  const auto ds = problems(s);
  EXPECT_TRUE(anyMessageHas(ds, {"duplicate link name 'base'"})) << all(ds);
  EXPECT_TRUE(anyMessageHas(ds, {"duplicate port name 'top'"})) << all(ds);
  EXPECT_TRUE(anyMessageHas(ds, {"duplicate joint name 'j1'"})) << all(ds);
  EXPECT_TRUE(anyMessageHas(ds, {"duplicate module name 'arm'"})) << all(ds);
}

TEST(Flatten, ZeroOrNonFiniteAxisIsAnErrorAndOtherAxesAreNormalised) {
  Scene s = twoLevelScene();
  s.top.joints[0].axis = Vec3(0, 0, 3);
  EXPECT_EQ(jointNamed(flatten(s), "j1").axis, Vec3::UnitZ());
  s.top.joints[0].axis = Vec3::Zero();
  s.top.modules[0].joints[0].axis = Vec3(NAN, 0, 1);
  const auto ds = problems(s);
  EXPECT_TRUE(anyMessageHas(ds, {"joint 'j1'", "axis", "non-zero"})) << all(ds);
  EXPECT_TRUE(anyMessageHas(ds, {"joint 'arm/j5'", "axis", "finite"})) << all(ds);
}

TEST(Flatten, MissingGroundIsAnError) {
  Scene s = twoLevelScene();
  s.ground = "";
  EXPECT_TRUE(anyMessageHas(problems(s), {"no ground"}));
  s.ground = "bas";
  EXPECT_TRUE(anyMessageHas(problems(s), {"ground link 'bas'", "did you mean 'base'"}));
}

TEST(Flatten, UnphysicalInertiaIsAnErrorOrWithTheOptOutAWarning) {
  Scene s = twoLevelScene();
  Link& l2 = s.top.modules[0].links[0];
  l2.inertia.I_com = Vec3(1, 1, 3).asDiagonal();  // 3 > 1 + 1
  EXPECT_TRUE(anyMessageHas(problems(s), {"link 'arm/L2'", "triangle inequality"}));
  l2.inertia_check_warn = true;
  const FlatGraph g = flatten(s);
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_NE(g.warnings[0].message.find("triangle inequality"), std::string::npos);
  EXPECT_EQ(g.warnings[0].element, "link arm/L2");
}

TEST(Flatten, EveryProblemIsReportedAtOnce) {
  Scene s = twoLevelScene();
  s.top.joints[0].parent = "nowhere";
  s.top.modules[0].joints[0].axis = Vec3::Zero();
  s.top.modules[0].modules[0].gateways[0].port = "L9";
  s.ground = "";
  EXPECT_GE(problems(s).size(), 4u);
}

TEST(DidYouMean, AcceptsUpToAThirdOfTheLengthAndAtLeastTwoEdits) {
  EXPECT_EQ(didYouMean("masss", {"name", "mass", "com"}), "mass");
  EXPECT_EQ(didYouMean("revolut", {"revolute", "prismatic"}), "revolute");
  EXPECT_EQ(didYouMean("Revolute", {"revolute", "prismatic"}), "revolute");
  EXPECT_EQ(didYouMean("intermedate_lvl", {"intermediate_level"}), "intermediate_level");  // 3 edits, 15 letters
  EXPECT_EQ(didYouMean("xyzzy", {"mass", "name"}), "");
  EXPECT_EQ(didYouMean("ab", {"xy"}), "");  // two edits of two letters is a different word
}

TEST(Diagnostic, FormatsFileLineColumnElementAndMessage) {
  Diagnostic d;
  d.mark.file = "scenes/a.yaml";
  d.mark.line = 3;
  d.mark.column = 7;
  d.element = "link L2";
  d.message = "mass must be positive";
  EXPECT_EQ(d.str(), "scenes/a.yaml:3:7: link L2: mass must be positive");
  d.element.clear();
  EXPECT_EQ(d.str(), "scenes/a.yaml:3:7: mass must be positive");
  d.mark.file.clear();
  EXPECT_EQ(d.str(), "mass must be positive");
  Diagnostic second = d;
  second.mark = {"b.yaml", 2, 2};
  second.element.clear();
  second.message = "two";
  d.mark = {"a.yaml", 1, 1};
  d.message = "one";
  SceneError e({d, second});
  EXPECT_STREQ(e.what(), "a.yaml:1:1: one\nb.yaml:2:2: two");
}

TEST(EnumNames, ParseTheNamesThatToStringWrites) {
  for (Level l : {Level::Kinematic, Level::High, Level::Intermediate, Level::Low})
    EXPECT_EQ(parseLevel(toString(l)), l);
  for (JointType t : {JointType::Revolute, JointType::Prismatic, JointType::Screw, JointType::Fixed,
                      JointType::Spherical, JointType::Universal})
    EXPECT_EQ(parseJointType(toString(t)), t);
  for (Actuation a : {Actuation::Direct, Actuation::Transmission, Actuation::Motor, Actuation::Passive})
    EXPECT_EQ(parseActuation(toString(a)), a);
  EXPECT_EQ(parseRole("transmission"), Role::Transmission);
  EXPECT_FALSE(parseLevel("medium").has_value());
}

}  // namespace
}  // namespace rs
