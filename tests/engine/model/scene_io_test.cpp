// Scene files: every problem is reported with file:line:col and the element; load -> save ->
// load gives the same flattened graph; a failed save leaves the old files as they were.
// Scenes are written inline into a fresh temporary directory per test.
#include "engine/model/scene_io.hpp"
#include "engine/format/model.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace rs {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temporary directory, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static int counter = 0;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("rstation_scene_io_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(counter++) + "_" + (info ? info->name() : "x"));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  // Writes `text` to dir/name (creating sub-directories) and returns the path.
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The diagnostics of a scene file that must not load.
std::vector<Diagnostic> loadErrors(const std::string& path) {
  try {
    loadScene(path);
  } catch (const SceneError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << path << " loaded without error";
  return {};
}

std::string all(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const Diagnostic& d : ds) out += d.str() + "\n";
  return out;
}

// True when one diagnostic reads "FILE:LINE:COL: ELEMENT: ..." and its text holds every fragment.
bool reported(const std::vector<Diagnostic>& ds, const std::string& file, int line, int column,
              const std::string& element, const std::vector<std::string>& fragments) {
  const std::string head =
      file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + (element.empty() ? "" : element + ": ");
  return std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) {
    const std::string s = d.str();
    return s.rfind(head, 0) == 0 && std::all_of(fragments.begin(), fragments.end(),
                                                [&](const std::string& f) { return s.find(f) != std::string::npos; });
  });
}

// A small valid arm, one line per entry so that tests can point at lines.
const char* const kArmHead =
    "module: arm\n"                               // 1
    "ground: base\n"                              // 2
    "links:\n"                                    // 3
    "  - name: base\n"                            // 4
    "    ports:\n"                                // 5
    "      - {name: top, xyz: [0, 0, 0.5]}\n"     // 6
    "  - name: L1\n"                              // 7
    "    mass: 2\n"                               // 8
    "    com: [0, 0, 0.1]\n"                      // 9
    "    inertia: [0.02, 0.02, 0.01, 0, 0, 0]\n"  // 10
    "    ports:\n"                                // 11
    "      - {name: tip, xyz: [0.4, 0, 0]}\n";    // 12

TEST(LoadScene, MalformedYamlReportsTheParsersLineAndColumn) {
  TempDir t;
  const std::string p = t.write("bad.yaml",
                                "module: m\n"
                                "ground: base\n"
                                "links:\n"
                                "  - name: base\n"
                                "   mass: 1\n");
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 5, 4, "", {"malformed YAML"})) << all(ds);
}

TEST(LoadScene, UnknownKeyIsAnErrorSuggestingTheClosestKey) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "  - name: L2\n"    // 13
                                              "    masss: 1\n");  // 14
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 14, 5, "link L2", {"unknown key 'masss' in link 'L2' (did you mean 'mass'?)"}))
      << all(ds);
}

TEST(LoadScene, UnknownJointTypeIsAnErrorSuggestingTheClosestType) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "joints:\n"                                                       // 13
                                              "  - {name: j1, type: revolut, parent: base.top, child: L1}\n");  // 14
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 14, 22, "joint j1", {"unknown joint type 'revolut'", "did you mean 'revolute'?"}))
      << all(ds);
}

TEST(LoadScene, UnknownRoleActuationAndLevelAreErrorsWithSuggestions) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "joints:\n"                                                      // 13
                                              "  - {name: j1, type: revolute, parent: base.top, child: L1,\n"  // 14
                                              "     role: mian, actuation: moter}\n"                           // 15
                                              "level: hihg\n");                                                // 16
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 15, 12, "joint j1", {"unknown role 'mian'", "did you mean 'main'?"})) << all(ds);
  EXPECT_TRUE(reported(ds, p, 15, 29, "joint j1", {"unknown actuation 'moter'", "did you mean 'motor'?"})) << all(ds);
  EXPECT_TRUE(reported(ds, p, 16, 8, "module arm", {"unknown level 'hihg'", "did you mean 'high'?"})) << all(ds);
}

TEST(LoadScene, ValueOfTheWrongTypeIsAnError) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "  - name: L2\n"       // 13
                                              "    mass: heavy\n");  // 14
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 14, 11, "link L2", {"mass of link 'L2' must be a number", "'heavy'"})) << all(ds);
}

TEST(LoadScene, DanglingLinkReferenceIsAnErrorSuggestingTheClosestLink) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "joints:\n"                                                    // 13
                                              "  - {name: j1, type: revolute, parent: bsae, child: L1}\n");  // 14
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 14, 5, "joint j1", {"joint 'j1' parent 'bsae'", "did you mean 'base'?"})) << all(ds);
}

