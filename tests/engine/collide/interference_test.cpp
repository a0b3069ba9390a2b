// Interference checks against geometry whose answer is known in closed form: two unit cubes,
// a folded planar arm, a thin post that a fast arm would jump over if sampled coarsely.
#include "engine/collide/interference.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/motion.hpp"
#include "tests/test_util.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

namespace rs {
namespace {

/// Loads a scene from text (written to a temporary file) and compiles it.
struct Compiled {
  FlatGraph graph;
  Model model;
};

Compiled compileText(const std::string& name, const std::string& yaml) {
  const std::string path = test::tempPathOfThisTest(name, ".yaml");
  std::ofstream(path) << yaml;
  Compiled c;
  c.graph = flatten(loadScene(path), {});
  c.model = compile(c.graph);
  return c;
}

int linkOf(const Model& m, const std::string& name) {
  for (int k = 0; k < m.nlinks; ++k)
    if (m.link_name[k] == name) return k;
  ADD_FAILURE() << "no link " << name;
  return -1;
}

CollisionShape box(double side) {
  CollisionShape s;
  s.kind = CollisionShape::Kind::Box;
  s.size = Vec3::Constant(side);
  return s;
}

/// A capsule of radius r from the link origin to `end` (link frame).
CollisionShape capsuleTo(const Vec3& end, double r) {
  CollisionShape s;
  s.kind = CollisionShape::Kind::Capsule;
  s.size = Vec3(r, end.norm(), 0);
  s.pose = SE3(Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), end).toRotationMatrix(), 0.5 * end);
  return s;
}

// Cube A fixed at the origin; cube B slides along x from x = 3.
const char* kCubes = R"(
module: cubes
ground: ground
links:
  - name: ground
    ports:
      - {name: a, xyz: [0, 0, 0]}
      - {name: b, xyz: [3, 0, 0]}
  - {name: A, mass: 1, inertia: [0.1667, 0.1667, 0.1667, 0, 0, 0]}
  - {name: B, mass: 1, inertia: [0.1667, 0.1667, 0.1667, 0, 0, 0]}
joints:
  - {name: fix, type: fixed, parent: ground.a, child: A}
  - {name: slide, type: prismatic, parent: ground.b, child: B, axis: [1, 0, 0], limits: {lower: -3, upper: 3}}
)";

TEST(Interference, TwoUnitCubesHaveTheClearanceAndPenetrationOfTheirFaces) {
  const Compiled c = compileText("rs_cubes", kCubes);
  const Model& m = c.model;
  std::vector<std::vector<CollisionShape>> shapes(m.nlinks);
  shapes[linkOf(m, "A")].push_back(box(1.0));
  shapes[linkOf(m, "B")].push_back(box(1.0));
  const InterferenceChecker checker(m, c.graph, shapes, {});
  ASSERT_EQ(checker.checked().size(), 1u);
  Data data(m);
  VecX q(1);
  // B's centre at x = 1.5: the facing faces at 0.5 and 1.0, clearance 0.5.
  q << -1.5;
  forwardKinematics(m, data, q);
  std::vector<PairClearance> r = checker.atPose(data);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_FALSE(r[0].colliding);
  EXPECT_NEAR(r[0].distance, 0.5, 1e-6);
  EXPECT_NEAR(r[0].point_a.x(), 0.5, 1e-6);
  EXPECT_NEAR(r[0].point_b.x(), 1.0, 1e-6);
  // B's centre at x = 0.8: the cubes overlap by 0.2 along x, the contact between the faces.
  q << -2.2;
  forwardKinematics(m, data, q);
  r = checker.atPose(data);
  EXPECT_TRUE(r[0].colliding);
  EXPECT_NEAR(r[0].depth, 0.2, 1e-9);
  EXPECT_GE(r[0].point_a.x(), 0.3 - 1e-9);
  EXPECT_LE(r[0].point_a.x(), 0.5 + 1e-9);
}

