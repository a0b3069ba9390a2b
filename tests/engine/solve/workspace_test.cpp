// Workspace by sampling, checked against closed forms: the planar two-link arm's annulus
// (area, inner and outer boundary radii, manipulability l1 l2 |sin q2|, singular circles), the
// PUMA 560's reach from its published DH parameters and its elbow and shoulder singular
// surfaces, refined and traced by continuation; the HR120's singular set for its wrist centre
// and its tool point (on the S axis within its limits, the straight elbow at full stretch with
// the U limit opened) against its arm-plane geometry; determinism across thread counts; bad input.
#include "engine/solve/workspace.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/singular_set.hpp"
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <fstream>

namespace rs {
namespace {

const std::string kSource = RSTATION_SOURCE_DIR;
constexpr double l1 = 1.0, l2 = 0.6;  // tests/engine/solve/data/two_link_planar.yaml

Model twoLink() { return compile(flatten(loadScene(kSource + "/tests/engine/solve/data/two_link_planar.yaml"))); }
Model puma() { return compile(flatten(loadScene(kSource + "/scenes/puma560.yaml"))); }

WorkspaceResult twoLinkWorkspace(long long samples = 400000, int threads = 2) {
  WorkspaceOptions o;
  o.frame = "L2.tool";
  o.samples = samples;
  o.threads = threads;
  o.seed = 11;
  return computeWorkspace(twoLink(), o);
}

double radius(const Vec3& p) { return std::hypot(p.x(), p.y()); }

// Area of the annulus l1 − l2 ≤ r ≤ l1 + l2; a voxel count can be off by about the boundary
// length times the voxel edge.
TEST(TwoLinkWorkspace, AreaIsTheAnnulusWithinPerimeterTimesVoxel) {
  const WorkspaceResult r = twoLinkWorkspace();
  ASSERT_EQ(r.dimension, 2);
  EXPECT_EQ(r.grid.dims[2], 1);
  const double area = M_PI * ((l1 + l2) * (l1 + l2) - (l1 - l2) * (l1 - l2));
  const double perimeter = 2.0 * M_PI * ((l1 + l2) + (l1 - l2));
  EXPECT_NEAR(r.volume, area, perimeter * r.grid.size);
  EXPECT_EQ(r.accepted, r.samples);
  // Default voxel: about reach / 64.
  EXPECT_NEAR(r.grid.size, (l1 + l2) / 64.0, 0.05 * (l1 + l2) / 64.0);
}

// Every boundary voxel lies on one of the two circles r = l1 + l2 and r = |l1 − l2|, within a
// voxel: a hit voxel's centre is within v/√2 of a reachable point, its empty neighbour a voxel
// further out (or in).
TEST(TwoLinkWorkspace, BoundaryVoxelsLieOnTheInnerAndOuterCircles) {
  const WorkspaceResult r = twoLinkWorkspace();
  const double v = r.grid.size;
  double outer_max = 0.0, inner_min = HUGE_VAL;
  int outer = 0, inner = 0;
  for (std::size_t n : r.boundary) {
    const double rho = radius(r.grid.center(n));
    if (rho > l1) {
      ++outer;
      EXPECT_LE(rho, l1 + l2 + v) << "outer boundary voxel at r = " << rho;
      EXPECT_GE(rho, l1 + l2 - 2.0 * v) << "outer boundary voxel at r = " << rho;
      outer_max = std::max(outer_max, rho);
    } else {
      ++inner;
      EXPECT_GE(rho, l1 - l2 - v) << "inner boundary voxel at r = " << rho;
      EXPECT_LE(rho, l1 - l2 + 2.0 * v) << "inner boundary voxel at r = " << rho;
      inner_min = std::min(inner_min, rho);
    }
  }
  EXPECT_GT(outer, 0);
  EXPECT_GT(inner, 0);
  EXPECT_NEAR(outer_max, l1 + l2, v);
  EXPECT_NEAR(inner_min, l1 - l2, v);
  // The sampled reach (points, not voxels) approaches l1 + l2 from below.
  EXPECT_LE(r.reach, l1 + l2 + 1e-12);
  EXPECT_GT(r.reach, l1 + l2 - 1e-3);
}

// Yoshikawa: w = l1 l2 |sin q2|, and r² = l1² + l2² + 2 l1 l2 cos q2 fixes q2 by the radius, so
// w(r) = sqrt(l1² l2² − ((r² − l1² − l2²) / 2)²); a voxel's largest w lies within w's range over
// the radii its samples can have (centre ± v/√2).
TEST(TwoLinkWorkspace, ManipulabilityIsL1L2SinQ2OverTheAnnulus) {
  const WorkspaceResult r = twoLinkWorkspace();
  EXPECT_EQ(r.rank, 2);
  EXPECT_LE(r.max_manipulability, l1 * l2 + 1e-12);
  EXPECT_GT(r.max_manipulability, l1 * l2 * (1.0 - 1e-4));
  auto w_of = [](double rho) {
    const double c = (rho * rho - l1 * l1 - l2 * l2) / 2.0;
    return std::sqrt(std::max(0.0, l1 * l1 * l2 * l2 - c * c));
  };
  const double half = r.grid.size / std::sqrt(2.0);
  int checked = 0;
  for (std::size_t n = 0; n < r.grid.hits.size(); ++n) {
    if (r.grid.hits[n] == 0) continue;
    const double rho = radius(r.grid.center(n));
    double lo = HUGE_VAL, hi = 0.0;
    for (int s = 0; s <= 40; ++s) {
      const double w = w_of(std::clamp(rho - half + 2.0 * half * s / 40.0, l1 - l2, l1 + l2));
      lo = std::min(lo, w), hi = std::max(hi, w);
    }
    const float w = r.grid.manipulability[n];
    EXPECT_GE(w, lo - 1e-3) << "voxel at r = " << rho;
    EXPECT_LE(w, hi + 1e-3) << "voxel at r = " << rho;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

// σ_2(J_p) = 0 exactly when the arm is stretched or folded (q2 = 0 or ±π): the refined singular
// points lie on the two boundary circles.
TEST(TwoLinkWorkspace, SingularPointsAreTheStretchedAndFoldedArm) {
  const WorkspaceResult r = twoLinkWorkspace();
  ASSERT_GT(r.singular.size(), 100u);
  int on_outer = 0, on_inner = 0;
  for (const SingularPoint& s : r.singular) {
    const double rho = radius(s.position);
    const bool outer = std::abs(rho - (l1 + l2)) < 1e-7, inner = std::abs(rho - (l1 - l2)) < 1e-7;
    EXPECT_TRUE(outer || inner) << "singular point at r = " << rho << ", q2 = " << s.q[1];
    on_outer += outer, on_inner += inner;
    EXPECT_NEAR(std::abs(std::sin(s.q[1])), 0.0, 1e-7);
  }
  EXPECT_GT(on_outer, 0);
  EXPECT_GT(on_inner, 0);
}

// Continuation from the singular points traces the whole singular set: every traced point of
// the two-link arm is on r = l1 + l2 (q2 = 0) or r = l1 − l2 (q2 = ±π, on the limits) to 1e-9,
// and with full-turn limits on q1 the curves cover both circles all the way round.
TEST(TwoLinkWorkspace, TracedSingularCurvesAreTheTwoCirclesAllTheWayRound) {
  const WorkspaceResult r = twoLinkWorkspace();
  ASSERT_GE(r.singular_curves.size(), 2u);
  constexpr int kBins = 3600;
  std::vector<char> outer(kBins, 0), inner(kBins, 0);
  auto bin = [](const Vec3& p) {
    return std::clamp(static_cast<int>((std::atan2(p.y(), p.x()) + M_PI) / (2.0 * M_PI) * kBins), 0, kBins - 1);
  };
  long long points = 0;
  for (const SingularCurve& c : r.singular_curves) {
    EXPECT_EQ(c.fixed, -1);
    ASSERT_EQ(c.points.size(), c.q.size());
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const double rho = radius(c.points[i]);
      const bool on_outer = std::abs(rho - (l1 + l2)) < 1e-9, on_inner = std::abs(rho - (l1 - l2)) < 1e-9;
      EXPECT_TRUE(on_outer || on_inner) << "traced point at r = " << rho << ", q2 = " << c.q[i][1];
      EXPECT_NEAR(std::abs(c.points[i].z()), 0.0, 1e-12);
      ++points;
      if (i == 0) continue;
      // The arc between consecutive points (short: a step of the continuation) is covered.
      std::vector<char>& cover = on_outer ? outer : inner;
      const double a0 = std::atan2(c.points[i - 1].y(), c.points[i - 1].x()), a1 = std::atan2(c.points[i].y(), c.points[i].x());
      double da = std::remainder(a1 - a0, 2.0 * M_PI);
      EXPECT_LT(std::abs(da), 0.2);
      const int n = 1 + static_cast<int>(std::abs(da) / (2.0 * M_PI) * kBins * 4);
      for (int k = 0; k <= n; ++k) {
        const double a = a0 + da * k / n;
        cover[bin(Vec3(std::cos(a), std::sin(a), 0))] = 1;
      }
    }
  }
  EXPECT_EQ(points, r.curve_points);
  const double outer_coverage = std::count(outer.begin(), outer.end(), 1) / double(kBins);
  const double inner_coverage = std::count(inner.begin(), inner.end(), 1) / double(kBins);
  EXPECT_GT(outer_coverage, 0.99);
  EXPECT_GT(inner_coverage, 0.99);
  EXPECT_GT(r.continuation_steps, 0);
}

// Per-chunk generators and merged accumulators: the result does not depend on the thread count.
TEST(TwoLinkWorkspace, SameSeedSameResultOnOneOrThreeThreads) {
  const WorkspaceResult a = twoLinkWorkspace(50000, 1), b = twoLinkWorkspace(50000, 3);
  EXPECT_EQ(a.grid.hits, b.grid.hits);
  EXPECT_EQ(a.grid.manipulability, b.grid.manipulability);
  EXPECT_EQ(a.singular.size(), b.singular.size());
  EXPECT_EQ(a.singular_curves.size(), b.singular_curves.size());
  EXPECT_EQ(a.curve_points, b.curve_points);
  EXPECT_EQ(a.reach, b.reach);
}

// The filter drops samples (the app's hook for self-colliding ones); elbow-down alone
// (q2 ≤ 0) still covers the whole annulus.
TEST(TwoLinkWorkspace, FilterDropsSamples) {
  WorkspaceOptions o;
  o.frame = "L2.tool";
  o.samples = 100000;
  o.filter = [](const VecX& q) { return q[1] <= 0.0; };
  const WorkspaceResult r = computeWorkspace(twoLink(), o);
  EXPECT_EQ(r.accepted + r.rejected_filter, r.samples);
  EXPECT_NEAR(static_cast<double>(r.rejected_filter) / r.samples, 0.5, 0.01);
  EXPECT_LE(r.reach, l1 + l2 + 1e-12);
  EXPECT_GT(r.reach, l1 + l2 - 1e-2);
}

// PUMA 560 (Armstrong, Khatib and Burdick): the wrist centre (origin of frames 4, 5 and 6) is at
// d3 = 0.15005 m across the arm plane and, in that plane, at a2 + (a3, d4) turned by q3 from the
// shoulder, so its farthest distance from the shoulder is sqrt(d3² + (a2 + sqrt(a3² + d4²))²),
// reached with the arm horizontal; its distance from the j1 axis (through the shoulder) is then the
// same, and never more. The sample maximum is below it and within a voxel of it.
TEST(PumaWorkspace, ReachIsThePublishedMaximum) {
  constexpr double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318;
  const double reach = std::sqrt(d3 * d3 + std::pow(a2 + std::hypot(a3, d4), 2));
  WorkspaceOptions o;
  o.frame = "L4";
  o.samples = 200000;
  o.threads = 2;
  const WorkspaceResult r = computeWorkspace(puma(), o);
  EXPECT_EQ(r.rank, 3);
  EXPECT_LE(r.reach, reach + 1e-9);
  EXPECT_GT(r.reach, reach - r.grid.size);
  EXPECT_NEAR(r.axis.z(), 1.0, 1e-12);
  EXPECT_EQ(r.dimension, 3);
}

// Singular surfaces of the PUMA's wrist centre: the elbow (the forearm (a3, d4) in line with the
// upper arm a2: in-plane distance from the shoulder a2 ± sqrt(a3² + d4²)) and the shoulder (the
// wrist centre's in-plane projection on the j1 axis: distance d3 from the axis).
TEST(PumaWorkspace, SingularPointsAreOnTheElbowOrShoulderSurfaces) {
  constexpr double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318, d1 = 0.67183;
  const double s = std::hypot(a3, d4);
  WorkspaceOptions o;
  o.frame = "L4";
  o.samples = 100000;
  const WorkspaceResult r = computeWorkspace(puma(), o);
  ASSERT_GT(r.singular.size(), 50u);
  int elbow = 0, shoulder = 0;
  for (const SingularPoint& sp : r.singular) {
    const Vec3 d = sp.position - Vec3(0, 0, d1);  // from the shoulder
    const double in_plane = std::sqrt(std::max(0.0, d.squaredNorm() - d3 * d3));
    const bool is_elbow = std::abs(in_plane - (a2 + s)) < 1e-6 || std::abs(in_plane - std::abs(a2 - s)) < 1e-6;
    const bool is_shoulder = std::abs(std::hypot(d.x(), d.y()) - d3) < 1e-6;
    EXPECT_TRUE(is_elbow || is_shoulder) << "singular point " << sp.position.transpose();
    elbow += is_elbow, shoulder += is_shoulder;
  }
  EXPECT_GT(elbow, 0);
}

// The same surfaces traced by continuation (curves of q1 fixed and of q2 fixed): every traced
// wrist-centre position is on the elbow sphere (in-plane distance a2 ± sqrt(a3² + d4²) from the
// shoulder) or the shoulder cylinder (distance d3 from the j1 axis) to 1e-6, within the joint
// limits, and both surfaces are traced.
TEST(PumaWorkspace, TracedSingularCurvesAreOnTheElbowOrShoulderSurfaces) {
  constexpr double a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318, d1 = 0.67183;
  const double s = std::hypot(a3, d4);
  const Model model = puma();
  WorkspaceOptions o;
  o.frame = "L4";
  o.samples = 100000;
  const WorkspaceResult r = computeWorkspace(model, o);
  ASSERT_GT(r.singular_curves.size(), 10u);
  long long elbow = 0, shoulder = 0, points = 0;
  std::set<int> families;
  for (const SingularCurve& c : r.singular_curves) {
    families.insert(c.fixed);
    EXPECT_GE(c.points.size(), 2u);
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      const Vec3 d = c.points[i] - Vec3(0, 0, d1);
      const double in_plane = std::sqrt(std::max(0.0, d.squaredNorm() - d3 * d3));
      const bool is_elbow = std::abs(in_plane - (a2 + s)) < 1e-6 || std::abs(in_plane - std::abs(a2 - s)) < 1e-6;
      const bool is_shoulder = std::abs(std::hypot(d.x(), d.y()) - d3) < 1e-6;
      EXPECT_TRUE(is_elbow || is_shoulder) << "traced point " << c.points[i].transpose();
      elbow += is_elbow, shoulder += is_shoulder, ++points;
      for (int j = 0; j < model.nq; ++j) {
        EXPECT_GE(c.q[i][j], model.q_lower[j]);
        EXPECT_LE(c.q[i][j], model.q_upper[j]);
      }
      if (c.fixed >= 0) {
        EXPECT_EQ(c.q[i][c.fixed], c.q[0][c.fixed]);
      }
    }
  }
  EXPECT_GT(elbow, 100);
  EXPECT_GT(shoulder, 100);
  EXPECT_TRUE(families.count(0) && families.count(1));
}

std::string writeScene(const std::string& name, const std::string& text) {
  const std::string path = test::tempPathOfThisTest("rstation_workspace_test", "_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(WorkspaceInput, UnknownFrameIsAnErrorWithASuggestion) {
  WorkspaceOptions o;
  o.frame = "L2.tol";
  try {
    computeWorkspace(twoLink(), o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no frame 'L2.tol'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("L2.tool"), std::string::npos) << e.what();
  }
}

TEST(WorkspaceInput, SamplesMustBePositive) {
  WorkspaceOptions o;
  o.samples = 0;
  EXPECT_THROW(computeWorkspace(twoLink(), o), std::invalid_argument);
  o.samples = -5;
  EXPECT_THROW(computeWorkspace(twoLink(), o), std::invalid_argument);
}

// A revolute joint without limits is sampled over ±π, and the result says so; the annulus is
// the same.
TEST(WorkspaceInput, RevoluteWithoutLimitsIsSampledOverPlusMinusPiWithAWarning) {
  const std::string path = writeScene("no_limits.yaml", R"(module: arm
ground: base
links:
  - name: base
  - name: L1
    ports:
      - {name: tip, xyz: [1.0, 0, 0]}
  - name: L2
    ports:
      - {name: tool, xyz: [0.6, 0, 0]}
joints:
  - {name: j1, type: revolute, parent: base, child: L1, axis: [0, 0, 1]}
  - {name: j2, type: revolute, parent: L1.tip, child: L2, axis: [0, 0, 1]}
)");
  WorkspaceOptions o;
  o.frame = "L2.tool";
  o.samples = 100000;
  const WorkspaceResult r = computeWorkspace(compile(flatten(loadScene(path))), o);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find("'j1'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("±π"), std::string::npos) << r.warnings[0];
  EXPECT_GT(r.reach, l1 + l2 - 1e-2);
}

TEST(WorkspaceInput, PrismaticWithoutLimitsIsAnError) {
  const std::string path = writeScene("slider.yaml", R"(module: slider
ground: base
links:
  - name: base
  - name: carriage
joints:
  - {name: s, type: prismatic, parent: base, child: carriage, axis: [1, 0, 0]}
)");
  WorkspaceOptions o;
  o.frame = "carriage";
  EXPECT_THROW(computeWorkspace(compile(flatten(loadScene(path))), o), std::invalid_argument);
}

// A closed chain: the four-bar's samples close their loop or are dropped, never both.
TEST(WorkspaceLoops, FourBarSamplesCloseOrAreDropped) {
  const Model m = compile(flatten(loadScene(kSource + "/scenes/fourbar.yaml")));
  WorkspaceOptions o;
  o.samples = 20000;
  const WorkspaceResult r = computeWorkspace(m, o);
  EXPECT_EQ(r.accepted + r.rejected_loops + r.rejected_limits, r.samples);
  EXPECT_GT(r.accepted, 0);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// The gear train does not change where the tool goes: with the HR120's base and wrist at the
// low level (motors driving through reducers and bevel trains) the main joints are sampled as
// at the high level and the tool reaches the same points.
TEST(Workspace, TheHr120ReachesTheSamePointsThroughItsGearTrainsAtTheLowLevel) {
  const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
  auto every = [](Level l) { return LevelOverrides{{"", l}, {"base", l}, {"wrist", l}}; };
  const Model high = compile(flatten(scene, every(Level::High)));
  const Model low = compile(flatten(scene, every(Level::Low)));
  WorkspaceOptions o;
  o.frame = "wrist/flange.tool";
  o.samples = 3000;
  o.threads = 2;
  o.voxel = 0.05;
  o.max_singular_points = 0;
  const WorkspaceResult a = computeWorkspace(high, o);
  const WorkspaceResult b = computeWorkspace(low, o);
  EXPECT_EQ(b.rejected_loops, 0);
  EXPECT_NEAR(a.reach, b.reach, 1e-9);
  EXPECT_EQ(a.occupied, b.occupied);
  EXPECT_NEAR(a.volume, b.volume, 1e-12);
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// ---- The HR120's singular set (issue 16). Its arm plane from scenes/hr120_base.yaml and
// hr120_wrist.yaml: the shoulder axis L (along the waist's y) a1 = 0.30 m ahead of the S axis and
// h = 0.75 m above the floor (waist.shoulder 0.30 over base.s_axis 0.45); the lower arm l2 = 1.05 m
// (lower_arm.elbow); from the elbow to the wrist centre (d4, a3) = (0.35 + 0.80, 0.20) in the upper
// arm's frame (upper_arm.wrist_mount, then forearm.b); the tool point 0.20 m beyond the wrist
// centre along R2 (wristbody.r2 + flange.tool). A positive angle about +y turns +z towards +x.
constexpr double kA1 = 0.30, kH = 0.75, kL2 = 1.05, kD4 = 1.15, kA3 = 0.20, kTool = 0.20;

Model hr120(Level level) {
  const Scene scene = loadScene(kSource + "/scenes/hr120.yaml");
  return compile(flatten(scene, {{"", Level::High}, {"base", level}, {"wrist", Level::High}}));
}

int coordinate(const Model& m, const std::string& name) {
  for (int i = 0; i < m.nq; ++i)
    if (m.q_name[i] == name) return i;
  ADD_FAILURE() << "no coordinate " << name;
  return 0;
}

// The wrist centre in closed form from q_S, q_L, q_U: in the waist frame
//   W = (a1, 0, h) + l2 (sin q_L, 0, cos q_L) + R_y(q_L + q_U) (d4, 0, a3),
// turned by q_S about the vertical S axis through the origin.
Vec3 wristCentre(double qS, double qL, double qU) {
  const double c = qL + qU;
  const Vec3 w(kA1 + kL2 * std::sin(qL) + kD4 * std::cos(c) + kA3 * std::sin(c), 0.0,
               kH + kL2 * std::cos(qL) - kD4 * std::sin(c) + kA3 * std::cos(c));
  return Vec3(std::cos(qS) * w.x(), std::sin(qS) * w.x(), w.z());
}

// Distance of p from the shoulder axis L: through (a1, 0, h) along y, turned by q_S.
double fromShoulderAxis(const Vec3& p, double qS) {
  const Vec3 o(kA1 * std::cos(qS), kA1 * std::sin(qS), kH), axis(-std::sin(qS), std::cos(qS), 0.0);
  const Vec3 d = p - o;
  return (d - d.dot(axis) * axis).norm();
}

double fromSAxis(const Vec3& p) { return std::hypot(p.x(), p.y()); }

WorkspaceResult hr120Workspace(const Model& m, const std::string& frame, long long samples) {
  WorkspaceOptions o;
  o.frame = frame;
  o.samples = samples;
  o.threads = 2;
  return computeWorkspace(m, o);
}

// The outer boundary at full stretch. The elbow is straight when the upper arm's (d4, a3) lies
// along the lower arm: R_y(q_U)(d4, 0, a3) ∥ +z, i.e. d4 cos q_U + a3 sin q_U = 0, so
// q_U* = −atan2(d4, a3) = −80.13°, past the scene's −70° limit: there the arm cannot stretch
// and its outer boundary is the limit (the singular set within the limits is on the S axis,
// next test). With the limit opened to −100° the stretched arm's positional Jacobian loses rank
// (the L and U columns in line), and the traced set of the wrist centre is that and the S axis
// only: every traced point has q_U = q_U* and is l2 + sqrt(d4² + a3²) = 2.2173 m from the
// shoulder axis, or is on the S axis (to 1e-6); both are traced. The tool point 0.20 m further
// out, the wrist free (rank of the 3 × 6 J_p): its full stretch is the straight elbow with the
// tool in line, l2 + sqrt(d4² + a3²) + 0.20 m from the shoulder axis; every traced point of the
// tool is that, or B = 0 with elbow and tool in line (q_U = −atan2(d4 + 0.20, a3), at
// l2 + sqrt((d4 + 0.20)² + a3²)), or has the tool or the wrist centre on the S axis.
TEST(Hr120SingularSet, TracesTheOuterBoundaryAtFullStretchWhereTheElbowIsStraight) {
  Model m = hr120(Level::High);
  const int S = coordinate(m, "base/S"), L = coordinate(m, "base/L"), U = coordinate(m, "base/U");
  const int B = coordinate(m, "wrist/B");
  m.q_lower[U] = -100.0 * M_PI / 180.0;
  const double straight = -std::atan2(kD4, kA3), stretch = kL2 + std::hypot(kD4, kA3);
  {
    const WorkspaceResult r = hr120Workspace(m, "wrist/wristbody", 40000);
    ASSERT_GT(r.singular.size(), 0u);
    ASSERT_GT(r.singular_curves.size(), 0u);
    long long stretched = 0, on_axis = 0;
    for (const SingularCurve& c : r.singular_curves)
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        const VecX& q = c.q[i];
        EXPECT_NEAR((c.points[i] - wristCentre(q[S], q[L], q[U])).norm(), 0.0, 1e-9);
        const bool is_stretched =
            std::abs(q[U] - straight) < 1e-6 && std::abs(fromShoulderAxis(c.points[i], q[S]) - stretch) < 1e-6;
        const bool is_on_axis = fromSAxis(c.points[i]) < 1e-6;
        EXPECT_TRUE(is_stretched || is_on_axis) << "traced point " << c.points[i].transpose() << ", q_U " << q[U];
        stretched += is_stretched, on_axis += is_on_axis;
      }
    EXPECT_GT(stretched, 100);
    EXPECT_GT(on_axis, 100);
  }
  {
    const WorkspaceResult r = hr120Workspace(m, "wrist/flange.tool", 30000);
    ASSERT_GT(r.singular.size(), 0u);
    ASSERT_GT(r.singular_curves.size(), 0u);
    const double tool_straight = -std::atan2(kD4 + kTool, kA3), tool_stretch = kL2 + std::hypot(kD4 + kTool, kA3);
    long long full_stretch = 0;
    for (const SingularCurve& c : r.singular_curves)
      for (std::size_t i = 0; i < c.points.size(); ++i) {
        const VecX& q = c.q[i];
        const Vec3& p = c.points[i];
        const bool at_full_stretch = std::abs(q[U] - straight) < 1e-6 && std::abs(fromShoulderAxis(p, q[S]) - (stretch + kTool)) < 1e-6;
        const bool in_line = std::abs(q[B]) < 1e-6 && std::abs(q[U] - tool_straight) < 1e-6 &&
                             std::abs(fromShoulderAxis(p, q[S]) - tool_stretch) < 1e-6;
        const bool on_axis = fromSAxis(p) < 1e-6 || fromSAxis(wristCentre(q[S], q[L], q[U])) < 1e-6;
        EXPECT_TRUE(at_full_stretch || in_line || on_axis) << "traced tool point " << p.transpose();
        full_stretch += at_full_stretch;
      }
    EXPECT_GT(full_stretch, 50);
  }
}

// Within the scene's limits the elbow does not straighten, and the singular set is where the
// S axis cannot help: the wrist centre on it (its 3 × 3 J_p loses the S column), every traced
// point on the S axis to 1e-6; for the tool point with the wrist free, the tool on the S axis
// (B = 0, R1 ∈ {0, π}: the wrist moves the tool only across the arm plane) or 0.20 m from it
// (the wrist centre on the axis and the tool along the shoulder axis: nothing moves it along
// that axis). With the base at the low level (the parallelogram closed, U following from the
// crank through it) the wrist centre's set is the same.
TEST(Hr120SingularSet, WithinTheLimitsTheSetIsOnTheSAxisForTheWristCentreAndTheTool) {
  const Model high = hr120(Level::High);
  for (const std::string frame : {"wrist/wristbody", "wrist/flange.tool"}) {
    const bool tool = frame == "wrist/flange.tool";
    const WorkspaceResult r = hr120Workspace(high, frame, tool ? 60000 : 20000);
    EXPECT_GT(r.singular.size(), 0u) << frame;
    EXPECT_GT(r.singular_curves.size(), 0u) << frame;
    long long off = 0, on = 0;
    for (const SingularCurve& c : r.singular_curves)
      for (const Vec3& p : c.points) {
        const double rho = fromSAxis(p);
        const bool ok = rho < 1e-6 || (tool && std::abs(rho - kTool) < 1e-6);
        EXPECT_TRUE(ok) << frame << ": traced point " << p.transpose() << " at " << rho << " m from the S axis";
        off += tool && std::abs(rho - kTool) < 1e-6, on += rho < 1e-6;
      }
    EXPECT_GT(on, 100) << frame;
    if (tool) {
      EXPECT_GT(off, 100);
    }
  }
  const WorkspaceResult low = hr120Workspace(hr120(Level::Low), "wrist/wristbody", 6000);
  EXPECT_EQ(low.rejected_loops, 0);
  EXPECT_GT(low.singular.size(), 0u);
  ASSERT_GT(low.singular_curves.size(), 0u);
  for (const SingularCurve& c : low.singular_curves)
    for (const Vec3& p : c.points) EXPECT_LT(fromSAxis(p), 1e-6) << "low level: traced point " << p.transpose();
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// ---- The sampler's fast path (issue 16): one pass along the frame's path, a closed-form
// derivative of J_p, sin and cos at once, a dense shared voxel box.

// Open chains: the PUMA's wrist centre (q4 leaves it where it is and is folded away: three
// joints), the two-link tool point and the HR120's tool point at the high level (0.20 m past the
// wrist centre along R2, so R2 is folded away: five joints). The one-pass position and J_p agree
// with the product of exponentials over the whole tree and the body Jacobian turned into ground
// axes (kinematics.hpp) to 1e-12, the folded joints' columns zero.
TEST(WorkspaceFastPath, OnePassAlongThePathIsTheProductOfExponentialsAndTheBodyJacobian) {
  const Scene hr = loadScene(kSource + "/scenes/hr120.yaml");
  const Model hr_high = compile(flatten(hr, {{"", Level::High}, {"base", Level::High}, {"wrist", Level::High}}));
  const Model models[] = {puma(), twoLink(), hr_high};
  const char* frames[] = {"L4", "L2.tool", "wrist/flange.tool"};
  for (int c = 0; c < 3; ++c) {
    const Model& m = models[c];
    const int f = m.findFrame(frames[c]);
    ASSERT_GE(f, 0) << frames[c];
    ASSERT_TRUE(ChainKinematics::applies(m, f)) << frames[c];
    ChainKinematics chain(m, f);
    EXPECT_EQ(chain.coordinates().size(), c == 0 ? 3u : c == 1 ? 2u : 5u) << frames[c];
    Data data(m);
    Mat6X J(6, m.nq);
    std::uint64_t state = 7;
    for (int trial = 0; trial < 200; ++trial) {
      VecX q(m.nq);
      for (int i = 0; i < m.nq; ++i) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        const double u = static_cast<double>(state >> 11) * 0x1.0p-53;
        const double lo = std::isfinite(m.q_lower[i]) ? m.q_lower[i] : -M_PI, hi = std::isfinite(m.q_upper[i]) ? m.q_upper[i] : M_PI;
        q[i] = lo + (hi - lo) * u;
      }
      const Vec3 p = chain.evaluate(q);
      forwardKinematics(m, data, q);
      const SE3 T = framePose(m, data, f);
      frameJacobianBody(m, data, f, J);
      const Mat3X Jp = T.R * J.bottomRows<3>();
      EXPECT_LT((p - T.p).norm(), 1e-12) << frames[c];
      Mat3X Jc = Mat3X::Zero(3, m.nq);
      for (std::size_t j = 0; j < chain.coordinates().size(); ++j) Jc.col(chain.coordinates()[j]) = chain.columns()[j];
      EXPECT_LT((Jc - Jp).cwiseAbs().maxCoeff(), 1e-12) << frames[c] << " at trial " << trial;
    }
  }
}

// ∂J_p/∂q_i in closed form (ω_i × c_j outboard of i, ω_j × c_i otherwise) against central
// differences of J_p (h = 1e-6: agreement to about h² and the rounding over h), on the HR120's
// tool point: five joints move it, R2 (the last) does not, and its derivative is zero.
TEST(WorkspaceFastPath, ClosedFormDerivativeOfTheJacobianIsTheCentralDifference) {
  const Scene hr = loadScene(kSource + "/scenes/hr120.yaml");
  const Model m = compile(flatten(hr, {{"", Level::High}, {"base", Level::High}, {"wrist", Level::High}}));
  SingularSetProblem problem;
  problem.model = &m;
  problem.frame = m.findFrame("wrist/flange.tool");
  for (int i = 0; i < m.nq; ++i) problem.cols.push_back(i);
  PositionEvaluator ev(problem);
  ASSERT_TRUE(ev.chain());
  VecX q = m.q_init;
  for (int i = 0; i < m.nq; ++i) q[i] += 0.3 + 0.1 * i;
  constexpr double h = 1e-6;
  Mat3X dJ, Jp(3, m.nq), Jm(3, m.nq);
  for (int i = 0; i < m.nq; ++i) {
    VecX a = q, b = q;
    a[i] += h, b[i] -= h;
    ev.evaluate(a, Jp);
    ev.evaluate(b, Jm);
    const Mat3X fd = (Jp - Jm) / (2.0 * h);
    ev.evaluate(q);
    ev.derivative(i, dJ);
    EXPECT_LT((dJ - fd).cwiseAbs().maxCoeff(), 1e-8) << "coordinate " << i;
    if (i + 1 < m.nq) {
      EXPECT_GT(dJ.cwiseAbs().maxCoeff(), 1e-3) << "coordinate " << i;
    } else {
      EXPECT_EQ(dJ.cwiseAbs().maxCoeff(), 0.0);
    }
  }
}

// sin and cos at once against the long-double sinl and cosl over joint angles and far beyond:
// an absolute error below 2.5e-16, sin² + cos² = 1 to 5e-16.
TEST(WorkspaceFastPath, SinCosIsSinAndCosToTheLastBits) {
  double worst = 0.0, worst_norm = 0.0;
  std::uint64_t state = 3;
  for (int n = 0; n < 200000; ++n) {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(state >> 11) * 0x1.0p-53;
    const double x = (u - 0.5) * (n % 2 ? 2.0 * M_PI : 2000.0);
    double s, c;
    sinCos(x, s, c);
    worst = std::max({worst, static_cast<double>(std::fabs(s - sinl(x))), static_cast<double>(std::fabs(c - cosl(x)))});
    worst_norm = std::max(worst_norm, std::abs(s * s + c * c - 1.0));
  }
  EXPECT_LT(worst, 2.5e-16);
  EXPECT_LT(worst_norm, 5e-16);
  double s, c;
  sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
}

// Every accepted sample lands in exactly one voxel, and a voxel keeps the largest w of its
// samples: the hits add up to the samples accepted and the largest voxel w is the largest w
// sampled, in the dense box (128 voxels across) and in the maps of voxels outside it (220
// across: the padded box would pass its limit of 2^23 voxels, and every voxel is in a map), on
// one and two threads.
TEST(WorkspaceFastPath, HitsAddUpToTheAcceptedSamplesInTheDenseBoxAndOutsideIt) {
  const Model m = puma();
  for (const int divisions : {128, 220})
    for (const int threads : {1, 2}) {
      WorkspaceOptions o;
      o.frame = "L4";
      o.samples = 30000;
      o.threads = threads;
      o.voxel_divisions = divisions;
      o.max_singular_points = 0;
      const WorkspaceResult r = computeWorkspace(m, o);
      long long hits = 0;
      for (std::uint32_t h : r.grid.hits) hits += h;
      EXPECT_EQ(hits, r.accepted) << divisions << " voxels across, threads " << threads;
      EXPECT_EQ(*std::max_element(r.grid.manipulability.begin(), r.grid.manipulability.end()),
                static_cast<float>(r.max_manipulability));
    }
}

}  // namespace
}  // namespace rs
