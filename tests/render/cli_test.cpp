// The command line a designer meets, through the built `rstation` binary: coordinates by name
// at any level, `info` saying the positional order, `ik` on a 3-DoF SCARA reaching a target
// pasted from `fk` (position only, said so), gateway names as frames, units per joint type in
// `dynamics` and its CSV (read back by `plot --y` with or without the unit), the URDF import
// error naming its opt-out flag, one default design margin, and the virtual plant: `simulate`
// and `modes` on the HR120's elastic drives.
#include "engine/collide/interference.hpp"
#include "render_test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// A directory of this test's own (CTest runs the tests of one file at the same time).
fs::path testDir() {
  const fs::path d = fs::path(RSTATION_BINARY_DIR) / "cli_test" /
                     ::testing::UnitTest::GetInstance()->current_test_info()->name();
  fs::create_directories(d);
  return d;
}

std::string scene(const std::string& name) { return std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name; }

/// What one run of the binary did.
struct CliRun {
  int status = -1;
  std::string out, err;
};

/// Runs `rstation ARGS` (shell words), capturing stdout, stderr and the exit status.
CliRun rstation(const std::string& args) {
  static int count = 0;
  const fs::path err_file = testDir() / ("stderr_" + std::to_string(count++) + ".txt");
  const std::string cmd = std::string(RSTATION_BINARY_DIR) + "/app/rstation " + args + " 2>" + err_file.string();
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  for (size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::ostringstream s;
  s << in.rdbuf();
  r.err = s.str();
  return r;
}

/// A 3-DoF SCARA: shoulder J1 and elbow J2 about z (0.35 m and 0.25 m arms), quill J3
/// prismatic along −z; its tool point has 3 degrees of freedom, its orientation (yaw = J1 + J2)
/// follows from them.
std::string scaraScene() {
  const fs::path path = testDir() / "scara.yaml";
  std::ofstream(path) << R"(module: scara
ground: base
links:
  - name: base
    ports: [{name: top, xyz: [0, 0, 0.4]}]
  - {name: arm1, mass: 4, com: [0.17, 0, 0], inertia: [0.01, 0.05, 0.05, 0, 0, 0], ports: [{name: elbow, xyz: [0.35, 0, 0]}]}
  - {name: arm2, mass: 2, com: [0.12, 0, 0], inertia: [0.005, 0.02, 0.02, 0, 0, 0], ports: [{name: quill, xyz: [0.25, 0, 0]}]}
  - {name: quill, mass: 1, com: [0, 0, -0.1], inertia: [0.004, 0.004, 0.0005, 0, 0, 0], ports: [{name: tool, xyz: [0, 0, -0.2]}]}
joints:
  - {name: J1, type: revolute, parent: base.top, child: arm1, axis: [0, 0, 1], limits: {lower_deg: -150, upper_deg: 150}}
  - {name: J2, type: revolute, parent: arm1.elbow, child: arm2, axis: [0, 0, 1], limits: {lower_deg: -140, upper_deg: 140}}
  - {name: J3, type: prismatic, parent: arm2.quill, child: quill, axis: [0, 0, -1], limits: {lower: 0, upper: 0.15}}
)";
  return path.string();
}

/// A point-to-point move of the SCARA, 1 s.
std::string scaraProfile() {
  const fs::path path = testDir() / "scara_move.yaml";
  std::ofstream(path) << "{joints: [J1, J2, J3], start: [0, 0.3, 0], segments: [{to: [1.0, -0.8, 0.12], duration: 1.0}]}\n";
  return path.string();
}

/// The cells of the row of `frame` in fk's text table.
std::vector<std::string> fkRow(const std::string& text, const std::string& frame) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream cells(line);
    std::vector<std::string> row;
    for (std::string c; cells >> c;) row.push_back(c);
    if (!row.empty() && row[0] == frame) return row;
  }
  return {};
}

