// Workspace by sampling, checked against closed forms: the planar two-link arm's annulus
// (area, inner and outer boundary radii, manipulability l1 l2 |sin q2|, singular circles), the
// PUMA 560's reach from its published DH parameters and its elbow and shoulder singular
// surfaces, refined and traced by continuation; determinism across thread counts; bad input.
#include "engine/solve/workspace.hpp"

#include "engine/model/scene_io.hpp"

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
  const auto dir = std::filesystem::temp_directory_path() / "rstation_workspace_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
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
