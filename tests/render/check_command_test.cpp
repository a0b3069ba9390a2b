// `rstation check` loads every motion the scene names: a joint name the scene does not have is
// bad input (exit 2) at the motion file's line and column, as for `rstation dynamics`; a motion
// faster than a joint's velocity limit or past its position limits is a warning naming the
// motion, the joint, the value, the limit and when.
#include "app/commands.hpp"
#include "app/dynamics_command.hpp"

#include "../test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <string>

namespace {

/// A directory of its own per test (CTest may run this file's tests at the same time).
class SceneDir : public rs::test::TempDir {
 public:
  SceneDir() : TempDir("rstation_check_") {}

  /// A scene of one arm (module `arm`, joint `arm/j`: ±90°, 1 rad/s) whose motion `move`
  /// (move.yaml) is `profile`.
  std::string armScene(const std::string& profile) const {
    write("arm.yaml", R"(module: arm
links:
  - {name: a, mass: 1, com: [0, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0], ports: [{name: o, xyz: [0, 0, 0]}]}
  - {name: b, mass: 1, com: [0.5, 0, 0], inertia: [0.01, 0.01, 0.01, 0, 0, 0]}
joints:
  - {name: j, type: revolute, parent: a.o, child: b, axis: [0, 0, 1], limits: {lower_deg: -90, upper_deg: 90, velocity: 1.0}}
gateways:
  - {name: mount, port: a.o}
)");
    write("move.yaml", profile);
    return write("scene.yaml", R"(module: top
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
};

struct CheckRun {
  int status = -1;
  std::string out, err;
};

CheckRun check(const std::string& scene, bool json = false) {
  rs::app::SceneOptions o;
  o.scene = scene;
  o.json = json;
  std::ostringstream out, err;
  CheckRun r;
  r.status = rs::app::runCheck(o, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

// "j" where the scene has "arm/j" (line 2, column 10 of move.yaml).
const char* kUnknownJoint = "# the arm swings\njoints: [j]\nstart: [0]\nsegments:\n  - {to: [0.5], duration: 2}\n";

TEST(CheckCommand, AMotionNamingAnUnknownJointExitsTwoAtTheMotionFilesLine) {
  SceneDir dir;
  const CheckRun r = check(dir.armScene(kUnknownJoint));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("rstation: error: " + dir.path("move.yaml") + ":2:10: motion 'move': no joint 'j' in scene"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("did you mean 'arm/j'?"), std::string::npos) << r.err;

  const CheckRun j = check(dir.path("scene.yaml"), true);
  EXPECT_EQ(j.status, 2);
  const nlohmann::json report = nlohmann::json::parse(j.out);
  EXPECT_FALSE(report["ok"].get<bool>());
  ASSERT_EQ(report["errors"].size(), 1u);
  EXPECT_NE(report["errors"][0].get<std::string>().find(":2:10:"), std::string::npos);
}

TEST(CheckCommand, DynamicsAlongThatMotionIsBadInputAtTheSameLine) {
  SceneDir dir;
  rs::app::DynamicsOptions o;
  o.scene = dir.armScene(kUnknownJoint);
  o.motion = "move";
  std::ostringstream out, err;
  EXPECT_EQ(rs::app::runDynamics(o, out, err), 2) << err.str();
  EXPECT_NE(err.str().find("move.yaml:2:10: motion 'move': no joint 'j'"), std::string::npos) << err.str();

  // The same file given with --profile: no scene names it, the model's coordinates decide.
  o.motion.clear();
  o.profile = dir.path("move.yaml");
  std::ostringstream out2, err2;
  EXPECT_EQ(rs::app::runDynamics(o, out2, err2), 2) << err2.str();
  EXPECT_NE(err2.str().find("move.yaml:2:10: joint 'j': the motion moves 'j', which is not a joint coordinate"),
            std::string::npos)
      << err2.str();
}

TEST(CheckCommand, AMotionTooFastForTheJointsVelocityLimitIsAWarning) {
  // 0.5 rad in 0.25 s: the quintic's peak speed 1.875 · 0.5 / 0.25 = 3.75 rad/s at t = 0.125 s,
  // over the 1 rad/s limit where 30τ²(1−τ)² · 0.5 / 0.25 > 1: τ(1−τ) > √(1/60), τ > 0.15232
  // (t > 0.038081 s); sampled every 0.25 ms (1001 samples), first at t = 0.03825 s.
  SceneDir dir;
  const CheckRun r = check(dir.armScene("joints: [arm/j]\nstart: [0]\nsegments:\n  - {to: [0.5], duration: 0.25}\n"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ok ("), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("rstation: warning: " + dir.path("move.yaml") +
                       ":1:10: motion 'move': joint 'arm/j' speed reaches 3.75 rad/s (214.9°/s) at t = 0.125 s, "
                       "over its velocity limit 1 rad/s (57.3°/s); first past it at t = 0.03825 s"),
            std::string::npos)
      << r.err;

  const CheckRun j = check(dir.path("scene.yaml"), true);
  EXPECT_EQ(j.status, 0);
  const nlohmann::json report = nlohmann::json::parse(j.out);
  EXPECT_TRUE(report["ok"].get<bool>());
  const nlohmann::json& e = report["motions"][0]["limit_excesses"];
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0]["joint"], "arm/j");
  EXPECT_EQ(e[0]["limit"], "velocity");
  EXPECT_NEAR(e[0]["peak"].get<double>(), 3.75, 1e-9);
  const double first = 0.25 * (0.5 - std::sqrt(0.25 - std::sqrt(1.0 / 60)));
  EXPECT_GT(e[0]["first_time"].get<double>(), first);
  EXPECT_LE(e[0]["first_time"].get<double>(), first + 0.25 / 1000);
  bool listed = false;
  for (const auto& w : report["warnings"]) listed |= w.get<std::string>().find("velocity limit") != std::string::npos;
  EXPECT_TRUE(listed) << report.dump(2);
}

TEST(CheckCommand, AMotionWithinItsLimitsGivesNoWarning) {
  SceneDir dir;
  const CheckRun r = check(dir.armScene("joints: [arm/j]\nstart: [0]\nsegments:\n  - {to: [0.5], duration: 2}\n"));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("1 motion, 0 warnings"), std::string::npos) << r.out;
}

}  // namespace