// Two rods of radius 5 cm (capsules) whose axes cross: the least push apart is along their
// common perpendicular, 2r = 0.1 m, at any crossing angle; rods side by side 3 cm apart
// overlap by 2r − 0.03 = 0.07 m.
TEST(Interference, CrossingRodsPenetrateByTheSumOfTheirRadiiMinusTheirAxisDistance) {
  const Compiled c = compileText("rs_rods", kCubes);
  const Model& m = c.model;
  // A's rod: from A's origin 1 m along y. B's rod: 1 m long, centred at (0, 0.5, z) of B's
  // frame, at `angle` to A's in a plane parallel to xy; B slid back to the origin (q = −3).
  auto depthAt = [&](double angle, double z) {
    std::vector<std::vector<CollisionShape>> shapes(m.nlinks);
    shapes[linkOf(m, "A")].push_back(capsuleTo(Vec3(0, 1.0, 0), 0.05));
    CollisionShape rod = capsuleTo(Vec3(std::sin(angle), std::cos(angle), 0), 0.05);
    rod.pose.p = Vec3(0, 0.5, z);
    shapes[linkOf(m, "B")].push_back(rod);
    const InterferenceChecker checker(m, c.graph, shapes, {});
    Data data(m);
    VecX q(1);
    q << -3.0;
    forwardKinematics(m, data, q);
    const std::vector<PairClearance> r = checker.atPose(data);
    EXPECT_EQ(r.size(), 1u);
    EXPECT_TRUE(!r.empty() && r[0].colliding);
    return r.empty() ? 0.0 : r[0].depth;
  };
  for (double angle : {0.17, 0.5, 1.0, 1.5707963267948966}) EXPECT_NEAR(depthAt(angle, 0.0), 0.1, 1e-9) << angle;
  EXPECT_NEAR(depthAt(0.0, 0.03), 0.07, 1e-9);
}

// A planar arm of three bars (1, 0.8, 0.8 m) on parallel z axes, capsules of radius 5 cm.
const char* kArm = R"(
module: arm3
ground: ground
links:
  - name: ground
    ports: [{name: o, xyz: [0, 0, 0]}]
  - name: L1
    mass: 1
    com: [0.5, 0, 0]
    inertia: [0.001, 0.08, 0.08, 0, 0, 0]
    ports: [{name: end, xyz: [1.0, 0, 0]}]
  - name: L2
    mass: 1
    com: [0.4, 0, 0]
    inertia: [0.001, 0.05, 0.05, 0, 0, 0]
    ports: [{name: end, xyz: [0.8, 0, 0]}]
  - name: L3
    mass: 1
    com: [0.4, 0, 0]
    inertia: [0.001, 0.05, 0.05, 0, 0, 0]
    ports: [{name: end, xyz: [0.8, 0, 0]}]
joints:
  - {name: j1, type: revolute, parent: ground.o, child: L1, axis: [0, 0, 1]}
  - {name: j2, type: revolute, parent: L1.end, child: L2, axis: [0, 0, 1]}
  - {name: j3, type: revolute, parent: L2.end, child: L3, axis: [0, 0, 1]}
)";

std::vector<std::vector<CollisionShape>> armShapes(const Model& m) {
  std::vector<std::vector<CollisionShape>> shapes(m.nlinks);
  shapes[linkOf(m, "L1")].push_back(capsuleTo(Vec3(1.0, 0, 0), 0.05));
  shapes[linkOf(m, "L2")].push_back(capsuleTo(Vec3(0.8, 0, 0), 0.05));
  shapes[linkOf(m, "L3")].push_back(capsuleTo(Vec3(0.8, 0, 0), 0.05));
  return shapes;
}