TEST(CliCoordinates, NamedValuesSetThoseJointsAtTheLowLevelAndLeaveTheRestAtTheAssemblyPose) {
  const std::string low = scene("hr120.yaml") + " --set base=low --set wrist=low";
  const CliRun info = rstation("info " + low + " --json");
  ASSERT_EQ(info.status, 0) << info.err;
  const json i = json::parse(info.out);
  // At the low level the main joints follow the motors: S is not among the independent ones.
  const auto& independent = i["q_order"]["independent"];
  EXPECT_EQ(std::find(independent.begin(), independent.end(), "base/S"), independent.end()) << independent;

  const CliRun assembly = rstation("fk " + low + " --deg --json --frame tool");
  ASSERT_EQ(assembly.status, 0) << assembly.err;
  const CliRun named = rstation("fk " + low + " --deg --json --frame tool --q 'S=30 L=-10'");
  ASSERT_EQ(named.status, 0) << named.err;
  const json a = json::parse(assembly.out)["q"], n = json::parse(named.out)["q"];
  EXPECT_NEAR(n["base/S"].get<double>(), 30.0, 1e-9);
  EXPECT_NEAR(n["base/L"].get<double>(), -10.0, 1e-9);
  // The other main joints stay where the assembly pose has them.
  for (const char* other : {"base/U", "wrist/R1", "wrist/B", "wrist/R2"})
    EXPECT_NEAR(n[other].get<double>(), a[other].get<double>(), 1e-9) << other;
  // Full names too, and the same pose at the high level (where S, L are independent).
  const CliRun full = rstation("fk " + low + " --deg --json --frame tool --q 'base/S=30 base/L = -10'");
  ASSERT_EQ(full.status, 0) << full.err;
  const CliRun high = rstation("fk " + scene("hr120.yaml") + " --deg --json --frame tool --q 'S=30 L=-10'");
  ASSERT_EQ(high.status, 0) << high.err;
  const json p_full = json::parse(full.out)["frames"][0]["position"], p_named = json::parse(named.out)["frames"][0]["position"],
             p_high = json::parse(high.out)["frames"][0]["position"];
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(p_full[k].get<double>(), p_named[k].get<double>(), 1e-12);
    EXPECT_NEAR(p_high[k].get<double>(), p_named[k].get<double>(), 1e-9) << "the tool where the high level has it";
  }
}

TEST(CliCoordinates, AnUnknownNameOrNamesMixedWithNumbersAreUsageErrors) {
  const std::string low = scene("hr120.yaml") + " --set base=low --set wrist=low";
  const CliRun unknown = rstation("fk " + low + " --deg --q 'J1=30'");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("no coordinate 'J1'"), std::string::npos) << unknown.err;
  const CliRun typo = rstation("fk " + low + " --deg --q 'base/Ss=30'");
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.err.find("did you mean 'base/S'"), std::string::npos) << typo.err;
  const CliRun mixed = rstation("fk " + low + " --deg --q 'S=30 10'");
  EXPECT_EQ(mixed.status, 2);
  EXPECT_NE(mixed.err.find("mixes NAME=VALUE"), std::string::npos) << mixed.err;
  const CliRun twice = rstation("fk " + low + " --q 'S=0.1 base/S=0.2'");
  EXPECT_EQ(twice.status, 2);
  EXPECT_NE(twice.err.find("given twice"), std::string::npos) << twice.err;
  // render and interference take the same --q.
  const CliRun interference = rstation("interference " + low + " --q 'J1=30'");
  EXPECT_EQ(interference.status, 2);
  EXPECT_NE(interference.err.find("no coordinate 'J1'"), std::string::npos) << interference.err;
}

TEST(CliCoordinates, InfoSaysThePositionalOrderAndBothPositionalFormsStillWork) {
  const std::string low = scene("hr120.yaml") + " --set base=low --set wrist=low";
  const CliRun info = rstation("info " + low);
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("--q by position: every coordinate ("), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("or the independent ones ("), std::string::npos) << info.out;
  const json order = json::parse(rstation("info " + low + " --json").out)["q_order"];
  const size_t nq = order["all"].size(), nu = order["independent"].size();
  ASSERT_GT(nq, nu);
  // The independent ones by position, all zero but the first (a motor) at 0.5 rad.
  std::string values = "0.5";
  for (size_t c = 1; c < nu; ++c) values += " 0";
  const CliRun by_position = rstation("fk " + low + " --json --q '" + values + "'");
  ASSERT_EQ(by_position.status, 0) << by_position.err;
  const std::string first = order["independent"][0];
  EXPECT_NEAR(json::parse(by_position.out)["q"][first].get<double>(), 0.5, 1e-12);
  // The same pose by name.
  const CliRun by_name = rstation("fk " + low + " --json --q '" + first + "=0.5'");
  ASSERT_EQ(by_name.status, 0) << by_name.err;
  EXPECT_EQ(json::parse(by_name.out)["frames"], json::parse(by_position.out)["frames"]) << "same pose, two spellings";
  // A wrong count names both orders.
  const CliRun wrong = rstation("fk " + low + " --q '1 2'");
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.err.find("the independent ones: " + first), std::string::npos) << wrong.err;
}