TEST(LoadScene, DanglingPortReferenceIsAnErrorSuggestingTheClosestPort) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "joints:\n"                                                        // 13
                                              "  - {name: j1, type: revolute, parent: base.tpo, child: L1}\n");  // 14
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 14, 5, "joint j1", {"link 'base' has no port 'tpo'", "did you mean 'top'?"})) << all(ds);
}

TEST(LoadScene, PortConnectedTwiceIsAnErrorNamingBothJoints) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "  - {name: L2, mass: 1, inertia: [0.01, 0.01, 0.01, 0, 0, 0]}\n"    // 13
                                              "joints:\n"                                                          // 14
                                              "  - {name: j1, type: revolute, parent: base.top, child: L1.tip}\n"  // 15
                                              "  - {name: j2, type: revolute, parent: L2, child: L1.tip}\n");      // 16
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 16, 5, "joint j2", {"port 'L1.tip' connected twice", "'j1'", "'j2'"})) << all(ds);
}

TEST(LoadScene, ModuleIncludedRecursivelyIsAnErrorNamingTheChainOfFiles) {
  TempDir t;
  const std::string top = t.write("top.yaml",
                                  "module: top\n"
                                  "ground: base\n"
                                  "links: [{name: base}]\n"
                                  "modules:\n"
                                  "  - {name: a, file: a.yaml}\n");
  const std::string a = t.write("a.yaml",
                                "module: a\n"
                                "modules:\n"
                                "  - {name: b, file: sub/b.yaml}\n");
  const std::string b = t.write("sub/b.yaml",
                                "module: b\n"
                                "modules:\n"
                                "  - {name: again, file: ../a.yaml}\n");  // line 3, the file at column 25
  const auto ds = loadErrors(top);
  ASSERT_EQ(ds.size(), 1u) << all(ds);
  const std::string chain = a + " -> " + b + " -> " + a;
  EXPECT_TRUE(reported(ds, b, 3, 25, "module a/b/again", {"included recursively", chain})) << all(ds);
}

TEST(LoadScene, MissingIncludedFileIsAnError) {
  TempDir t;
  const std::string p = t.write("s.yaml",
                                "module: top\n"
                                "ground: base\n"
                                "links: [{name: base}]\n"
                                "modules:\n"
                                "  - {name: wrist, file: wrsit.yaml}\n");
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 5, 25, "module wrist", {"'wrsit.yaml'", "not found"})) << all(ds);
}

TEST(LoadScene, DuplicateNamesAreErrors) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "  - name: L1\n"                                                 // 13
                                              "    ports: [{name: a}, {name: a}]\n"                            // 14
                                              "joints:\n"                                                      // 15
                                              "  - {name: j1, type: revolute, parent: base.top, child: L1}\n"  // 16
                                              "  - {name: j1, type: fixed, parent: L1.tip, child: base}\n");   // 17
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 13, 5, "link L1", {"duplicate link name 'L1'"})) << all(ds);
  EXPECT_TRUE(reported(ds, p, 17, 5, "joint j1", {"duplicate joint name 'j1'"})) << all(ds);
}

TEST(LoadScene, DuplicatePortNamesOnOneLinkAreAnError) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "  - name: L2\n"                         // 13
                                              "    ports: [{name: a}, {name: a}]\n");  // 14
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 14, 24, "port L2.a", {"duplicate port name 'a' on link 'L2'"})) << all(ds);
}

TEST(LoadScene, NonPositiveMassIsAnError) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "  - {name: L2, mass: 0}\n"                                    // 13
                                              "  - {name: L3, mass: -1.5, inertia: [1, 1, 1, 0, 0, 0]}\n");  // 14
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 13, 22, "link L2", {"mass must be positive", "got 0"})) << all(ds);
  EXPECT_TRUE(reported(ds, p, 14, 22, "link L3", {"mass must be positive", "got -1.5"})) << all(ds);
}

TEST(LoadScene, InertiaThatIsNotPositiveDefiniteIsAnError) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "  - name: L2\n"                       // 13
                                              "    mass: 1\n"                        // 14
                                              "    inertia: [1, 1, 1, 2, 0, 0]\n");  // 15
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 15, 14, "link L2", {"link 'L2'", "not positive definite"})) << all(ds);
}

TEST(LoadScene, InertiaBreakingTheTriangleInequalityIsAnError) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "  - name: L2\n"                       // 13
                                              "    mass: 1\n"                        // 14
                                              "    inertia: [1, 1, 3, 0, 0, 0]\n");  // 15
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 15, 14, "link L2", {"link 'L2'", "triangle inequality"})) << all(ds);
}

