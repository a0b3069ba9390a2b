// `rstation interference` and `rstation workspace --exclude-self-collision` on a planar arm of
// three bars that can fold onto itself: the fold is found, and the workspace drops those samples.
#include "app/interference_command.hpp"
#include "app/workspace_command.hpp"

#include "tests/test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

/// Bars of 1, 0.8 and 0.8 m on parallel z axes, full-turn joints, written to a file of its own
/// per test (CTest may run the tests of this file at the same time).
std::string armScene(const std::string& name) {
  const std::string path = rs::test::tempPathOfThisTest(name, ".yaml");
  std::ofstream(path) << R"(
module: fold
ground: ground
links:
  - name: ground
    ports: [{name: o, xyz: [0, 0, 0]}]
  - {name: L1, mass: 1, com: [0.5, 0, 0], inertia: [0.001, 0.08, 0.08, 0, 0, 0], ports: [{name: end, xyz: [1.0, 0, 0]}]}
  - {name: L2, mass: 1, com: [0.4, 0, 0], inertia: [0.001, 0.05, 0.05, 0, 0, 0], ports: [{name: end, xyz: [0.8, 0, 0]}]}
  - {name: L3, mass: 1, com: [0.4, 0, 0], inertia: [0.001, 0.05, 0.05, 0, 0, 0], ports: [{name: end, xyz: [0.8, 0, 0]}]}
joints:
  - {name: j1, type: revolute, parent: ground.o, child: L1, axis: [0, 0, 1], limits: {lower_deg: -180, upper_deg: 180}}
  - {name: j2, type: revolute, parent: L1.end, child: L2, axis: [0, 0, 1], limits: {lower_deg: -180, upper_deg: 180}}
  - {name: j3, type: revolute, parent: L2.end, child: L3, axis: [0, 0, 1], limits: {lower_deg: -180, upper_deg: 180}}
)";
  return path;
}

TEST(InterferenceCommand, FindsTheFoldedArmCollidingAndNamesTheJoinedPairsItSkips) {
  rs::app::InterferenceOptions o;
  o.scene = armScene("rs_fold_arm_interference");
  o.q = "0 170 170";
  o.deg = true;
  o.json = true;
  std::ostringstream out, err;
  ASSERT_EQ(rs::app::runInterference(o, out, err), 0) << err.str();
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["colliding"], 1);
  EXPECT_EQ(j["pairs"][0]["a"], "L1");
  EXPECT_EQ(j["pairs"][0]["b"], "L3");
  bool joint = false;
  for (const auto& e : j["excluded"]) joint |= e["reason"] == "joint j2";
  EXPECT_TRUE(joint);
  // A negative margin is bad input.
  o.margin = -1;
  std::ostringstream out2, err2;
  EXPECT_EQ(rs::app::runInterference(o, out2, err2), 2);
  EXPECT_NE(err2.str().find("--margin"), std::string::npos) << err2.str();
  // An allowed pair must be LINK_A:LINK_B, naming links that exist.
  o.margin = 0;
  for (const char* bad : {"L1-L3", "L1:L9"}) {
    o.allow = {bad};
    std::ostringstream out3, err3;
    EXPECT_EQ(rs::app::runInterference(o, out3, err3), 2) << bad;
    EXPECT_NE(err3.str().find("--allow"), std::string::npos) << err3.str();
  }
}

TEST(InterferenceCommand, TheWorkspaceWithoutSelfCollisionDropsTheFoldedSamples) {
  rs::app::WorkspaceCommandOptions o;
  o.scene = armScene("rs_fold_arm_workspace");
  o.samples = 20000;
  o.json = true;
  o.exclude_self_collision = true;
  std::ostringstream out, err;
  ASSERT_EQ(rs::app::runWorkspace(o, out, err), 0) << err.str();
  const nlohmann::json j = nlohmann::json::parse(out.str());
  // L3 overlaps L1 only in a band of folded configurations: some samples, not most.
  const double dropped = j["rejected"]["filter"].get<double>() / 20000.0;
  EXPECT_GT(dropped, 0.01);
  EXPECT_LT(dropped, 0.5);
}

}  // namespace