TEST(CliIk, AScaraReachesATargetPastedFromFkPositionOnlyAndSaysSo) {
  const std::string s = scaraScene();
  const CliRun fk = rstation("fk " + s + " --deg --q '40 -65 0.08' --frame quill.tool");
  ASSERT_EQ(fk.status, 0) << fk.err;
  const std::vector<std::string> row = fkRow(fk.out, "quill.tool");
  ASSERT_EQ(row.size(), 7u) << fk.out;
  const std::string target = row[1] + " " + row[2] + " " + row[3] + " " + row[4] + " " + row[5] + " " + row[6];
  const CliRun ik = rstation("ik " + s + " --deg --frame quill.tool --target '" + target + "' --json");
  EXPECT_EQ(ik.status, 0) << ik.out << ik.err;
  const json j = json::parse(ik.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["mode"], "position");
  EXPECT_EQ(j["chain_dof"], 3);
  EXPECT_NE(j["note"].get<std::string>().find("position only: the chain to quill.tool has 3 degrees of freedom"),
            std::string::npos) << j["note"];
  EXPECT_LT(j["error_position"].get<double>(), 1e-10);
  // The pasted orientation is reachable too, so the pose is fk's, elbow and all (the other
  // elbow, J2 = +65°, reaches the same point at another yaw).
  EXPECT_NEAR(j["q"]["J1"].get<double>(), 40.0, 1e-7);
  EXPECT_NEAR(j["q"]["J2"].get<double>(), -65.0, 1e-7);
  EXPECT_NEAR(j["q"]["J3"].get<double>(), 0.08, 1e-9);
  EXPECT_LT(j["error_rotation"].get<double>(), 1e-9);
  // The position alone ("x y z") with --position-only: reached, whichever elbow.
  const CliRun point = rstation("ik " + s + " --frame quill.tool --position-only --json --target '" + row[1] + " " +
                                row[2] + " " + row[3] + "'");
  EXPECT_EQ(point.status, 0) << point.out << point.err;
  EXPECT_LT(json::parse(point.out)["error_position"].get<double>(), 1e-10);
  EXPECT_NEAR(json::parse(point.out)["q"]["J3"].get<double>(), 0.08, 1e-9);
  // A point out of reach (0.35 + 0.25 m arms) still fails, exit 1.
  const CliRun far = rstation("ik " + s + " --frame quill.tool --target '0.7 0 0.12'");
  EXPECT_EQ(far.status, 1) << far.out << far.err;
  // In text, the note goes to stderr.
  const CliRun text = rstation("ik " + s + " --deg --frame quill.tool --target '" + target + "'");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.err.find("position only: the chain to quill.tool has 3 degrees of freedom"), std::string::npos)
      << text.err;
  // The full pose, asked for, still converges: fk's 12 digits keep the pasted pose consistent.
  const CliRun full = rstation("ik " + s + " --deg --frame quill.tool --full-pose --target '" + target + "' --json");
  EXPECT_EQ(full.status, 0) << full.out << full.err;
  EXPECT_EQ(json::parse(full.out)["mode"], "pose");
}