TEST(LoadScene, InertiaCheckWarnTurnsATriangleInequalityViolationIntoAWarning) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "  - name: L2\n"                     // 13
                                              "    mass: 1\n"                      // 14
                                              "    inertia: [1, 1, 3, 0, 0, 0]\n"  // 15
                                              "    inertia_check: warn\n");        // 16
  const Scene s = loadScene(p);
  const FlatGraph g = flatten(s);
  ASSERT_EQ(g.warnings.size(), 1u);
  EXPECT_TRUE(reported(g.warnings, p, 13, 5, "link L2", {"triangle inequality", "inertia_check is warn"}))
      << all(g.warnings);
}

TEST(LoadScene, ZeroAxisIsAnError) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "joints:\n"                // 13
                                              "  - name: j1\n"           // 14
                                              "    type: revolute\n"     // 15
                                              "    parent: base.top\n"   // 16
                                              "    child: L1\n"          // 17
                                              "    axis: [0, 0, 0]\n");  // 18
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 18, 11, "joint j1", {"axis of joint 'j1' is zero"})) << all(ds);
}

TEST(LoadScene, MeshWhoseFileDoesNotExistIsAnError) {
  TempDir t;
  const std::string p = t.write("scenes/s.yaml", std::string(kArmHead) + "    mesh: {file: ../assets/l1.stl}\n");  // 13
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 13, 18, "link L1", {"mesh file '../assets/l1.stl'", "does not exist"})) << all(ds);
  // Resolved against the including file's directory, the same text finds the file.
  t.write("assets/l1.stl", "solid l1\nendsolid l1\n");
  const Scene s = loadScene(p);
  ASSERT_EQ(s.top.links[1].visuals.size(), 1u);
  EXPECT_TRUE(fs::equivalent(s.top.links[1].visuals[0].resolved, t.path("assets/l1.stl")));
}

// A scene including a wrist module whose gateway is "flange".
void writeWristScene(const TempDir& t, const std::string& child) {
  t.write("wrist.yaml",
          "module: wrist\n"
          "links:\n"
          "  - {name: L1, mass: 1, inertia: [0.01, 0.01, 0.01, 0, 0, 0], ports: [{name: top}]}\n"
          "gateways:\n"
          "  - {name: flange, port: L1.top}\n");
  t.write("s.yaml", std::string(kArmHead) +
                        "modules:\n"                             // 13
                        "  - {name: wrist, file: wrist.yaml}\n"  // 14
                        "joints:\n"                              // 15
                        "  - {name: j2, type: revolute, parent: L1.tip, child: " +
                        child + "}\n");  // 16
}

TEST(LoadScene, ReferenceFromOutsideToAnInnerElementOfAModuleNamesBoth) {
  TempDir t;
  writeWristScene(t, "wrist.L1");
  auto ds = loadErrors(t.path("s.yaml"));
  EXPECT_TRUE(reported(
      ds, t.path("s.yaml"), 16, 5, "joint j2",
      {"joint 'j2' child 'wrist.L1'", "inner link 'L1'", "module 'wrist'", "gateways of module 'wrist': 'flange'"}))
      << all(ds);
  writeWristScene(t, "wrist.L1.top");
  ds = loadErrors(t.path("s.yaml"));
  EXPECT_TRUE(reported(ds, t.path("s.yaml"), 16, 5, "joint j2",
                       {"joint 'j2' child 'wrist.L1.top'", "port 'L1.top'", "module 'wrist'", "'flange'"}))
      << all(ds);
  writeWristScene(t, "wrist.flange");
  const FlatGraph g = flatten(loadScene(t.path("s.yaml")));
  EXPECT_GE(g.findLink("wrist/L1"), 0);
}