TEST(Interference, AFoldedArmCollidesWithItselfAndJoinedBarsAreNotReported) {
  const Compiled c = compileText("rs_arm3", kArm);
  const Model& m = c.model;
  const InterferenceChecker checker(m, c.graph, armShapes(m), {});
  // Joined bars are excluded with their joint named; L1–L3 is the only pair checked.
  ASSERT_EQ(checker.checked().size(), 1u);
  EXPECT_EQ(checker.checked()[0], (std::array<int, 2>{linkOf(m, "L1"), linkOf(m, "L3")}));
  bool j2 = false;
  for (const ExcludedPair& p : checker.excluded()) j2 |= p.reason == "joint j2";
  EXPECT_TRUE(j2);
  Data data(m);
  VecX q(3);
  // Straight: L3 spans x = 1.8 … 2.6, 0.8 m beyond L1's end (capsule surfaces 0.7 m apart).
  q << 0, 0, 0;
  forwardKinematics(m, data, q);
  EXPECT_NEAR(checker.atPose(data)[0].distance, 0.7, 1e-6);
  // Folded back twice by 170°: L2 returns over L1 and L3 crosses it.
  q << 0, 170 * std::numbers::pi / 180, 170 * std::numbers::pi / 180;
  forwardKinematics(m, data, q);
  const std::vector<PairClearance> r = checker.atPose(data);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].colliding);
  EXPECT_GT(r[0].depth, 0.0);
  // The designer may allow the pair: then nothing is checked.
  const InterferenceChecker allowed(m, c.graph, armShapes(m), {{linkOf(m, "L1"), linkOf(m, "L3"), "designer"}});
  EXPECT_TRUE(allowed.checked().empty());
}

TEST(Interference, ThePairsTheSceneAllowsToTouchAreExcludedWithTheirReasonAndSurviveASave) {
  const std::string yaml = std::string(kArm) + "allowed_contacts:\n  - {a: L1, b: L3.end, reason: hard stop}\n";
  const Compiled c = compileText("rs_arm3_allowed", yaml);
  const Model& m = c.model;
  const InterferenceChecker checker(m, c.graph, armShapes(m), {});
  EXPECT_TRUE(checker.checked().empty());
  bool found = false;
  for (const ExcludedPair& p : checker.excluded()) found |= p.reason == "allowed contact (scene): hard stop";
  EXPECT_TRUE(found);
  // load → save → load keeps the contact.
  const std::string in = test::tempPathOfThisTest("rs_arm3_allowed", ".yaml");
  const std::string out = test::tempPathOfThisTest("rs_arm3_allowed_saved", ".yaml");
  saveScene(loadScene(in), out);
  const Scene again = loadScene(out);
  ASSERT_EQ(again.top.allowed_contacts.size(), 1u);
  EXPECT_EQ(again.top.allowed_contacts[0].b, "L3.end");
  EXPECT_EQ(again.top.allowed_contacts[0].reason, "hard stop");
  // A contact naming a link the module does not have is an error naming it.
  try {
    compileText("rs_arm3_bad_contact", std::string(kArm) + "allowed_contacts:\n  - {a: L1, b: L9}\n");
    ADD_FAILURE() << "an unknown link was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("L9"), std::string::npos) << e.what();
  }
}

// An arm of 1 m turning a full turn in 0.1 s past a post 1 mm thick at 0.4…0.6 m: sampled
// 50 times the arm would jump over it (7° apart, 6 cm at the post); the speed-bounded step
// finds the contact.
const char* kPost = R"(
module: post
ground: ground
links:
  - name: ground
    ports:
      - {name: o, xyz: [0, 0, 0]}
      - {name: p, xyz: [0, 0.5, 0]}
  - name: arm
    mass: 1
    com: [0.5, 0, 0]
    inertia: [0.001, 0.08, 0.08, 0, 0, 0]
  - {name: post, mass: 1, inertia: [0.01, 0.01, 0.01, 0, 0, 0]}
joints:
  - {name: turn, type: revolute, parent: ground.o, child: arm, axis: [0, 0, 1], limits: {lower: -1, upper: 7}}
  - {name: fix, type: fixed, parent: ground.p, child: post}
)";