TEST(CliFrames, GatewayNamesAreFramesInFkAndIk) {
  const std::string s = scene("hr120.yaml");
  const CliRun tool = rstation("fk " + s + " --json --frame tool --q '0.2 -0.3 0.4 0.1 0.5 -0.2'");
  ASSERT_EQ(tool.status, 0) << tool.err;
  const CliRun flange = rstation("fk " + s + " --json --frame wrist.flange --q '0.2 -0.3 0.4 0.1 0.5 -0.2'");
  ASSERT_EQ(flange.status, 0) << flange.err;
  const json t = json::parse(tool.out)["frames"][0], f = json::parse(flange.out)["frames"][0];
  EXPECT_EQ(t["name"], f["name"]) << "the top's gateway 'tool' is the wrist's gateway 'flange'";
  EXPECT_EQ(t["matrix"], f["matrix"]);
  // The port they stand for, by its own name.
  const CliRun port = rstation("fk " + s + " --json --frame " + t["name"].get<std::string>() +
                            " --q '0.2 -0.3 0.4 0.1 0.5 -0.2'");
  ASSERT_EQ(port.status, 0) << port.err;
  EXPECT_EQ(json::parse(port.out)["frames"][0]["matrix"], t["matrix"]);
  // ik to the gateway, the target pasted from fk's text: a 6-DoF chain, the full pose.
  const CliRun text = rstation("fk " + s + " --frame tool --q '0.2 -0.3 0.4 0.1 0.5 -0.2'");
  const std::vector<std::string> row = fkRow(text.out, t["name"].get<std::string>());
  ASSERT_EQ(row.size(), 7u) << text.out;
  const CliRun ik = rstation("ik " + s + " --frame tool --json --target '" + row[1] + " " + row[2] + " " + row[3] + " " +
                          row[4] + " " + row[5] + " " + row[6] + "'");
  EXPECT_EQ(ik.status, 0) << ik.out << ik.err;
  EXPECT_EQ(json::parse(ik.out)["mode"], "pose");
  // An unknown frame suggests a gateway.
  const CliRun bad = rstation("fk " + s + " --frame tol");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("did you mean 'tool'"), std::string::npos) << bad.err;
}

TEST(CliUnits, APrismaticJointsForceIsInNewtonsAndTheCsvHeaderCarriesUnits) {
  const std::string csv = (testDir() / "scara.csv").string();
  const CliRun dyn = rstation("dynamics " + scaraScene() + " --profile " + scaraProfile() + " --samples 21 --csv " + csv);
  ASSERT_EQ(dyn.status, 0) << dyn.err;
  EXPECT_TRUE(std::regex_search(dyn.out, std::regex("J3 +force \\[N\\] "))) << dyn.out;
  EXPECT_TRUE(std::regex_search(dyn.out, std::regex("J1 +torque \\[N·m\\] "))) << dyn.out;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t [s],q_J1 [rad],qd_J1 [rad/s],qdd_J1 [rad/s²],tau_J1 [N·m],", 0), 0u) << header;
  EXPECT_NE(header.find(",q_J3 [m],qd_J3 [m/s],qdd_J3 [m/s²],tau_J3 [N]"), std::string::npos) << header;
  const json j = json::parse(rstation("dynamics " + scaraScene() + " --profile " + scaraProfile() + " --json").out);
  EXPECT_EQ(j["main_joints"]["J3"]["quantity"], "force");
  EXPECT_EQ(j["main_joints"]["J3"]["unit"], "N");
  EXPECT_EQ(j["main_joints"]["J1"]["unit"], "N·m");
  // The quill's 1 kg held up against gravity: about 9.8 N.
  EXPECT_GT(j["main_joints"]["J3"]["peak_force"].get<double>(), 5.0);
}

TEST(CliUnits, PlotTakesADynamicsColumnWithOrWithoutItsUnit) {
  RSTATION_REQUIRE_GL();
  const std::string csv = (testDir() / "scara.csv").string();
  ASSERT_EQ(rstation("dynamics " + scaraScene() + " --profile " + scaraProfile() + " --samples 21 --csv " + csv).status, 0);
  for (const std::string y : {"tau_J1", "'tau_J3 [N]'", "'tau_J1[N·m],tau_J2'"}) {
    const CliRun plot = rstation("plot " + csv + " --y " + y + " --size 200x150 -o " + (testDir() / "plot.png").string());
    EXPECT_EQ(plot.status, 0) << y << ": " << plot.err;
  }
  const CliRun wrong_unit = rstation("plot " + csv + " --y 'tau_J3 [N·m]' -o " + (testDir() / "bad.png").string());
  EXPECT_EQ(wrong_unit.status, 2) << "a column asked for in a unit it does not have";
}