TEST(LoadScene, AnglesAreReadFromDegKeysAndDegMapsAndAxesAreNormalised) {
  TempDir t;
  const std::string p =
      t.write("s.yaml",
              "module: m\n"
              "ground: base\n"
              "links:\n"
              "  - name: base\n"
              "    ports:\n"
              "      - {name: a, rpy_deg: [0, 0, 90]}\n"
              "      - {name: b, rpy: [0, 0, {deg: 90}]}\n"
              "      - {name: c, rpy: {deg: [0, 0, 90]}}\n"
              "      - {name: d, rpy: [0, 0, 1.5707963267948966]}\n"
              "  - {name: L1, mass: 1, inertia: [0.3, 0.2, 0.4, 0.01, 0.02, 0.03]}\n"
              "joints:\n"
              "  - {name: j1, type: revolute, parent: base, child: L1, axis: [0, 3, 4],\n"
              "     initial: {deg: 30}, limits: {lower_deg: -90, upper: 1, velocity: 2, effort: 10}}\n");
  const Scene s = loadScene(p);
  const auto& ports = s.top.links[0].ports;
  ASSERT_EQ(ports.size(), 4u);
  for (const Port& q : ports) EXPECT_TRUE(q.pose.isApprox(ports[3].pose, 1e-15)) << q.name;
  const Joint& j = s.top.joints[0];
  EXPECT_DOUBLE_EQ(j.axis.norm(), 1.0);
  EXPECT_NEAR((j.axis - Vec3(0, 0.6, 0.8)).norm(), 0, 1e-15);
  EXPECT_DOUBLE_EQ(j.initial, std::numbers::pi / 6);
  EXPECT_DOUBLE_EQ(j.limits.lower, -std::numbers::pi / 2);
  EXPECT_EQ(j.limits.upper, 1.0);
  EXPECT_EQ(j.limits.velocity, 2.0);
  EXPECT_EQ(j.limits.effort, 10.0);
  // [ixx iyy izz ixy ixz iyz] is the symmetric tensor [[ixx ixy ixz] [ixy iyy iyz] [ixz iyz izz]].
  Mat3 I;
  I << 0.3, 0.01, 0.02, 0.01, 0.2, 0.03, 0.02, 0.03, 0.4;
  EXPECT_EQ(s.top.links[1].inertia.I_com, I);
}

TEST(LoadScene, ErrorsInSeveralFilesAreAllReported) {
  TempDir t;
  t.write("w.yaml", "module: w\nlinks:\n  - {name: L1, colour: red}\n");
  const std::string p = t.write("s.yaml",
                                "module: m\n"
                                "ground: base\n"
                                "links: [{name: base, mass: nope}]\n"
                                "modules: [{name: w, file: w.yaml}]\n");
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 3, 28, "link base", {"must be a number"})) << all(ds);
  EXPECT_TRUE(reported(ds, t.path("w.yaml"), 3, 16, "link w/L1", {"unknown key 'colour'"})) << all(ds);
}

// ---- saving

// A scene with everything the format has: sub-modules from files (one nested, one inline), a
// rotated port at pitch 90° (the rpy singularity), meshes, limits, levels, transmission
// elements, a spherical joint and numbers that are not short decimals.
void writeRichScene(const TempDir& t) {
  t.write("assets/l1.stl", "solid l1\nendsolid l1\n");
  t.write("scenes/hand.yaml",
          "module: hand\n"
          "level: low\n"
          "links:\n"
          "  - {name: palm, mass: 0.3, com: [0.01, 0, 0.02], inertia: [1e-4, 2e-4, 2.5e-4, 1e-6, 0, 0],\n"
          "     ports: [{name: wrist, rpy_deg: [10, 90, 20]}, {name: f1, xyz: [0.02, 0.01, 0.05]}]}\n"
          "  - {name: finger, mass: 0.05, inertia: [1e-6, 1e-6, 1e-6, 0, 0, 0]}\n"
          "joints:\n"
          "  - {name: jf, type: prismatic, parent: palm.f1, child: finger, axis: [1, 0, 0],\n"
          "     limits: {lower: 0, upper: 0.04, effort: 20}}\n"
          "gateways:\n"
          "  - {name: mount, port: palm.wrist}\n");
  t.write("scenes/arm.yaml",
          "module: arm_type\n"
          "links:\n"
          "  - name: L1\n"
          "    mass: 3.3\n"
          "    com: [0.1, 0.2, 0.30000000000000004]\n"
          "    inertia: [0.05, 0.06, 0.07, 0.001, 0.002, 0.003]\n"
          "    mesh: {file: ../assets/l1.stl, scale: [0.001, 0.001, 0.001], xyz: [0, 0, 0.1], rpy: [0.1, 0.2, 0.3]}\n"
          "    ports:\n"
          "      - {name: tip, xyz: [0.4318, 0, 0], rpy: [-1.5707963267948966, 0, 0]}\n"
          "      - {name: odd, xyz: [0.1, 0.2, 0.3], rpy: [3.1, -1.2, -2.9]}\n"
          "  - {name: gear, role: transmission, host: L1, mass: 0.2, inertia: [1e-4, 1e-4, 1.5e-4, 0, 0, 0]}\n"
          "  - {name: nut, mass: 0.1, inertia: [1e-5, 1e-5, 1e-5, 0, 0, 0]}\n"
          "joints:\n"
          "  - {name: jg, type: revolute, parent: L1.odd, child: gear, role: transmission, host: L1,\n"
          "     actuation: motor, axis: [1, 1, 0]}\n"
          "  - {name: jw, type: spherical, parent: L1.tip, child: hand.mount,\n"
          "     limits: {lower_deg: -45, upper_deg: 45}}\n"
          "  - {name: js, type: screw, parent: L1, child: nut, pitch: 0.002, initial: 0.1}\n"
          "  - {name: jn, type: fixed, parent: nut, child: inner.plate}\n"
          "  - {name: jc, type: revolute, parent: nut, child: inner.clip, axis: [0, 1, 0]}\n"
          "modules:\n"
          "  - {name: hand, file: hand.yaml}\n"
          "  - name: inner\n"
          "    level: kinematic\n"
          "    links: [{name: plate}, {name: clip, ports: [{name: p, xyz: [0, 0, -0.01]}]}]\n"
          "    gateways: [{name: plate, port: plate}, {name: clip, port: clip.p}]\n"
          "  - name: nutmod\n"
          "    links: []\n"
          "gateways:\n"
          "  - {name: base, port: L1}\n");
  t.write("scenes/robot.yaml",
          "module: robot\n"
          "ground: world\n"
          "level: intermediate\n"
          "links:\n"
          "  - name: world\n"
          "    ports: [{name: table, xyz: [0.5, -0.25, 0.75], rpy_deg: [0, 0, 45]}]\n"
          "modules:\n"
          "  - {name: arm, file: arm.yaml, level: high}\n"
          "joints:\n"
          "  - {name: j1, type: revolute, parent: world.table, child: arm.base,\n"
          "     limits: {lower_deg: -160, upper_deg: 160, velocity: 2.5, effort: 97.6}, initial_deg: 5}\n");
}