TEST(Interference, AFastArmDoesNotTunnelThroughAThinPost) {
  const Compiled c = compileText("rs_post", kPost);
  const Model& m = c.model;
  std::vector<std::vector<CollisionShape>> shapes(m.nlinks);
  shapes[linkOf(m, "arm")].push_back(capsuleTo(Vec3(1.0, 0, 0), 0.001));
  CollisionShape post;
  post.kind = CollisionShape::Kind::Box;
  post.size = Vec3(0.001, 0.2, 0.2);
  shapes[linkOf(m, "post")].push_back(post);
  const InterferenceChecker checker(m, c.graph, shapes, {});
  ASSERT_EQ(checker.checked().size(), 1u);
  VecX start(1), end(1);
  start << 0.0;
  end << 2 * std::numbers::pi;
  const Motion motion = Motion::fromSegments({"turn"}, start, {{end, 0.1}});
  MotionCheckOptions o;
  o.margin = 0.0;
  const MotionInterference r = checker.alongMotion(motion, o);
  ASSERT_EQ(r.pairs.size(), 1u) << r.samples << " samples";
  EXPECT_LE(r.pairs[0].min_distance, 0.5 * r.step_distance);
  // It first comes near as the arm passes +y, a quarter of the way round (quintic timing:
  // somewhere in the first half of the motion).
  EXPECT_GT(r.pairs[0].first_time, 0.0);
  EXPECT_LT(r.pairs[0].first_time, 0.05);
  EXPECT_GT(r.samples, 1000);
  EXPECT_TRUE(r.warnings.empty());
  // The same check with the turn past the joint's upper limit (7 rad) is warned about.
  VecX far(1);
  far << 7.5;
  const MotionInterference past = checker.alongMotion(Motion::fromSegments({"turn"}, start, {{far, 0.1}}), o);
  ASSERT_EQ(past.warnings.size(), 1u);
  EXPECT_NE(past.warnings[0].find("'turn'"), std::string::npos) << past.warnings[0];
}

TEST(Interference, SkippingPairsTooFarToReachTheMarginLosesNoPairAndNoMinimum) {
  // The arm sweeping past the post with a 50 mm margin: alongMotion skips a pair's query while
  // it is too far to come within the threshold (conservative advancement). Against the
  // clearance at every one of its samples (atPose, no skipping): the same first time, minimum
  // and its time.
  const Compiled c = compileText("rs_post_skip", kPost);
  const Model& m = c.model;
  std::vector<std::vector<CollisionShape>> shapes(m.nlinks);
  shapes[linkOf(m, "arm")].push_back(capsuleTo(Vec3(1.0, 0, 0), 0.01));
  CollisionShape post;
  post.kind = CollisionShape::Kind::Box;
  post.size = Vec3(0.02, 0.2, 0.2);
  shapes[linkOf(m, "post")].push_back(post);
  const InterferenceChecker checker(m, c.graph, shapes, {});
  VecX start(1), end(1);
  start << 0.0;
  end << 2 * std::numbers::pi;
  const Motion motion = Motion::fromSegments({"turn"}, start, {{end, 1.0}});
  MotionCheckOptions o;
  o.margin = 0.05;
  const MotionInterference r = checker.alongMotion(motion, o);
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_GT(r.narrow_phase_skipped, r.narrow_phase_queries);  // most samples are far from the post
  const double threshold = std::max(o.margin, 0.5 * r.step_distance);
  double first = -1.0, minimum = 1e300, at = 0.0;
  Data data(m);
  VecX q(1), qd(1), qdd(1);
  for (int k = 0; k < r.samples; ++k) {
    const double t = motion.start_time() + motion.duration() * k / (r.samples - 1);
    motion.sample(t, q, qd, qdd);
    forwardKinematics(m, data, q);
    const double d = checker.atPose(data).front().distance;
    if (d > threshold) continue;
    if (first < 0.0) first = t;
    if (d < minimum) minimum = d, at = t;
  }
  EXPECT_DOUBLE_EQ(r.pairs[0].first_time, first);
  EXPECT_NEAR(r.pairs[0].min_distance, minimum, 1e-12);
  EXPECT_DOUBLE_EQ(r.pairs[0].min_time, at);
}

