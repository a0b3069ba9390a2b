// Gear loops (engine/format/gears.cpp, BuildGM) and kinematics through them.
//
// The physical facts checked here never use the extracted coefficients: no slip is checked
// from forward kinematics alone (the velocities of the two gear bodies at the pitch point,
// which this file finds from the gears' own geometry), Willis' formula and the gearbox ratio
// against the numbers of teeth, the Bendix and Figure-4 wrists against the coupling matrices
// derived by hand in their files.
#include "engine/format/gears.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace rs {
namespace {

namespace fs = std::filesystem;

std::string scenePath(const std::string& name) { return std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name; }

struct Loaded {
  FlatGraph graph;
  Model model;
};

Loaded load(const std::string& name, const LevelOverrides& levels = {}) {
  Loaded l;
  l.graph = flatten(loadScene(scenePath(name)), levels);
  l.model = compile(l.graph);
  return l;
}

std::string writeScene(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("rstation_gears_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

Loaded loadText(const std::string& name, const std::string& text, const LevelOverrides& levels = {}) {
  Loaded l;
  l.graph = flatten(loadScene(writeScene(name, text)), levels);
  l.model = compile(l.graph);
  return l;
}

/// The SceneError message of compiling a scene text, or "" when it compiles.
std::string compileError(const std::string& name, const std::string& text) {
  try {
    loadText(name, text);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

int coordinate(const Model& m, const std::string& name) {
  const int i = m.findCoordinate(name);
  EXPECT_GE(i, 0) << name;
  return i;
}

// ----------------------------------------------------------------------------------------
// Pitch points from the gears' geometry (not from the extraction)
// ----------------------------------------------------------------------------------------

/// A gear body in the ground frame at the current poses: centre, unit axis, pitch radius.
struct WorldGear {
  Vec3 c, u;
  double r = 0.0;
  bool rack = false;
  int link = -1;
};

WorldGear worldGear(const Model& m, const Data& d, int flat_link) {
  for (const GearBody& g : m.gears)
    if (g.flat_link == flat_link) {
      const SE3& T = d.link_pose[g.link];
      return {T.act(g.center), T.R * g.axis, g.radius, g.rack, g.link};
    }
  ADD_FAILURE() << "no gear body on flat link " << flat_link;
  return {};
}

/// Velocity of the point x of a body with spatial twist V = (ω, v): v + ω × x.
Vec3 pointVelocity(const Vec6& V, const Vec3& x) { return V.tail<3>() + V.head<3>().cross(x); }

/// Component of x across the unit axis u.
Vec3 across(const Vec3& x, const Vec3& u) { return x - u * u.dot(x); }

/// Where the two bodies of a mesh touch: the pitch point on each (equal for gears and racks;
/// the two ends of a belt's straight span) and the tangent along which they must move alike.
struct PitchPoints {
  Vec3 pa, pb, t;
};

PitchPoints pitchPoints(const FlatMesh& mesh, const WorldGear& a, const WorldGear& b) {
  PitchPoints p;
  switch (mesh.type) {
    case MeshType::Spur: {
      // On the line of centres, r_a from a's axis.
      const Vec3 d = across(b.c - a.c, a.u).normalized();
      p.pa = p.pb = a.c + a.r * d;
      break;
    }
    case MeshType::Internal: {
      // On the ring's pitch circle, towards the pinion.
      const WorldGear& ring = a.r > b.r ? a : b;
      const WorldGear& pinion = a.r > b.r ? b : a;
      p.pa = p.pb = ring.c + ring.r * across(pinion.c - ring.c, ring.u).normalized();
      break;
    }
    case MeshType::Bevel: {
      // In the plane of the axes, between the half-axes h_a, h_b from the apex O towards the
      // gears: P = O + α h_a + β h_b lies r_a from axis a and r_b from axis b, so
      // β sin Σ = r_a and α sin Σ = r_b.
      const Vec3 w = a.c - b.c;
      const double uv = a.u.dot(b.u), da = a.u.dot(w), db = b.u.dot(w);
      const double s = (uv * db - da) / (1 - uv * uv);
      const Vec3 O = a.c + s * a.u;  // a's point closest to b's axis: the apex
      const Vec3 ha = (a.c - O).normalized(), hb = (b.c - O).normalized();
      const double sin_sigma = ha.cross(hb).norm();
      p.pa = p.pb = O + (b.r * ha + a.r * hb) / sin_sigma;
      break;
    }
    case MeshType::Rack: {
      // The foot on the rack's pitch line of the perpendicular from the pinion's axis.
      const WorldGear& rack = a.rack ? a : b;
      const WorldGear& pinion = a.rack ? b : a;
      const Vec3 n = rack.u.cross(pinion.u).normalized();  // common perpendicular
      // rack.c + s rack.u − (pinion.c + t pinion.u) ∥ n: solve the two components across n.
      Eigen::Matrix<double, 3, 3> A;
      A << rack.u, -pinion.u, -n;
      const Vec3 x = A.colPivHouseholderQr().solve(pinion.c - rack.c);
      p.pa = p.pb = rack.c + x[0] * rack.u;
      break;
    }
    case MeshType::Belt:
    case MeshType::Chain: {
      // The straight span: tangent points T = c + r n with n·(c_b − c_a) = r_a − r_b (open),
      // or T_b = c_b − r_b n with n·(c_b − c_a) = r_a + r_b (crossed).
      const Vec3 dd = across(b.c - a.c, a.u);
      const double D = dd.norm();
      const Vec3 e = dd / D, f = a.u.cross(e);
      const double cos_n = (mesh.crossed ? a.r + b.r : a.r - b.r) / D;
      const Vec3 n = cos_n * e + std::sqrt(1 - cos_n * cos_n) * f;
      p.pa = a.c + a.r * n;
      p.pb = b.c + (mesh.crossed ? -b.r : b.r) * n;
      break;
    }
  }
  // The tangent: the direction a's pitch circle (a rack: its pitch line; a belt: the span) runs.
  if (mesh.type == MeshType::Belt || mesh.type == MeshType::Chain)
    p.t = (p.pb - p.pa).normalized();
  else if (a.rack)
    p.t = a.u;
  else
    p.t = a.u.cross(across(p.pa - a.c, a.u)).normalized();
  return p;
}

/// Largest relative mismatch of the tangential pitch-point velocities over the meshes present,
/// from the link twists of data (forwardVelocity). Belts compare the surface speeds relative to
/// the link holding both pulleys. The scale is the larger of the two pitch-point speeds and of
/// |ω| r of either body (a pinion rolling on a fixed ring has zero speed at the pitch point).
double worstSlip(const FlatGraph& g, const Model& m, const Data& d, double* worst_full = nullptr) {
  double worst = 0.0, full = 0.0;
  for (size_t k = 0; k < g.meshes.size(); ++k) {
    const FlatMesh& mesh = g.meshes[k];
    if (g.modules[mesh.module].level != Level::Low) continue;
    const WorldGear a = worldGear(m, d, mesh.a), b = worldGear(m, d, mesh.b);
    const PitchPoints p = pitchPoints(mesh, a, b);
    Vec3 va = pointVelocity(d.link_twist[a.link], p.pa), vb = pointVelocity(d.link_twist[b.link], p.pb);
    if (mesh.type == MeshType::Belt || mesh.type == MeshType::Chain) {
      int carrier = -1;
      for (const GearLoop& gl : m.gear_loops)
        if (gl.mesh == static_cast<int>(k)) carrier = gl.carrier;
      va -= pointVelocity(d.link_twist[carrier], p.pa);
      vb -= pointVelocity(d.link_twist[carrier], p.pb);
    }
    const double scale = std::max({va.norm(), vb.norm(), d.link_twist[a.link].head<3>().norm() * a.r,
                                   d.link_twist[b.link].head<3>().norm() * b.r, 1e-300});
    // Rolling pitch surfaces: the whole relative velocity vanishes at the pitch point.
    if (mesh.type != MeshType::Belt && mesh.type != MeshType::Chain) full = std::max(full, (va - vb).norm() / scale);
    worst = std::max(worst, std::abs(va.dot(p.t) - vb.dot(p.t)) / scale);
  }
  if (worst_full) *worst_full = full;
  return worst;
}

/// Over `samples` random configurations reached through the extracted constraints (random
/// independent coordinates, loops closed from the assembly configuration) and random
/// independent rates, the worst relative tangential slip at any pitch point.
double slipOverRandomMotions(const Loaded& s, int samples, unsigned seed, double* worst_full = nullptr) {
  const Model& m = s.model;
  Data data(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-1.0, 1.0);
  double worst = 0.0, full = 0.0;
  for (int n = 0; n < samples; ++n) {
    VecX q = m.q_init;
    for (int i : m.independent) q[i] += angle(rng);
    const LoopSolveResult r = solveLoops(m, data, q, 1e-13, 200);
    EXPECT_TRUE(r.converged) << "sample " << n << " residual " << r.residual;
    loopVelocityMap(m, data, q);
    VecX qd = VecX::Zero(m.nq);
    for (int i : m.independent) qd[i] = rate(rng);
    completeVelocity(m, data, qd);  // q̇ = [q̇_u; Γ q̇_u]
    forwardVelocity(m, data, q, qd);
    double f = 0.0;
    worst = std::max(worst, worstSlip(s.graph, m, data, &f));
    full = std::max(full, f);
  }
  if (worst_full) *worst_full = full;
  return worst;
}

// ----------------------------------------------------------------------------------------
// No slip in every gear scene
// ----------------------------------------------------------------------------------------

class GearScene : public ::testing::TestWithParam<const char*> {};

TEST_P(GearScene, PitchPointsOfEveryMeshMoveTogetherOverAThousandRandomMotions) {
  const Loaded s = load(GetParam());
  ASSERT_GT(s.model.ngear, 0);
  double full = 0.0;
  const double slip = slipOverRandomMotions(s, 1000, 12345, &full);
  std::cout << "[ no-slip ] " << GetParam() << ": worst relative tangential slip " << slip
            << ", worst relative velocity at the pitch point " << full << " over 1000 motions\n";
  EXPECT_LT(slip, 1e-9);
  EXPECT_LT(full, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GearScene,
                         ::testing::Values("bendix_wrist.yaml", "three_axis_wrist.yaml", "planetary.yaml",
                                           "gearbox.yaml"));

TEST(GearScene, NoSlipHoldsInTheHr120WithBothModulesAtTheLowLevel) {
  const Loaded s = load("hr120.yaml", {{"base", Level::Low}, {"wrist", Level::Low}});
  ASSERT_GT(s.model.ngear, 0);
  double full = 0.0;
  const double slip = slipOverRandomMotions(s, 1000, 99, &full);
  std::cout << "[ no-slip ] hr120.yaml (base, wrist low): worst relative tangential slip " << slip
            << ", worst relative velocity at the pitch point " << full << " over 1000 motions\n";
  EXPECT_LT(slip, 1e-9);
  EXPECT_LT(full, 1e-9);
}

TEST(GearScene, NoSlipHoldsWithTheGearboxAtTheLowLevelInsideAHighLevelBench) {
  const Loaded s = load("gearbox.yaml", {{"gearbox_bench", Level::High}, {"reducer", Level::Low}});
  EXPECT_EQ(s.model.ngear, 2);
  EXPECT_LT(slipOverRandomMotions(s, 200, 7), 1e-9);
}

// ----------------------------------------------------------------------------------------
// Planetary train: Willis
// ----------------------------------------------------------------------------------------

TEST(Planetary, ObeysWillisFormulaForRandomSunAndRingRates) {
  // planetary.yaml: z_s = 24, z_r = 60, z_p = 18.
  const double z_s = 24, z_r = 60;
  const Loaded s = load("planetary.yaml");
  const Model& m = s.model;
  EXPECT_EQ(m.dof, 2);
  EXPECT_EQ(m.ngear, 6);
  EXPECT_EQ(m.rank, 4);  // three planets give the same sun–ring relation three times
  EXPECT_EQ(m.actuated, Actuated::Exact);
  const int sun = coordinate(m, "sun"), ring = coordinate(m, "ring"), carrier = coordinate(m, "output");
  Data data(m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    VecX q = m.q_init;
    q[sun] += 3 * u(rng);
    q[ring] += 3 * u(rng);
    ASSERT_TRUE(solveLoops(m, data, q).converged);
    loopVelocityMap(m, data, q);
    VecX qd = VecX::Zero(m.nq);
    qd[sun] = u(rng);
    qd[ring] = u(rng);
    completeVelocity(m, data, qd);
    // (ω_s − ω_c)/(ω_r − ω_c) = −z_r/z_s, written without the division:
    const double lhs = qd[sun] - qd[carrier], rhs = -(z_r / z_s) * (qd[ring] - qd[carrier]);
    worst = std::max(worst, std::abs(lhs - rhs) / std::max(std::abs(lhs), 1e-12));
    // And for the angles themselves (the train is linear): θ − θ_init obeys it too.
    const VecX dq = q - m.q_init;
    EXPECT_NEAR(dq[sun] - dq[carrier], -(z_r / z_s) * (dq[ring] - dq[carrier]), 1e-10);
  }
  std::cout << "[ Willis  ] worst relative error of (ω_s − ω_c) + (z_r/z_s)(ω_r − ω_c): " << worst << "\n";
  EXPECT_LT(worst, 1e-12);
}

TEST(Planetary, WithTheRingHeldTheCarrierTurnsAtTheSunsRateOverOnePlusZrOverZs) {
  const Loaded s = load("planetary.yaml");
  const Model& m = s.model;
  Data data(m);
  const MatX C = mainCoupling(m, data, m.q_init);  // the carrier's row: ω_c = C (ω_s, ω_r)
  ASSERT_EQ(C.rows(), 1);
  EXPECT_NEAR(C(0, 0), 1.0 / (1.0 + 60.0 / 24.0), 1e-14);
  EXPECT_NEAR(C(0, 1), (60.0 / 24.0) / (1.0 + 60.0 / 24.0), 1e-14);
}

TEST(Planetary, AboveTheLowLevelOnlyTheCarrierIsDrivenDirectly) {
  for (Level level : {Level::Kinematic, Level::High, Level::Intermediate}) {
    const Loaded s = load("planetary.yaml", {{"planetary", level}});
    EXPECT_EQ(s.model.ngear, 0);
    EXPECT_EQ(s.model.nq, 1);
    ASSERT_EQ(s.model.independent.size(), 1u);
    EXPECT_EQ(s.model.q_name[s.model.independent[0]], "output");
  }
}

TEST(Planetary, TooFewOrTooManyActuatorsAreReported) {
  std::ifstream in(scenePath("planetary.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string under = text.str(), redundant = text.str();
  // Ring passive: one motor for two degrees of freedom.
  const std::string ring_motor = "    child: ring\n    axis: [0, 0, 1]\n    actuation: motor\n";
  ASSERT_NE(under.find(ring_motor), std::string::npos);
  under.replace(under.find(ring_motor), ring_motor.size(), "    child: ring\n    axis: [0, 0, 1]\n    actuation: passive\n");
  EXPECT_EQ(loadText("planetary_under.yaml", under).model.actuated, Actuated::Under);
  // Carrier driven directly as well: three drives for two degrees of freedom.
  const std::string output = "    child: carrier\n    axis: [0, 0, 1]\n    actuation: transmission\n";
  ASSERT_NE(redundant.find(output), std::string::npos);
  redundant.replace(redundant.find(output), output.size(), "    child: carrier\n    axis: [0, 0, 1]\n    actuation: direct\n");
  EXPECT_EQ(loadText("planetary_redundant.yaml", redundant).model.actuated, Actuated::Redundant);
}

// ----------------------------------------------------------------------------------------
// Gearbox: the ratio is the product of the stage ratios
// ----------------------------------------------------------------------------------------

TEST(Gearbox, OutputOverInputIsTheProductOfTheStageRatios) {
  // modules/two_stage_reducer.yaml: stage 1 14 → 56 teeth, stage 2 15 → 60, both external.
  const double ratio = (-14.0 / 56.0) * (-15.0 / 60.0);
  const Loaded s = load("gearbox.yaml");
  const Model& m = s.model;
  EXPECT_EQ(m.ncut, 1);   // the arm's bearing and the reducer's output bearing close a joint loop
  EXPECT_EQ(m.ngear, 2);
  EXPECT_EQ(m.dof, 1);
  ASSERT_EQ(m.independent.size(), 1u);
  EXPECT_EQ(m.q_name[m.independent[0]], "reducer/input");
  Data data(m);
  const MatX C = mainCoupling(m, data, m.q_init);
  ASSERT_EQ(C.rows(), 1);
  EXPECT_NEAR(C(0, 0), ratio, 1e-14);
  // Position level, warm-started along ten input turns: load = input / 16 all the way.
  const int in = coordinate(m, "reducer/input"), load_q = coordinate(m, "load");
  VecX q = m.q_init;
  for (int step = 1; step <= 200; ++step) {
    q[in] = m.q_init[in] + 20 * M_PI * step / 200.0;
    ASSERT_TRUE(solveLoops(m, data, q).converged);
    EXPECT_NEAR(q[load_q] - m.q_init[load_q], ratio * (q[in] - m.q_init[in]), 1e-11);
  }
}

/// Solves the loops with the independent coordinates at qu, warm-started from q.
VecX closedAt(const Model& m, Data& data, VecX q, const VecX& qu) {
  for (size_t c = 0; c < m.independent.size(); ++c) q[m.independent[c]] = qu[c];
  EXPECT_TRUE(solveLoops(m, data, q, 1e-14, 100).converged);
  return q;
}

TEST(GearKinematics, GammaAndGammaBiasOverGearAndJointLoopsMatchFiniteDifferences) {
  // q_u(t) = q_u0 + ω t + ½ α t²: central differences of closed configurations give q̇ and q̈.
  for (const char* name : {"gearbox.yaml", "three_axis_wrist.yaml", "bendix_wrist.yaml"}) {
    const Model m = load(name).model;
    EXPECT_EQ(m.nc, 6 * m.ncut + m.ngear) << name;
    Data data(m);
    const int nu = static_cast<int>(m.independent.size());
    VecX qu0(nu), w(nu), alpha(nu);
    for (int c = 0; c < nu; ++c) {
      qu0[c] = m.q_init[m.independent[c]] + 0.3 * (c + 1);
      w[c] = 0.8 - 0.5 * c;
      alpha[c] = -1.2 + 0.7 * c;
    }
    const VecX q0 = closedAt(m, data, m.q_init, qu0);
    const double h = 1e-4;
    const VecX qp = closedAt(m, data, q0, qu0 + h * w + 0.5 * h * h * alpha);
    const VecX qm = closedAt(m, data, q0, qu0 - h * w + 0.5 * h * h * alpha);
    const VecX qd_fd = (qp - qm) / (2 * h), qdd_fd = (qp - 2 * q0 + qm) / (h * h);
    loopVelocityMap(m, data, q0);
    VecX qd = VecX::Zero(m.nq);
    for (int c = 0; c < nu; ++c) qd[m.independent[c]] = w[c];
    completeVelocity(m, data, qd);
    loopAccelerationBias(m, data, q0, qd);
    const VecX qdd_v = data.gamma * alpha + data.gamma_bias;
    for (size_t r = 0; r < m.dependent.size(); ++r) {
      const int i = m.dependent[r];
      EXPECT_NEAR(qd[i], qd_fd[i], 1e-7) << name << " " << m.q_name[i];
      EXPECT_NEAR(qdd_v[r], qdd_fd[i], 2e-4 * std::max(1.0, std::abs(qdd_fd[i]))) << name << " " << m.q_name[i];
    }
  }
}

TEST(Gearbox, TheReducerAtTheLowLevelInsideAHighLevelBenchStillDrivesTheArm) {
  const Loaded s = load("gearbox.yaml", {{"gearbox_bench", Level::High}, {"reducer", Level::Low}});
  const Model& m = s.model;
  ASSERT_EQ(m.independent.size(), 1u);
  EXPECT_EQ(m.q_name[m.independent[0]], "reducer/input");
  Data data(m);
  EXPECT_NEAR(mainCoupling(m, data, m.q_init)(0, 0), 1.0 / 16.0, 1e-14);
  // The bench at high with the reducer high too: no reducer, the arm driven directly.
  const Loaded h = load("gearbox.yaml", {{"gearbox_bench", Level::High}});
  EXPECT_EQ(h.model.ngear, 0);
  EXPECT_EQ(h.model.nq, 1);
  EXPECT_EQ(h.model.q_name[h.model.independent[0]], "load");
}

TEST(Gearbox, TheReducersTransmissionElementsTakeTheHostOfItsModuleEntry) {
  const Loaded s = load("gearbox.yaml");
  const int bench = s.graph.findLink("bench");
  for (const char* name : {"reducer/housing", "reducer/input_shaft", "reducer/middle_shaft", "reducer/output_shaft"}) {
    const int l = s.graph.findLink(name);
    ASSERT_GE(l, 0) << name;
    EXPECT_EQ(s.graph.links[l].host, bench) << name;
  }
}

// ----------------------------------------------------------------------------------------
// Wrists: the couplings derived by hand in the scene files
// ----------------------------------------------------------------------------------------

/// The coupling of the main joints to the inputs at random configurations, checked against M.
void expectCoupling(const Loaded& s, const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                    const MatX& M) {
  const Model& m = s.model;
  Data data(m);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int n = 0; n < 20; ++n) {
    VecX q = m.q_init;
    for (int i : m.independent) q[i] += angle(rng);
    ASSERT_TRUE(solveLoops(m, data, q).converged);
    std::vector<int> main;
    const MatX C = mainCoupling(m, data, q, &main);
    ASSERT_EQ(C.rows(), static_cast<int>(rows.size()));
    ASSERT_EQ(C.cols(), static_cast<int>(cols.size()));
    for (size_t r = 0; r < rows.size(); ++r) {
      EXPECT_EQ(m.q_name[main[r]], rows[r]);
      for (size_t c = 0; c < cols.size(); ++c) {
        EXPECT_EQ(m.q_name[m.independent[c]], cols[c]);
        EXPECT_NEAR(C(r, c), M(r, c), 1e-12) << rows[r] << " / " << cols[c];
      }
    }
    // Positions too: the train is linear, so q_main − q_main,init = M (q_u − q_u,init).
    for (size_t r = 0; r < rows.size(); ++r) {
      double expected = 0.0;
      for (size_t c = 0; c < cols.size(); ++c)
        expected += M(r, c) * (q[m.independent[c]] - m.q_init[m.independent[c]]);
      EXPECT_NEAR(q[main[r]] - m.q_init[main[r]], expected, 1e-10) << rows[r];
    }
  }
}

TEST(BendixWrist, ExtractedCouplingEqualsTheMatrixDerivedByHandInItsFile) {
  // scenes/bendix_wrist.yaml, "The coupling matrix from the inputs to the wrist joints".
  MatX M(3, 3);
  M << 1.0, 0.0, 0.0,  //
      1.5, -1.5, 0.0,  //
      1.0, -2.0, 1.0;
  const Loaded s = load("bendix_wrist.yaml");
  EXPECT_EQ(s.model.ngear, 3);
  EXPECT_EQ(s.model.actuated, Actuated::Exact);
  expectCoupling(s, {"J1", "J2", "J3"}, {"J1", "S2", "S3"}, M);
}

TEST(BendixWrist, CarriersAreTheHousingsWhereTheAxesMeet) {
  const Loaded s = load("bendix_wrist.yaml");
  std::map<std::string, std::string> carrier;
  for (const GearLoop& gl : s.model.gear_loops) carrier[gl.name] = s.model.link_name[gl.carrier];
  EXPECT_EQ(carrier["g2"], "L1");
  EXPECT_EQ(carrier["g3"], "L1");
  EXPECT_EQ(carrier["g4"], "L2");
}

TEST(ThreeAxisWrist, ExtractedCouplingEqualsTheMatrixDerivedByHandInItsFile) {
  // scenes/three_axis_wrist.yaml, the matrix under "Hand derivation".
  MatX M(3, 3);
  M << 0.2, 0.0, 0.0,     //
      -0.15, -0.25, 0.0,  //
      0.525, 0.375, 0.6;
  expectCoupling(load("three_axis_wrist.yaml"), {"J1", "J2", "J3"}, {"motor_a", "motor_b", "motor_c"}, M);
}

TEST(ThreeAxisWrist, DrivingOneMotorMovesMoreThanOneWristJointAtTheLowLevelOnly) {
  // Low level: motor a alone turns J1, and the bevel trains crossing J1 turn J2 and J3 too.
  const Loaded low = load("three_axis_wrist.yaml");
  const Model& m = low.model;
  Data data(m);
  VecX q = m.q_init;
  q[coordinate(m, "motor_a")] += 0.5;
  ASSERT_TRUE(solveLoops(m, data, q).converged);
  int moved = 0;
  for (const char* j : {"J1", "J2", "J3"}) moved += std::abs(q[coordinate(m, j)] - m.q_init[coordinate(m, j)]) > 1e-6;
  EXPECT_EQ(moved, 3);
  // Kinematic, high and intermediate level: the main joints are driven directly, one at a time.
  for (Level level : {Level::Kinematic, Level::High, Level::Intermediate}) {
    const Loaded s = load("three_axis_wrist.yaml", {{"three_axis_wrist", level}});
    EXPECT_EQ(s.model.nq, 3);
    EXPECT_EQ(s.model.ngear, 0);
    EXPECT_EQ(s.model.independent.size(), 3u);
  }
  // The mid representation lumps the gears into the main links.
  const Loaded high = load("three_axis_wrist.yaml", {{"three_axis_wrist", Level::High}});
  const Loaded mid = load("three_axis_wrist.yaml", {{"three_axis_wrist", Level::Intermediate}});
  const int l1 = mid.model.findFrame("L1");
  ASSERT_GE(l1, 0);
  EXPECT_GT(mid.model.link_mass[mid.model.frame_link[l1]], high.model.link_mass[high.model.frame_link[l1]]);
}

// ----------------------------------------------------------------------------------------
// Racks and belts
// ----------------------------------------------------------------------------------------

const char* kRack = R"(
module: rack
ground: frame
level: low
links:
  - {name: frame, ports: [{name: slide, xyz: [0, 0.02, 0]}]}
  - {name: pinion, role: transmission, host: frame, gear: {teeth: 20, module: 0.002}}
  - {name: rack, role: transmission, host: frame, gear: {rack: true, module: 0.002}}
joints:
  - {name: pinion, type: revolute, role: transmission, host: frame, parent: frame, child: pinion, actuation: motor}
  - {name: rack, type: prismatic, role: transmission, host: frame, parent: frame.slide, child: rack, axis: [1, 0, 0]}
meshes:
  - {name: m, type: rack, a: pinion, b: rack}
)";

TEST(RackAndPinion, TheRackTravelsThePitchRadiusPerRadianTheWayThePitchPointMoves) {
  const Loaded s = loadText("rack.yaml", kRack);
  const Model& m = s.model;
  ASSERT_EQ(m.ngear, 1);
  Data data(m);
  VecX q = m.q_init;
  q[coordinate(m, "pinion")] = 0.7;
  ASSERT_TRUE(solveLoops(m, data, q).converged);
  // The pitch point is above the pinion (y = r); turning about +z moves it along −x.
  EXPECT_NEAR(q[coordinate(m, "rack")], -0.02 * 0.7, 1e-15);
  EXPECT_LT(slipOverRandomMotions(s, 200, 5), 1e-9);
}

const char* kBelt = R"(
module: belt
ground: frame
level: low
links:
  - {name: frame}
  - {name: arm, mass: 1, inertia: [0.001, 0.01, 0.01, 0, 0, 0], ports: [{name: end, xyz: [0.25, 0, 0]}]}
  - {name: drive, role: transmission, host: frame, gear: {pitch_radius: 0.03}}
  - {name: driven, role: transmission, host: arm, gear: {pitch_radius: 0.06}}
joints:
  - {name: shoulder, type: revolute, parent: frame, child: arm, actuation: direct}
  - {name: drive, type: revolute, role: transmission, host: frame, parent: frame, child: drive, actuation: motor}
  - {name: elbow, type: revolute, role: transmission, host: arm, parent: arm.end, child: driven}
meshes:
  - {name: belt, type: BELT_TYPE, a: drive, b: driven, CROSSED center_distance: 0.25}
)";

std::string beltScene(const char* type, bool crossed) {
  std::string s = kBelt;
  s.replace(s.find("BELT_TYPE"), 9, type);
  s.replace(s.find("CROSSED "), 8, crossed ? "crossed: true, " : "");
  return s;
}

TEST(Belt, PulleysOnASwingingArmTurnRelativeToItInTheRatioOfTheirRadii) {
  for (bool crossed : {false, true}) {
    const Loaded s = loadText("belt.yaml", beltScene("belt", crossed));
    const Model& m = s.model;
    ASSERT_EQ(m.ngear, 1);
    EXPECT_EQ(m.link_name[m.gear_loops[0].carrier], "arm");
    Data data(m);
    VecX q = m.q_init;
    const double drive = 0.9, shoulder = 0.4;
    q[coordinate(m, "drive")] = drive;
    q[coordinate(m, "shoulder")] = shoulder;
    ASSERT_TRUE(solveLoops(m, data, q).converged);
    // Relative to the arm the belt runs at one speed: r_a θ_a/arm = ±r_b θ_b/arm.
    EXPECT_NEAR(q[coordinate(m, "elbow")], (crossed ? -1 : 1) * (0.03 / 0.06) * (drive - shoulder), 1e-14);
    EXPECT_LT(slipOverRandomMotions(s, 200, 9), 1e-9) << (crossed ? "crossed" : "open");
  }
  EXPECT_NO_THROW(loadText("chain.yaml", beltScene("chain", false)));
}

TEST(Belt, AStatedCentreDistanceThatDisagreesWithTheGeometryIsAnError) {
  std::string text = beltScene("belt", false);
  text.replace(text.find("center_distance: 0.25"), 21, "center_distance: 0.26");
  const std::string e = compileError("belt_bad.yaml", text);
  EXPECT_NE(e.find("centre distance of 0.26 m"), std::string::npos) << e;
  EXPECT_NE(e.find("0.25 m apart"), std::string::npos) << e;
}

// ----------------------------------------------------------------------------------------
// Models the extraction must reject
// ----------------------------------------------------------------------------------------

/// Two spur gears (20 and 40 teeth, module 2 mm: r 0.02 and 0.04, 0.06 apart) on a frame.
std::string spurPair(const std::string& b_link, const std::string& b_joint, const std::string& extra_links = "",
                     const std::string& extra_joints = "") {
  return "module: pair\nground: frame\nlevel: low\nlinks:\n"
         "  - {name: frame, ports: [{name: a, xyz: [0, 0, 0]}, {name: b, xyz: [0.06, 0, 0]}]}\n"
         "  - {name: A, role: transmission, host: frame, gear: {teeth: 20, module: 0.002}}\n" +
         b_link + extra_links +
         "joints:\n"
         "  - {name: jA, type: revolute, role: transmission, host: frame, parent: frame.a, child: A, actuation: motor}\n" +
         b_joint + extra_joints + "meshes:\n  - {name: m1, type: spur, a: A, b: B}\n";
}

TEST(GearErrors, AJointNotCollinearWithItsGearsAxisBreaksAssumptionOneNamingGearCarrierAndJoint) {
  // B's gear turns about +z, but its bearing jB is tilted: Assumption 1 fails at jB.
  const std::string e = compileError(
      "tilted.yaml",
      spurPair("  - {name: B, role: transmission, host: frame, gear: {teeth: 40, module: 0.002, axis: [0, 0, 1]}}\n",
               "  - {name: jB, type: revolute, role: transmission, host: frame, parent: frame.b, child: B, "
               "axis: [0, 0.2, 1]}\n"));
  EXPECT_NE(e.find("mesh 'm1'"), std::string::npos) << e;
  EXPECT_NE(e.find("joint 'jB'"), std::string::npos) << e;
  EXPECT_NE(e.find("carrier 'frame'"), std::string::npos) << e;
  EXPECT_NE(e.find("gear 'B'"), std::string::npos) << e;
  EXPECT_NE(e.find("Assumption 1"), std::string::npos) << e;
  EXPECT_NE(e.find(".yaml:"), std::string::npos) << e;  // file:line:col of the mesh
}

TEST(GearErrors, GearsWithNoCommonCarrierAreAnErrorNamingTheJointsBetweenThem) {
  // B rides on a two-joint arm whose joints turn about x and y: no link holds both axes.
  const std::string e = compileError(
      "nocarrier.yaml",
      spurPair("  - {name: B, role: transmission, host: L2, gear: {teeth: 40, module: 0.002}}\n",
               "  - {name: jB, type: revolute, role: transmission, host: L2, parent: L2, child: B}\n",
               "  - {name: L1, mass: 1, inertia: [0.01, 0.01, 0.01, 0, 0, 0]}\n"
               "  - {name: L2, mass: 1, inertia: [0.01, 0.01, 0.01, 0, 0, 0]}\n",
               "  - {name: j1, type: revolute, parent: frame.b, child: L1, axis: [1, 0, 0]}\n"
               "  - {name: j2, type: revolute, parent: L1, child: L2, axis: [0, 1, 0]}\n"));
  EXPECT_NE(e.find("mesh 'm1'"), std::string::npos) << e;
  EXPECT_NE(e.find("share no carrier"), std::string::npos) << e;
  EXPECT_NE(e.find("'A' and 'B'"), std::string::npos) << e;
  EXPECT_NE(e.find("'j1', 'j2'"), std::string::npos) << e;
}

TEST(GearErrors, AxesNeitherParallelNorIntersectingAreAnError) {
  // B turns about x through (0, 0.05, 0.03): skew to A's axis (z through the origin), 0.05 m apart.
  std::string text =
      "module: skew\nground: frame\nlevel: low\nlinks:\n"
      "  - {name: frame, ports: [{name: b, xyz: [0, 0.05, 0.03]}]}\n"
      "  - {name: A, role: transmission, host: frame, gear: {teeth: 20, module: 0.002, center: [0, 0, 0.05]}}\n"
      "  - {name: B, role: transmission, host: frame, gear: {teeth: 20, module: 0.002, center: [0.05, 0, 0]}}\n"
      "joints:\n"
      "  - {name: jA, type: revolute, role: transmission, host: frame, parent: frame, child: A, actuation: motor}\n"
      "  - {name: jB, type: revolute, role: transmission, host: frame, parent: frame.b, child: B, axis: [1, 0, 0]}\n"
      "meshes:\n  - {name: m1, type: bevel, a: A, b: B}\n";
  const std::string e = compileError("skew.yaml", text);
  EXPECT_NE(e.find("mesh 'm1'"), std::string::npos) << e;
  EXPECT_NE(e.find("neither parallel nor intersecting"), std::string::npos) << e;
  EXPECT_NE(e.find("carrier 'frame'"), std::string::npos) << e;
  EXPECT_NE(e.find("0.05 m apart"), std::string::npos) << e;
}

TEST(GearErrors, GeometryThatDoesNotMeshIsAnError) {
  // Spur centres 0.061 m apart for r 0.02 + 0.04.
  std::string text = spurPair("  - {name: B, role: transmission, host: frame, gear: {teeth: 40, module: 0.002}}\n",
                              "  - {name: jB, type: revolute, role: transmission, host: frame, parent: frame.b, child: B}\n");
  text.replace(text.find("[0.06, 0, 0]"), 12, "[0.061, 0, 0]");
  EXPECT_NE(compileError("far.yaml", text).find("need their axes 0.06 m apart, but they are 0.061 m apart"),
            std::string::npos);
  // A spur mesh between intersecting axes asks for bevel gears.
  std::string bevelish = spurPair("  - {name: B, role: transmission, host: frame, gear: {teeth: 40, module: 0.002}}\n",
                                  "  - {name: jB, type: revolute, role: transmission, host: frame, parent: frame, "
                                  "child: B, axis: [1, 0, 0]}\n");
  EXPECT_NE(compileError("intersect.yaml", bevelish).find("write bevel"), std::string::npos);
  // Gears of different modules.
  std::string modules = spurPair("  - {name: B, role: transmission, host: frame, gear: {teeth: 20, module: 0.004}}\n",
                                 "  - {name: jB, type: revolute, role: transmission, host: frame, parent: frame.b, child: B}\n");
  EXPECT_NE(compileError("modules.yaml", modules).find("share one module"), std::string::npos);
}

TEST(GearErrors, AMeshNamingALinkThatIsNoGearIsAnErrorAtLoad) {
  std::string text = spurPair("  - {name: B, role: transmission, host: frame}\n",
                              "  - {name: jB, type: revolute, role: transmission, host: frame, parent: frame.b, child: B}\n");
  const std::string e = compileError("nogear.yaml", text);
  EXPECT_NE(e.find("gear b 'B' is not a gear body"), std::string::npos) << e;
}

TEST(GearErrors, UnknownGearKeysAreErrorsWithASuggestionAndAPosition) {
  std::string text = spurPair("  - {name: B, role: transmission, host: frame, gear: {teeth: 40, modul: 0.002}}\n",
                              "  - {name: jB, type: revolute, role: transmission, host: frame, parent: frame.b, child: B}\n");
  const std::string e = compileError("typo.yaml", text);
  EXPECT_NE(e.find("unknown key 'modul'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'module'"), std::string::npos) << e;
  EXPECT_NE(e.find("typo.yaml:7:"), std::string::npos) << e;
  std::string type = spurPair("  - {name: B, role: transmission, host: frame, gear: {teeth: 40, module: 0.002}}\n",
                              "  - {name: jB, type: revolute, role: transmission, host: frame, parent: frame.b, child: B}\n");
  type.replace(type.find("type: spur"), 10, "type: spor");
  EXPECT_NE(compileError("spor.yaml", type).find("did you mean 'spur'"), std::string::npos);
}

// ----------------------------------------------------------------------------------------
// Scene files: gears, meshes, motors and module hosts survive load → save → load
// ----------------------------------------------------------------------------------------

TEST(GearScenes, LoadSaveLoadKeepsGearsMeshesMotorsAndModuleHosts) {
  for (const char* name : {"bendix_wrist.yaml", "three_axis_wrist.yaml", "planetary.yaml", "gearbox.yaml"}) {
    const Scene first = loadScene(scenePath(name));
    const fs::path dir = fs::temp_directory_path() / ("rstation_gears_save_" + std::to_string(::getpid()));
    fs::create_directories(dir / "modules");
    const std::string out = (dir / name).string();
    saveScene(first, out);
    const FlatGraph a = flatten(first), b = flatten(loadScene(out));
    ASSERT_EQ(a.links.size(), b.links.size()) << name;
    for (size_t l = 0; l < a.links.size(); ++l) {
      const FlatLink &x = a.links[l], &y = b.links[l];
      EXPECT_EQ(x.host, y.host) << x.name;
      ASSERT_EQ(x.gear.has_value(), y.gear.has_value()) << x.name;
      if (x.gear) {
        EXPECT_EQ(x.gear->teeth, y.gear->teeth);
        EXPECT_EQ(x.gear->module, y.gear->module);
        EXPECT_EQ(x.gear->pitch_radius, y.gear->pitch_radius);
        EXPECT_EQ(x.gear->rack, y.gear->rack);
        EXPECT_EQ(x.gear->axis.has_value(), y.gear->axis.has_value());
        EXPECT_EQ(x.gear_axis, y.gear_axis) << x.name;
        EXPECT_EQ(x.gear_center, y.gear_center) << x.name;
      }
      ASSERT_EQ(x.motor.has_value(), y.motor.has_value()) << x.name;
      if (x.motor) {
        EXPECT_EQ(x.motor->rotor_inertia, y.motor->rotor_inertia);
      }
    }
    ASSERT_EQ(a.meshes.size(), b.meshes.size()) << name;
    for (size_t k = 0; k < a.meshes.size(); ++k) {
      EXPECT_EQ(a.meshes[k].name, b.meshes[k].name);
      EXPECT_EQ(a.meshes[k].type, b.meshes[k].type);
      EXPECT_EQ(a.meshes[k].a, b.meshes[k].a);
      EXPECT_EQ(a.meshes[k].b, b.meshes[k].b);
      EXPECT_EQ(a.meshes[k].crossed, b.meshes[k].crossed);
      EXPECT_EQ(a.meshes[k].center_distance, b.meshes[k].center_distance);
    }
    // And the compiled gear loops are the same.
    const Model ma = compile(a), mb = compile(b);
    ASSERT_EQ(ma.ngear, mb.ngear);
    for (int g = 0; g < ma.ngear; ++g) {
      EXPECT_EQ(ma.gear_loops[g].q, mb.gear_loops[g].q);
      EXPECT_EQ(ma.gear_loops[g].k, mb.gear_loops[g].k);
    }
  }
  // A crossed belt with a stated centre distance.
  const Scene s = loadScene(writeScene("belt_rt.yaml", beltScene("belt", true)));
  const std::string copy = writeScene("belt_rt_copy.yaml", "");
  saveScene(s, copy);
  const FlatGraph b = flatten(loadScene(copy));
  ASSERT_EQ(b.meshes.size(), 1u);
  EXPECT_TRUE(b.meshes[0].crossed);
  EXPECT_EQ(b.meshes[0].center_distance, 0.25);
}

TEST(GearScenes, AModuleEntryHostNamingNoLinkIsAnErrorWithASuggestion) {
  const Scene s = loadScene(scenePath("gearbox.yaml"));
  Scene bad = s;
  bad.top.modules[0].host = "benhc";
  try {
    flatten(bad);
    ADD_FAILURE() << "expected an error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("default host 'benhc'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'bench'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rs