void expectSameGraph(const FlatGraph& a, const FlatGraph& b) {
  ASSERT_EQ(a.modules.size(), b.modules.size());
  for (size_t i = 0; i < a.modules.size(); ++i) {
    EXPECT_EQ(a.modules[i].path, b.modules[i].path);
    EXPECT_EQ(a.modules[i].parent, b.modules[i].parent);
    EXPECT_EQ(a.modules[i].level, b.modules[i].level) << a.modules[i].path;
    EXPECT_EQ(a.modules[i].gateways, b.modules[i].gateways);
  }
  ASSERT_EQ(a.links.size(), b.links.size());
  EXPECT_EQ(a.ground, b.ground);
  for (size_t i = 0; i < a.links.size(); ++i) {
    const FlatLink &x = a.links[i], &y = b.links[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.module, y.module);
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.host, y.host);
    EXPECT_EQ(x.has_inertia, y.has_inertia);
    EXPECT_EQ(x.inertia.mass, y.inertia.mass) << x.name;
    EXPECT_EQ(x.inertia.com, y.inertia.com) << x.name;
    EXPECT_EQ(x.inertia.I_com, y.inertia.I_com) << x.name;
    ASSERT_EQ(x.ports.size(), y.ports.size());
    for (size_t k = 0; k < x.ports.size(); ++k) {
      EXPECT_EQ(x.ports[k].name, y.ports[k].name);
      EXPECT_TRUE(x.ports[k].pose.isApprox(y.ports[k].pose, 1e-15)) << x.name << "." << x.ports[k].name;
    }
    for (const auto& [xs, ys] : {std::pair{&x.visuals, &y.visuals}, std::pair{&x.collisions, &y.collisions}}) {
      ASSERT_EQ(xs->size(), ys->size()) << x.name;
      for (size_t k = 0; k < xs->size(); ++k) {
        const MeshRef &xm = (*xs)[k], &ym = (*ys)[k];
        EXPECT_EQ(xm.kind, ym.kind) << x.name;
        if (xm.kind == ShapeKind::File) EXPECT_TRUE(fs::equivalent(xm.resolved, ym.resolved));
        EXPECT_EQ(xm.scale, ym.scale);
        EXPECT_EQ(xm.size, ym.size);
        EXPECT_TRUE(xm.offset.isApprox(ym.offset, 1e-15));
      }
    }
  }
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (size_t i = 0; i < a.joints.size(); ++i) {
    const FlatJoint &x = a.joints[i], &y = b.joints[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.type, y.type);
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.host, y.host);
    EXPECT_EQ(x.module, y.module);
    EXPECT_EQ(x.parent_link, y.parent_link);
    EXPECT_EQ(x.child_link, y.child_link);
    EXPECT_TRUE(x.parent_port.isApprox(y.parent_port, 1e-15)) << x.name;
    EXPECT_TRUE(x.child_port.isApprox(y.child_port, 1e-15)) << x.name;
    EXPECT_LE((x.axis - y.axis).cwiseAbs().maxCoeff(), 1e-15) << x.name;
    EXPECT_EQ(x.pitch, y.pitch);
    EXPECT_EQ(x.limits.lower, y.limits.lower) << x.name;
    EXPECT_EQ(x.limits.upper, y.limits.upper) << x.name;
    EXPECT_EQ(x.limits.velocity, y.limits.velocity) << x.name;
    EXPECT_EQ(x.limits.effort, y.limits.effort) << x.name;
    EXPECT_EQ(x.actuation, y.actuation) << x.name;
    EXPECT_EQ(x.initial, y.initial) << x.name;
  }
}