// Meshes for the dense-sampling check below: a closed prism over a convex outline (x, y) from
// z0 to z1, and a tube of n sides between two circumradii.
std::shared_ptr<TriangleMesh> prism(const std::vector<Eigen::Vector2d>& outline, double z0, double z1) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->name = "prism";
  const int n = static_cast<int>(outline.size());
  for (double z : {z0, z1})
    for (const Eigen::Vector2d& p : outline) mesh->vertices.push_back(Vec3(p.x(), p.y(), z));
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh->triangles.push_back({i, j, n + j});
    mesh->triangles.push_back({i, n + j, n + i});
  }
  for (int i = 1; i + 1 < n; ++i) {
    mesh->triangles.push_back({0, i + 1, i});
    mesh->triangles.push_back({n, n + i, n + i + 1});
  }
  return mesh;
}

std::vector<Eigen::Vector2d> rectangle(double x0, double x1, double y0, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

std::vector<Eigen::Vector2d> polygon(int n, double radius) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) out.emplace_back(radius * std::cos(2 * std::numbers::pi * i / n), radius * std::sin(2 * std::numbers::pi * i / n));
  return out;
}

std::shared_ptr<TriangleMesh> tube(int n, double r_in, double r_out, double z0, double z1) {
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->name = "tube";
  // Vertices: inner bottom, outer bottom, inner top, outer top (n each).
  for (double z : {z0, z1})
    for (double r : {r_in, r_out})
      for (const Eigen::Vector2d& p : polygon(n, r)) mesh->vertices.push_back(Vec3(p.x(), p.y(), z));
  auto v = [n](int ring, int i) { return ring * n + (i % n); };
  for (int i = 0; i < n; ++i) {
    mesh->triangles.push_back({v(1, i), v(1, i + 1), v(3, i + 1)});  // outer wall
    mesh->triangles.push_back({v(1, i), v(3, i + 1), v(3, i)});
    mesh->triangles.push_back({v(0, i), v(2, i + 1), v(0, i + 1)});  // inner wall
    mesh->triangles.push_back({v(0, i), v(2, i), v(2, i + 1)});
    mesh->triangles.push_back({v(2, i), v(3, i), v(3, i + 1)});      // top
    mesh->triangles.push_back({v(2, i), v(3, i + 1), v(2, i + 1)});
    mesh->triangles.push_back({v(0, i), v(1, i + 1), v(1, i)});      // bottom
    mesh->triangles.push_back({v(0, i), v(0, i + 1), v(1, i + 1)});
  }
  return mesh;
}

CollisionShape meshShape(std::shared_ptr<TriangleMesh> mesh) {
  CollisionShape s;
  s.kind = CollisionShape::Kind::Mesh;
  s.mesh = std::move(mesh);
  return s;
}

// An arm swinging about z carries at its end a cam rolling about the arm's own axis (an
// eccentric block) past a fixed post: the cam strikes the post, the arm's end passes within
// the margin without touching it. Beside them an octagonal shaft (circumradius 50 mm) spins in an octagonal bore (68 mm)
// 12.8–16.6 mm from its walls (0.068 cos 22.5° − 0.05 with a corner facing a wall, − 0.05 cos
// 22.5° with the faces parallel): a little over the 10 mm margin at every angle.
const char* kCamAndShaft = R"(
module: cam
ground: ground
links:
  - name: ground
    ports:
      - {name: o, xyz: [0, 0, 0]}
      - {name: post, xyz: [0.509, 0.278, 0]}
      - {name: shaft, xyz: [-1, 0, 0]}
  - name: arm
    mass: 1
    com: [0.3, 0, 0]
    inertia: [0.001, 0.03, 0.03, 0, 0, 0]
    ports: [{name: end, xyz: [0.5, 0, 0]}]
  - {name: cam, mass: 1, inertia: [0.01, 0.01, 0.01, 0, 0, 0]}
  - {name: post, mass: 1, inertia: [0.01, 0.01, 0.01, 0, 0, 0]}
  - {name: shaft, mass: 1, inertia: [0.01, 0.01, 0.01, 0, 0, 0]}
  - {name: bore, mass: 1, inertia: [0.01, 0.01, 0.01, 0, 0, 0]}