TEST(CliImport, AnUnphysicalInertiaErrorNamesTheFlagThatAcceptsIt) {
  const CliRun r = rstation("import " + std::string(RSTATION_SOURCE_DIR) + "/tests/engine/exchange/data/bad_inertia.urdf -o " +
                         (testDir() / "out.yaml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("inertia is not physical"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--accept-unphysical-inertia"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(testDir() / "out.yaml")) << "nothing written";
}

TEST(CliMargin, InterferenceDefaultsToTheOneDesignMarginAndItsHelpSaysIt) {
  const CliRun r = rstation("interference " + scaraScene() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_DOUBLE_EQ(json::parse(r.out)["margin"].get<double>(), rs::kDefaultDesignMargin);
  const CliRun help = rstation("interference --help");
  EXPECT_NE(help.out.find("default " + std::to_string(static_cast<int>(rs::kDefaultDesignMargin * 1000 + 0.5)) + " mm"),
            std::string::npos) << help.out;
}

TEST(CliReport, TheReportLabelsAPrismaticJointsForceAndUsesTheOneDesignMargin) {
  const fs::path dir = testDir() / "report";
  const CliRun r = rstation("report " + scaraScene() + " --profile " + scaraProfile() + " --samples 21 -o " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream md_in(dir / "index.md");
  std::ostringstream md;
  md << md_in.rdbuf();
  EXPECT_NE(md.str().find("| J3 | force [N] |"), std::string::npos) << md.str();
  EXPECT_NE(md.str().find("| J1 | torque [N·m] |"), std::string::npos) << md.str();
  const std::string margin = "design margin " + std::to_string(static_cast<int>(rs::kDefaultDesignMargin * 1000 + 0.5)) + " mm";
  EXPECT_NE(md.str().find(margin), std::string::npos) << md.str();
  // A robot that is not the paper's case study: its captions say what they show, citing no paper.
  EXPECT_EQ(md.str().find("paper"), std::string::npos) << md.str();
  std::ifstream csv(dir / "dynamics_high.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find(",tau_J3 [N]"), std::string::npos) << header;
  EXPECT_NE(header.find(",q_J3 [m]"), std::string::npos) << header;
}

TEST(CliSimulate, TheHr120VibratesAfterThePickMotionOnItsElasticReducersAndHardlyWhenRigid) {
  // The paper's finding: the vibration comes from the transmissions. Rigid (high level) under
  // computed torque the tool stops where the reference does; on the catalogue reducers'
  // stiffness (intermediate level) it rings after the motion ends.
  const std::string s = scene("hr120.yaml");
  const CliRun high = rstation("simulate " + s + " --motion pick --level high --json");
  const CliRun elastic = rstation("simulate " + s + " --motion pick --level intermediate --json");
  ASSERT_EQ(high.status, 0) << high.err;
  ASSERT_EQ(elastic.status, 0) << elastic.err;
  const json h = json::parse(high.out), e = json::parse(elastic.out);
  EXPECT_TRUE(h["elastic"].empty());
  EXPECT_EQ(e["elastic"].size(), 6u);
  EXPECT_EQ(e["tool"]["frame"], "wrist/flange.tool");
  const double rh = h["tool"]["residual_vibration_mm"].get<double>(), re = e["tool"]["residual_vibration_mm"].get<double>();
  EXPECT_GT(re, 3.0 * rh) << "residual vibration: rigid " << rh << " mm, elastic " << re << " mm";
  EXPECT_GT(re, 0.02);
  EXPECT_LT(h["tool"]["peak_position_error_mm"].get<double>(), e["tool"]["peak_position_error_mm"].get<double>());
  EXPECT_EQ(e["control_periods"], 4500);  // 4.5 s at 1 kHz
  EXPECT_GE(e["steps_per_period"].get<int>(), 1);
  EXPECT_EQ(e["steps"].get<int>(), 4500 * e["steps_per_period"].get<int>());
  EXPECT_EQ(e["saturated_periods"], 0);
  EXPECT_GT(e["actuators"]["base/L"]["limit"].get<double>(), 0.0);  // the drive's catalogue motor × its ratio
}

TEST(CliSimulate, TheCsvHasASampleAPeriodWithUnits) {
  const std::string csv = (testDir() / "sim.csv").string();
  const CliRun run = rstation("simulate " + scene("hr120.yaml") + " --motion pick --level high --rate 250 --csv " + csv);
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t [s],q_base/S [rad],q_ref_base/S [rad],", 0), 0u) << header;
  EXPECT_NE(header.find(",tau_base/S [N·m],"), std::string::npos) << header;
  EXPECT_NE(header.find(",tool_error [mm],tool_angle_error [mrad]"), std::string::npos) << header;
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 1126);  // the start, then one a control period: 4.5 s at 250 Hz
}

TEST(CliModes, EachElasticJointOfTheIntermediateHr120GivesOneModeAndTheRigidHighLevelNone) {
  const std::string s = scene("hr120.yaml");
  const CliRun r = rstation("modes " + s + " --level intermediate --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["elastic"].size(), 6u);
  ASSERT_EQ(j["modes"].size(), j["elastic"].size());
  double last = 0.0;
  for (const json& m : j["modes"]) {
    EXPECT_GT(m["frequency"].get<double>(), last);  // positive, lowest first
    last = m["frequency"].get<double>();
  }
  // The first mode is the waist S on its RV-380N (the largest inertia on the softest reducer).
  EXPECT_NEAR(j["modes"][0]["main_joint_shape"]["base/S"].get<double>(), 1.0, 1e-9);
  const CliRun high = rstation("modes " + s + " --level high");
  ASSERT_EQ(high.status, 0) << high.err;
  EXPECT_NE(high.out.find("rigid with the motors held: it has no modes"), std::string::npos) << high.out;
}

TEST(CliModes, TheModeShapesAreDrawnSixToASheet) {
  RSTATION_REQUIRE_GL();
  const fs::path png = testDir() / "modes.png";
  const CliRun r = rstation("modes " + scene("hr120.yaml") + " --level intermediate --size 160x120 -o " + png.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("the first 6 mode shapes"), std::string::npos) << r.out;
  const rs::render::Image img = rs::render::readPng(png.string());
  EXPECT_EQ(img.width, 3 * 160);  // three to a row, two rows
  EXPECT_EQ(img.height, 2 * 120);
  EXPECT_EQ(rstation("modes " + scene("hr120.yaml") + " --size 10 -o " + png.string() + " --level intermediate").status, 2);
}

TEST(CliSimulate, AnUnknownLevelOrMotionIsBadInput) {
  const std::string s = scene("hr120.yaml");
  const CliRun level = rstation("simulate " + s + " --motion pick --level medium");
  EXPECT_EQ(level.status, 2);
  EXPECT_NE(level.err.find("unknown level 'medium'"), std::string::npos) << level.err;
  EXPECT_EQ(rstation("modes " + s + " --level medium").status, 2);
  EXPECT_EQ(rstation("simulate " + s + " --motion pick --ff-level medium").status, 2);
  const CliRun motion = rstation("simulate " + s + " --motion pik");
  EXPECT_EQ(motion.status, 2);
  EXPECT_NE(motion.err.find("did you mean 'pick'"), std::string::npos) << motion.err;
  const CliRun module = rstation("modes " + s + " --set wirst=low");
  EXPECT_EQ(module.status, 2);
  EXPECT_NE(module.err.find("did you mean 'wrist'"), std::string::npos) << module.err;
}

TEST(CliSimulate, TheBdfIntegratorFollowsRk4OnTheElasticHr120AndSaysWhatItTook) {
  // The intermediate HR120 (6 elastic joints, modes 16 to 177 Hz) along the pick, by CVODE's BDF
  // at its default tolerances and by RK4 at its own step (2 steps a period, within 3 nm of RK4 at
  // 32): the tool's peak error (1.3 mm), residual vibration and final error agree to 2 µm
  // (0.9 µm measured).
  const std::string s = scene("hr120.yaml");
  const CliRun bdf = rstation("simulate " + s + " --motion pick --level intermediate --integrator bdf --json");
  const CliRun rk4 = rstation("simulate " + s + " --motion pick --level intermediate --json");
  ASSERT_EQ(bdf.status, 0) << bdf.err;
  ASSERT_EQ(rk4.status, 0) << rk4.err;
  const json b = json::parse(bdf.out), r = json::parse(rk4.out);
  EXPECT_EQ(b["integrator"]["method"], "bdf");
  EXPECT_EQ(b["integrator"]["rtol"].get<double>(), 1e-8);  // the defaults
  EXPECT_EQ(b["integrator"]["atol"].get<double>(), 1e-9);
  EXPECT_GT(b["integrator"]["jacobians"].get<int>(), 0);
  EXPECT_EQ(r["integrator"]["method"], "rk4");
  EXPECT_EQ(b["steps_per_period"], 0);  // the step varies
  EXPECT_GE(b["steps"].get<int>(), 4500);  // at least one a control period
  EXPECT_GT(b["rhs_evaluations"].get<long>(), b["steps"].get<long>());
  EXPECT_EQ(r["rhs_evaluations"].get<long>(), 4 * r["steps"].get<long>());
  for (const char* key : {"peak_position_error_mm", "residual_vibration_mm", "final_error_mm"})
    EXPECT_NEAR(b["tool"][key].get<double>(), r["tool"][key].get<double>(), 2e-3) << key;
  EXPECT_LT(b["max_loop_residual"].get<double>(), 1e-10);
}

TEST(CliSimulate, TheTextNamesTheIntegratorAndAnUnknownOneOrAStrayToleranceIsBadInput) {
  const std::string s = scene("hr120.yaml");
  const CliRun text = rstation("simulate " + s + " --motion pick --level high --rate 250 --integrator bdf --rtol 1e-6");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("zero-order hold; BDF (SUNDIALS CVODE), rtol 1e-06, atol 1e-09 on positions and 2.5e-07 on rates, "
                          "restarted every period"),
            std::string::npos) << text.out;
  EXPECT_NE(text.out.find("right-hand-side evaluations ("), std::string::npos) << text.out;
  const CliRun unknown = rstation("simulate " + s + " --motion pick --integrator euler");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("'euler' is none of rk4, bdf"), std::string::npos) << unknown.err;
  const CliRun stray = rstation("simulate " + s + " --motion pick --atol 1e-9");
  EXPECT_EQ(stray.status, 2);
  EXPECT_NE(stray.err.find("add --integrator bdf"), std::string::npos) << stray.err;
  EXPECT_EQ(rstation("simulate " + s + " --motion pick --integrator bdf --rtol -1").status, 2);
}

TEST(CliModes, TheFrequencyMapOfTheIntermediateHr120IsDrawnAndItsJsonCarriesTheGrid) {
  RSTATION_REQUIRE_GL();
  const fs::path png = testDir() / "map.png";
  const CliRun r = rstation("modes " + scene("hr120.yaml") + " --level intermediate --map --map-grid 6 -o " + png.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const json& map = j["map"];
  EXPECT_EQ(map["grid"].get<int>(), 6);
  EXPECT_EQ(map["joints"], json({"base/L", "base/U"}));  // the second and third main joints
  ASSERT_EQ(map["poses"].size(), 36u);
  ASSERT_EQ(map["values"][0].size(), 6u);
  EXPECT_EQ(map["mapped"].get<int>(), 36);
  // Every f1 positive and between the lowest and the highest reported; the lowest is a pose's.
  const double lo = map["lowest"]["f1"].get<double>(), hi = map["highest"]["f1"].get<double>();
  EXPECT_GT(lo, 0.0);
  for (const json& p : map["poses"]) {
    ASSERT_TRUE(p["valid"].get<bool>());
    EXPECT_GE(p["f1"].get<double>(), lo);
    EXPECT_LE(p["f1"].get<double>(), hi);
  }
  EXPECT_EQ(map["poses"][map["lowest"]["pose"].get<int>()]["f1"].get<double>(), lo);
  const rs::render::Image img = rs::render::readPng(png.string());
  EXPECT_EQ(img.width, 1200);  // the map's default size
  EXPECT_EQ(img.height, 900);
}

TEST(CliModes, AnUnknownMapJointIsBadInputNamingIt) {
  const CliRun r = rstation("modes " + scene("hr120.yaml") + " --level intermediate --map --map-joints L,elbw");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("no joint 'elbw'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the driven main joints are base/S, base/L"), std::string::npos) << r.err;
}

}  // namespace