TEST(SaveScene, LoadSaveLoadGivesTheSameFlattenedGraph) {
  TempDir t;
  writeRichScene(t);
  const Scene first = loadScene(t.path("scenes/robot.yaml"));
  const FlatGraph g1 = flatten(first);
  ASSERT_EQ(g1.modules.size(), 5u);
  EXPECT_EQ(g1.modules[g1.findModule("arm/hand")].level, Level::Low);
  EXPECT_EQ(g1.modules[g1.findModule("arm/inner")].level, Level::Kinematic);
  EXPECT_EQ(g1.modules[g1.findModule("arm/nutmod")].level, Level::High);  // inherited from arm
  fs::create_directories(t.dir() / "copy");
  saveScene(first, t.path("copy/robot.yaml"));
  // Save As elsewhere writes the top file only: its include entry still reaches the module
  // files, which did not change and are not copied.
  EXPECT_FALSE(fs::exists(t.path("copy/arm.yaml")));
  EXPECT_NE(readText(t.path("copy/robot.yaml")).find("file: ../scenes/arm.yaml"), std::string::npos);
  const Scene second = loadScene(t.path("copy/robot.yaml"));
  expectSameGraph(g1, flatten(second));
  // Saving what was loaded from the copy writes the same text again.
  const std::string text = readText(t.path("copy/robot.yaml"));
  saveScene(second, t.path("copy/robot.yaml"));
  EXPECT_EQ(readText(t.path("copy/robot.yaml")), text);
  // Overrides apply to the reloaded scene just as to the original.
  expectSameGraph(flatten(first, {{"arm", Level::Low}}), flatten(second, {{"arm", Level::Low}}));
}

// Names a YAML reader would take for something else when written bare (an indicator first, ": "
// or " #" inside, a null or number spelling, blanks at an end, control characters) are saved so
// that the reader (libfyaml, another parser than the writer) gives back the same strings: as
// link names in block maps; as port names, contact ends and contact reasons in flow maps.
TEST(SaveScene, NamesThatNeedQuotingReadBackAsTheSameStrings) {
  // Names hold no '.' or '/' (the loader refuses them there); a reason may.
  const std::vector<std::string> names = {
      "a: b", "x #y", "-lead", "- item", "null", "~", " pad", "pad ", "tab\there", "new\nline", "quote\"s",
      "back\\slash", "[x]", "{y}", "a,b", "\xC3\xBCn\xC3\xAF" "code", "*star", "&amp", "!bang", "%pct", "@at",
      "`tick", "'single", "?q", ": c", "#hash", "true", "123", "a:b", "end:", "--- doc", "ctl\x01\x7F", "cr\rlf",
      "nel\xC2\x85", "bom\xEF\xBB\xBF", "nbsp\xC2\xA0"};
  const std::vector<std::string> reasons = {".inf", "-.inf", ".nan", "1.5", "...", "... end", "a.b: c"};
  Scene s;
  s.top.name = "names";
  s.ground = "base";
  Link base;
  base.name = "base";
  for (size_t i = 0; i < names.size(); ++i)
    base.ports.push_back({names[i], SE3(Mat3::Identity(), Vec3(0.0, 0.0, 0.01 * static_cast<double>(i))), {}});
  s.top.links.push_back(base);
  for (size_t i = 0; i < names.size(); ++i) {
    Link l;
    l.name = names[i];
    s.top.links.push_back(l);
    s.top.allowed_contacts.push_back({"base", names[i], names[i], {}});
  }
  for (const std::string& r : reasons) s.top.allowed_contacts.push_back({"base", names[0], r, {}});
  TempDir t;
  saveScene(s, t.path("names.yaml"));
  const Scene back = loadScene(t.path("names.yaml"));
  ASSERT_EQ(back.top.links.size(), names.size() + 1);
  ASSERT_EQ(back.top.links[0].ports.size(), names.size());
  ASSERT_EQ(back.top.allowed_contacts.size(), names.size() + reasons.size());
  for (size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(back.top.links[i + 1].name, names[i]);
    EXPECT_EQ(back.top.links[0].ports[i].name, names[i]);
    EXPECT_EQ(back.top.allowed_contacts[i].b, names[i]);
    EXPECT_EQ(back.top.allowed_contacts[i].reason, names[i]);
  }
  for (size_t i = 0; i < reasons.size(); ++i) EXPECT_EQ(back.top.allowed_contacts[names.size() + i].reason, reasons[i]);
  // What YAML reads as the same string stays bare, as yaml-cpp wrote it.
  const std::string text = readText(t.path("names.yaml"));
  for (const char* bare : {"  - name: -lead\n", "  - name: true\n", "  - name: 123\n", "  - name: a:b\n",
                           "  - name: ?q\n", "  - name: \xC3\xBCn\xC3\xAF" "code\n", "reason: .inf}"})
    EXPECT_NE(text.find(bare), std::string::npos) << bare;
}