joints:
  - {name: swing, type: revolute, parent: ground.o, child: arm, axis: [0, 0, 1]}
  - {name: roll, type: revolute, parent: arm.end, child: cam, axis: [1, 0, 0]}
  - {name: fix, type: fixed, parent: ground.post, child: post}
  - {name: spin, type: revolute, parent: ground.shaft, child: shaft, axis: [0, 0, 1]}
  - {name: hold, type: fixed, parent: ground.shaft, child: bore}
)";

TEST(Interference, AlongAMotionEveryPairWithinTheMarginHasTheMinimumAndContactOfExactDistancesAtEverySample) {
  // The reference: the exact FCL distance (and contact) of every checked pair at every one of
  // the motion's samples (atPose: no bound, no skipping). alongMotion skips a pair while a lower
  // bound on its distance, less how far its joints can close it since, stays over the threshold;
  // it must report the same pairs, first times, minima and deepest contact.
  const Compiled c = compileText("rs_cam_shaft", kCamAndShaft);
  const Model& m = c.model;
  std::vector<std::vector<CollisionShape>> shapes(m.nlinks);
  shapes[linkOf(m, "arm")].push_back(meshShape(prism(rectangle(0.02, 0.55, -0.02, 0.02), -0.02, 0.02)));
  shapes[linkOf(m, "cam")].push_back(meshShape(prism(rectangle(0.0, 0.1, -0.03, 0.03), 0.0, 0.16)));  // off the roll axis
  shapes[linkOf(m, "post")].push_back(meshShape(prism(rectangle(-0.02, 0.02, -0.02, 0.02), -0.3, 0.3)));
  shapes[linkOf(m, "shaft")].push_back(meshShape(prism(polygon(8, 0.05), -0.15, 0.15)));
  shapes[linkOf(m, "bore")].push_back(meshShape(tube(8, 0.068, 0.09, -0.1, 0.1)));
  const InterferenceChecker checker(m, c.graph, shapes, {});
  VecX start(3), end(3);
  start << 0.0, 0.0, 0.0;
  end << 0.8, 1.5, 1.5;
  const Motion motion = Motion::fromSegments({"swing", "roll", "spin"}, start, {{end, 1.0}});
  MotionCheckOptions o;
  o.margin = 0.01;
  const MotionInterference r = checker.alongMotion(motion, o);
  const double threshold = std::max(o.margin, 0.5 * r.step_distance);

  struct Dense {
    double first = -1.0, minimum = 1e300, at = 0.0, depth = 0.0;
  };
  const std::vector<std::array<int, 2>>& pairs = checker.checked();
  std::vector<Dense> dense(pairs.size());
  double shaft_closest = 1e300;
  const int shaft = linkOf(m, "shaft"), bore = linkOf(m, "bore");
  Data data(m);
  VecX q(3), qd(3), qdd(3);
  for (int k = 0; k < r.samples; ++k) {
    const double t = motion.start_time() + motion.duration() * k / (r.samples - 1);
    motion.sample(t, q, qd, qdd);
    forwardKinematics(m, data, q);
    const std::vector<PairClearance> at = checker.atPose(data);
    for (size_t i = 0; i < at.size(); ++i) {
      if (at[i].a == std::min(shaft, bore) && at[i].b == std::max(shaft, bore)) shaft_closest = std::min(shaft_closest, at[i].distance);
      if (at[i].distance > threshold) continue;
      Dense& d = dense[i];
      if (d.first < 0.0) d.first = t;
      if (at[i].distance < d.minimum) d.minimum = at[i].distance, d.at = t;
      if (at[i].colliding) d.depth = std::max(d.depth, at[i].depth);
    }
  }
  // The scene does what it is for: the cam strikes the post, the arm passes within the margin,
  // the shaft stays just outside it.
  const int cam_link = linkOf(m, "cam"), post = linkOf(m, "post"), arm = linkOf(m, "arm");
  auto denseOf = [&](int a, int b) {
    for (size_t i = 0; i < pairs.size(); ++i)
      if (pairs[i] == std::array<int, 2>{std::min(a, b), std::max(a, b)}) return dense[i];
    ADD_FAILURE() << "pair not checked";
    return Dense{};
  };
  EXPECT_GT(denseOf(cam_link, post).depth, 0.0);
  EXPECT_GT(denseOf(arm, post).minimum, 0.0);
  EXPECT_LT(denseOf(arm, post).minimum, threshold);
  EXPECT_GT(shaft_closest, threshold);
  EXPECT_NEAR(shaft_closest, 0.0128, 0.0005);

  size_t reported = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    if (dense[i].first < 0.0) continue;
    ++reported;
    const PairAlongMotion* found = nullptr;
    for (const PairAlongMotion& p : r.pairs)
      if (p.a == pairs[i][0] && p.b == pairs[i][1]) found = &p;
    ASSERT_NE(found, nullptr) << m.link_name[pairs[i][0]] << " – " << m.link_name[pairs[i][1]] << " missed";
    EXPECT_DOUBLE_EQ(found->first_time, dense[i].first);
    EXPECT_NEAR(found->min_distance, dense[i].minimum, 1e-12);
    EXPECT_DOUBLE_EQ(found->min_time, dense[i].at);
    EXPECT_NEAR(found->max_depth, dense[i].depth, 1e-12);
  }
  EXPECT_EQ(r.pairs.size(), reported);
  // The shaft alone in its bore, 2.8 mm over the threshold: its own turn closes it by no more
  // than its radius times the angle turned, so most samples are skipped.
  std::vector<std::vector<CollisionShape>> bore_only(m.nlinks);
  bore_only[shaft] = shapes[shaft];
  bore_only[bore] = shapes[bore];
  const MotionInterference s = InterferenceChecker(m, c.graph, bore_only, {}).alongMotion(motion, o);
  EXPECT_TRUE(s.pairs.empty());
  EXPECT_LT(5 * s.narrow_phase_queries, s.samples) << s.narrow_phase_queries << " queries";
}

