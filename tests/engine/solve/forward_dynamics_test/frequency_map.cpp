// The first natural frequency over the workspace (engine/solve/frequency_map.hpp) against a
// two-link arm's closed form, and what it refuses.

#include "engine/solve/forward_dynamics.hpp"
#include "engine/solve/frequency_map.hpp"
#include "engine/solve/modes.hpp"
#include "engine/solve/plant.hpp"
#include "engine/solve/simulate.hpp"
#include "engine/solve/stiff_integrator.hpp"

#include "engine/design/catalog.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/forces.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/losses.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/rnea.hpp"
#include "tests/engine/solve/forward_dynamics_test/fixtures.hpp"
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

namespace rs {
namespace {

// A planar two-link arm on vertical axes (gravity along them: no gravity stiffness), its shoulder
// on an elastic reducer of stiffness k, its elbow held by its actuator. The shoulder's link side
// then swings alone with the whole arm about the shoulder axis, at the elbow angle q2,
//   J(q2) = Izz1 + m1 c1² + Izz2 + m2 (l1² + c2² + 2 l1 c2 cos q2),   ω = √(k / J(q2)),
// and the tip at (l1 cos q1 + l2 cos(q1 + q2), l1 sin q1 + l2 sin(q1 + q2), 0).
const char* kTwoLinkArm = R"(
module: arm
ground: base
links:
  - name: base
  - name: upper
    mass: 3.0
    com: [0.2, 0, 0]
    inertia: [0.012, 0.05, 0.06, 0, 0, 0]
    ports:
      - {name: elbow, xyz: [0.5, 0, 0]}
  - name: fore
    mass: 2.0
    com: [0.3, 0, 0]
    inertia: [0.006, 0.03, 0.035, 0, 0, 0]
    ports:
      - {name: tip, xyz: [0.6, 0, 0]}
joints:
  - {name: shoulder, type: revolute, parent: base, child: upper, axis: [0, 0, 1], actuation: direct,
     limits: {lower_deg: -90, upper_deg: 90}}
  - {name: elbow, type: revolute, parent: upper.elbow, child: fore, axis: [0, 0, 1], actuation: direct,
     limits: {lower_deg: -150, upper_deg: 150}}
)";

TEST(FrequencyMap, TheFirstFrequencyOfATwoLinkArmOnAnElasticShoulderFollowsItsInertiaAboutTheShoulder) {
  const Model rigid = compile(flatten(sceneFromText(kTwoLinkArm), {{"", Level::High}}));
  const int q1 = rigid.findCoordinate("shoulder"), q2 = rigid.findCoordinate("elbow");
  ASSERT_GE(q1, 0);
  ASSERT_GE(q2, 0);
  const double k = 2.0e4, m1 = 3.0, c1 = 0.2, I1 = 0.06, m2 = 2.0, c2 = 0.3, I2 = 0.035, l1 = 0.5, l2 = 0.6;
  PlantSpec spec;
  spec.joints.push_back({"shoulder", q1, TorsionalCompliance{k}, 0.05});  // the motor side: 0.05 kg·m²
  FrequencyMapOptions o;
  o.joints = {q1, q2};
  o.grid = 5;
  o.frame = rigid.findFrame("fore.tip");
  ASSERT_GE(o.frame, 0);
  const FrequencyMap map = frequencyMap(rigid, spec, o);
  ASSERT_EQ(map.poses.size(), 25u);
  EXPECT_EQ(map.valid, 25);
  EXPECT_EQ(map.open_loops + map.outside_limits + map.failed, 0);
  EXPECT_NEAR(map.values[0].front(), -M_PI / 2, 1e-12);  // the grid spans the limits
  EXPECT_NEAR(map.values[1].back(), 150.0 * M_PI / 180.0, 1e-12);
  double worst = 0.0;
  for (const FrequencyMapPose& p : map.poses) {
    ASSERT_TRUE(p.valid);
    const double J = I1 + m1 * c1 * c1 + I2 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(p.q[1]));
    const double f = std::sqrt(k / J) / (2 * M_PI);  // f = √(k / J(q2)) / 2π
    worst = std::max(worst, std::abs(p.frequency / f - 1));
    EXPECT_NEAR(p.frequency, f, 1e-6 * f) << "q = " << p.q[0] << ", " << p.q[1];
    EXPECT_EQ(p.joint, q1);  // the shoulder swings: its mode
    const Vec3 tip(l1 * std::cos(p.q[0]) + l2 * std::cos(p.q[0] + p.q[1]), l1 * std::sin(p.q[0]) + l2 * std::sin(p.q[0] + p.q[1]), 0);
    EXPECT_LT((p.point - tip).norm(), 1e-12);
  }
  std::cout << "[ frequency map ] two-link arm, 5 × 5: f1 from " << map.poses[map.lowest].frequency << " to "
            << map.poses[map.highest].frequency << " Hz, largest relative error " << worst << "\n";
  // Softest with the arm stretched (cos q2 largest), stiffest folded furthest.
  EXPECT_NEAR(map.poses[map.lowest].q[1], 0.0, 1e-12);
  EXPECT_NEAR(std::abs(map.poses[map.highest].q[1]), 150.0 * M_PI / 180.0, 1e-12);
  // Every pose is closed from the same start: two threads give the same map bit for bit.
  o.threads = 2;
  const FrequencyMap again = frequencyMap(rigid, spec, o);
  for (size_t p = 0; p < map.poses.size(); ++p) EXPECT_EQ(again.poses[p].frequency, map.poses[p].frequency);
}

TEST(FrequencyMap, ARigidPlantOrAJointSteppedTwiceIsRefusedNamingWhy) {
  const Model rigid = compile(flatten(sceneFromText(kTwoLinkArm), {{"", Level::High}}));
  FrequencyMapOptions o;
  o.grid = 3;
  try {
    frequencyMap(rigid, PlantSpec{}, o);
    FAIL() << "mapped a rigid plant";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rigid"), std::string::npos) << e.what();
  }
  PlantSpec spec;
  spec.joints.push_back({"shoulder", rigid.findCoordinate("shoulder"), TorsionalCompliance{1e4}, 0.05});
  o.joints = {rigid.findCoordinate("elbow"), rigid.findCoordinate("elbow")};
  try {
    frequencyMap(rigid, spec, o);
    FAIL() << "stepped one joint twice";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'elbow' is stepped twice"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rs