TEST(SaveScene, SavingInPlaceKeepsTheSceneAndLeavesNoTemporaryFiles) {
  TempDir t;
  writeRichScene(t);
  const Scene first = loadScene(t.path("scenes/robot.yaml"));
  saveScene(first, t.path("scenes/robot.yaml"));
  expectSameGraph(flatten(first), flatten(loadScene(t.path("scenes/robot.yaml"))));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(t.dir() / "scenes")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"arm.yaml", "hand.yaml", "robot.yaml"}));
}

TEST(SaveScene, SavingIntoANonexistentDirectoryThrowsNamingTheFile) {
  TempDir t;
  writeRichScene(t);
  const Scene s = loadScene(t.path("scenes/robot.yaml"));
  const std::string target = t.path("nowhere/robot.yaml");
  try {
    saveScene(s, target);
    FAIL() << "saveScene did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(t.dir() / "nowhere"));
}

TEST(SaveScene, SavingOverAFileInAReadOnlyDirectoryThrowsAndKeepsTheOldFile) {
  TempDir t;
  writeRichScene(t);
  const Scene s = loadScene(t.path("scenes/robot.yaml"));
  const std::string old_text = readText(t.path("scenes/robot.yaml"));
  fs::permissions(t.dir() / "scenes", fs::perms::owner_read | fs::perms::owner_exec, fs::perm_options::replace);
  {
    // Privileged users write anyway; then the case cannot be made here.
    std::ofstream probe(t.path("scenes/probe"));
    if (probe) {
      probe.close();
      fs::remove(t.path("scenes/probe"));
      fs::permissions(t.dir() / "scenes", fs::perms::owner_all, fs::perm_options::replace);
      GTEST_SKIP() << "running with privileges that ignore directory permissions";
    }
  }
  EXPECT_THROW(saveScene(s, t.path("scenes/robot.yaml")), std::runtime_error);
  fs::permissions(t.dir() / "scenes", fs::perms::owner_all, fs::perm_options::replace);
  EXPECT_EQ(readText(t.path("scenes/robot.yaml")), old_text);
}

TEST(SaveScene, FailingToWriteAnIncludedModuleLeavesEveryOldFileIntact) {
  TempDir t;
  t.write("out/robot.yaml", "old robot\n");
  t.write("out/arm.yaml", "old arm\n");
  writeRichScene(t);
  Scene s = loadScene(t.path("scenes/robot.yaml"));
  s.top.modules[0].modules[0].file = "missing_dir/hand.yaml";  // arm's hand goes where nothing can be written
  SaveOptions copy;  // the module files are copied beside the new top file (as the autosave does)
  copy.copy_modules = true;
  EXPECT_THROW(writeSave(planSave(s, t.path("out/robot.yaml"), copy)), std::runtime_error);
  EXPECT_EQ(readText(t.path("out/robot.yaml")), "old robot\n");
  EXPECT_EQ(readText(t.path("out/arm.yaml")), "old arm\n");
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(t.dir() / "out")) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2u);  // no temporaries left behind
}

// ---- springs and named motions

// The arm with a joint, a linear balancer, a gas spring and a torsional spring, and a motion.
const char* const kSprungArm =
    "joints:\n"
    "  - {name: j1, type: revolute, parent: base.top, child: L1, axis: [0, 1, 0]}\n"
    "springs:\n"
    "  - {name: bal, type: linear, a: base.top, b: L1.tip, stiffness: 2000, damping: 10, rest_length: 0.3, preload: 50}\n"
    "  - {name: gas, type: gas, a: base, b: L1.tip, table: {length: [0.2, 0.5, 0.8], force: [900, 700, 400]}}\n"
    "  - {name: tor, type: torsional, joint: j1, stiffness: 40, rest_deg: 10}\n"
    "motions:\n"
    "  - {name: swing, file: swing.yaml}\n";