TEST(Interference, BadInputIsRefusedOrWarnedAbout) {
  const Compiled c = compileText("rs_cubes_bad", kCubes);
  const Model& m = c.model;
  // A mesh with no triangles.
  std::vector<std::vector<CollisionShape>> shapes(m.nlinks);
  CollisionShape empty;
  empty.kind = CollisionShape::Kind::Mesh;
  auto nothing = std::make_shared<TriangleMesh>();
  nothing->name = "empty.stl";
  empty.mesh = nothing;
  shapes[linkOf(m, "A")].push_back(empty);
  try {
    InterferenceChecker bad(m, c.graph, shapes, {});
    ADD_FAILURE() << "a mesh with no triangles was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("empty.stl"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'A'"), std::string::npos) << e.what();
  }
  // A negative margin.
  std::vector<std::vector<CollisionShape>> cubes(m.nlinks);
  cubes[linkOf(m, "A")].push_back(box(1.0));
  cubes[linkOf(m, "B")].push_back(box(1.0));
  const InterferenceChecker checker(m, c.graph, cubes, {});
  VecX a(1), b(1);
  a << 0;
  b << -1;
  MotionCheckOptions o;
  o.margin = -0.01;
  EXPECT_THROW(checker.alongMotion(Motion::fromSegments({"slide"}, a, {{b, 1.0}}), o), std::invalid_argument);
  // A closed tetrahedron is a 2-manifold; with a face missing it is open.
  TriangleMesh tet;
  tet.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_EQ(meshManifoldProblem(tet), "");
  tet.triangles.pop_back();
  EXPECT_NE(meshManifoldProblem(tet).find("3 open edges"), std::string::npos) << meshManifoldProblem(tet);
}

}  // namespace
}  // namespace rs