const char* const kSwing = "joints: [j1]\nsegments:\n  - {to_deg: [30], duration: 1}\n";

TEST(Springs, ActAtTheLowLevelOnlyWithTheirEndsResolvedOnTheLinks) {
  TempDir t;
  t.write("swing.yaml", kSwing);
  const std::string p = t.write("s.yaml", std::string(kArmHead) + kSprungArm);
  const Scene scene = loadScene(p);
  EXPECT_TRUE(compile(flatten(scene)).springs.empty());  // high level: transmission elements absent
  const Model low = compile(flatten(scene, {{"", Level::Low}}));
  ASSERT_EQ(low.springs.size(), 3u);
  const SpringDamper& bal = low.springs[0];
  EXPECT_FALSE(bal.torsional);
  EXPECT_EQ(low.link_name[bal.link_a], "base");
  EXPECT_EQ(low.link_name[bal.link_b], "L1");
  EXPECT_TRUE(bal.point_a.isApprox(Vec3(0, 0, 0.5)));
  EXPECT_TRUE(bal.point_b.isApprox(Vec3(0.4, 0, 0)));
  EXPECT_EQ(low.springs[1].table_force.size(), 3u);
  EXPECT_TRUE(low.springs[2].torsional);
  EXPECT_NEAR(low.springs[2].rest, 10 * M_PI / 180, 1e-15);
  EXPECT_EQ(low.q_name[low.springs[2].q], "j1");
}

TEST(Springs, BadSpringsAreErrorsNamingTheSpring) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "joints:\n"
                                              "  - {name: j1, type: revolute, parent: base.top, child: L1}\n"
                                              "springs:\n"
                                              "  - {name: a, type: linaer, a: base, b: L1}\n"
                                              "  - {name: b, type: gas, a: base, b: L1}\n"
                                              "  - {name: c, type: torsional, joint: j9}\n"
                                              "  - {name: d, type: linear, a: base, b: L1, stiffness: -5}\n");
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 16, 21, "spring a", {"unknown spring type 'linaer'", "did you mean 'linear'"})) << all(ds);
  EXPECT_TRUE(reported(ds, p, 17, 5, "spring b", {"gas spring", "table"})) << all(ds);
  EXPECT_TRUE(reported(ds, p, 19, 56, "spring d", {"stiffness", "must not be negative"})) << all(ds);
}

TEST(Springs, ATorsionalSpringOnAJointTheModuleDoesNotHaveIsAnError) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) +
                                              "joints:\n"
                                              "  - {name: j1, type: revolute, parent: base.top, child: L1}\n"
                                              "springs:\n"
                                              "  - {name: c, type: torsional, joint: j2, stiffness: 1}\n");
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 16, 5, "spring c", {"joint 'j2'", "did you mean 'j1'"})) << all(ds);
}

TEST(Springs, SpringsAndNamedMotionsSurviveSaveAndLoad) {
  TempDir t;
  t.write("swing.yaml", kSwing);
  const Scene scene = loadScene(t.write("s.yaml", std::string(kArmHead) + kSprungArm));
  fs::create_directories(t.dir() / "copy");
  const std::string copy = t.path("copy/s.yaml");
  saveScene(scene, copy);
  const Scene again = loadScene(copy);
  const Model a = compile(flatten(scene, {{"", Level::Low}})), b = compile(flatten(again, {{"", Level::Low}}));
  ASSERT_EQ(a.springs.size(), b.springs.size());
  for (size_t i = 0; i < a.springs.size(); ++i) {
    EXPECT_EQ(a.springs[i].name, b.springs[i].name);
    EXPECT_EQ(a.springs[i].stiffness, b.springs[i].stiffness);
    EXPECT_EQ(a.springs[i].rest, b.springs[i].rest);
    EXPECT_EQ(a.springs[i].preload, b.springs[i].preload);
    EXPECT_EQ(a.springs[i].table_length, b.springs[i].table_length);
    EXPECT_TRUE(a.springs[i].point_b.isApprox(b.springs[i].point_b, 0));
  }
  ASSERT_EQ(again.motions.size(), 1u);
  EXPECT_EQ(again.motions[0].name, "swing");
  EXPECT_TRUE(fs::equivalent(again.motions[0].resolved, t.path("swing.yaml")));
}

TEST(NamedMotions, AMissingMotionFileIsAnErrorNamingIt) {
  TempDir t;
  const std::string p = t.write("s.yaml", std::string(kArmHead) + kSprungArm);
  const auto ds = loadErrors(p);
  EXPECT_TRUE(reported(ds, p, 20, 25, "motion swing", {"motion file 'swing.yaml' not found"})) << all(ds);
}

}  // namespace
}  // namespace rs
