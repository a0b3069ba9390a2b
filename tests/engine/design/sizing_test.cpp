// Actuator sizing (engine/design/sizing.hpp) against independent references: the closed form of a
// geared axis, the RMS-optimal ratio of a pure inertia, Harmonic Drive's worked selection example,
// and the weight of a link at rest carried by its bearing.
#include "engine/design/sizing.hpp"

#include "engine/design/elastic_drives.hpp"
#include "engine/solve/modes.hpp"

#include "engine/model/scene_io.hpp"
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace rs {
namespace {

constexpr double kRpm = 2.0 * std::numbers::pi / 60.0;  // rad/s per r/min

// One link turning about the vertical z axis: its inertia about the axis is J_l = I_zz + m (x² + y²).
const char* kTurntable = R"(
module: turntable
ground: base
links:
  - {name: base}
  - {name: table, mass: 4.0, com: [0.1, 0.05, 0.2], inertia: [0.3, 0.4, 0.5, 0, 0, 0]}
joints:
  - {name: spin, type: revolute, parent: base, child: table, axis: [0, 0, 1]}
)";
constexpr double kTurntableJ = 0.5 + 4.0 * (0.1 * 0.1 + 0.05 * 0.05);  // I_zz + m r² [kg·m²]

/// A motor and a reducer as a catalogue, built in code.
Catalog oneDrive(double J_m, double N, double eta, double eta_back, double J_r, double T_nl) {
  Catalog c;
  ServoMotor m;
  m.id = "test motor";
  m.rated_torque = 10.0;
  m.peak_torque = 30.0;
  m.rated_speed = 3000 * kRpm;
  m.max_speed = 6000 * kRpm;
  m.rotor_inertia = J_m;
  m.mass = 5.0;
  c.motors.push_back(m);
  Reducer r;
  r.id = "test reducer";
  r.ratio = N;
  r.rated_torque = 200.0;
  r.peak_torque = 400.0;
  r.momentary_torque = 800.0;
  r.rated_input_speed = 2000 * kRpm;
  r.max_input_speed = 6000 * kRpm;
  r.efficiency = eta;
  r.reverse_efficiency = eta_back;
  r.no_load_torque = T_nl;
  r.input_inertia = J_r;
  r.rated_life = 7000.0;
  r.mass = 2.0;
  c.reducers.push_back(r);
  return c;
}

/// A motion through random positions (a spline: speeds and accelerations of both signs).
Motion randomMotion(const std::string& joint, double duration, int knots, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<double> t, q;
  for (int k = 0; k < knots; ++k) {
    t.push_back(duration * k / (knots - 1));
    q.push_back(u(rng));
  }
  return Motion::fromSamples({joint}, t, {q});
}

TEST(SingleAxis, MotorTorqueMatchesTheClosedFormOfAGearedInertiaWithFrictionAndEfficiencyAt1000States) {
  test::TempDir dir("rstation_sizing_");
  const Scene scene = loadScene(dir.write("turntable.yaml", kTurntable));
  Model model = compile(flatten(scene));
  // Joint-side bearing friction (viscous + smoothed Coulomb), part of the load the reducer carries.
  const double c_j = 0.8, F_j = 1.5, w_j = 0.05;
  model.q_friction.assign(model.nq, Friction{});
  model.q_friction[0] = Friction{c_j, F_j, w_j};
  const double J_m = 2.5e-4, N = 81.0, eta = 0.8, eta_back = 0.6, J_r = 1.2e-4, T_nl = 0.12;
  const Catalog catalog = oneDrive(J_m, N, eta, eta_back, J_r, T_nl);
  std::vector<SizingAxis> axes = sizingAxes(scene);
  ASSERT_EQ(axes.size(), 1u);
  axes[0].motor = "test motor";
  axes[0].reducer = "test reducer";
  const double b_m = 2e-4, T_c = 0.05, w_m = 0.3;  // motor side
  axes[0].motor_friction = Friction{b_m, T_c, w_m};
  SizingTask task{"random", randomMotion("spin", 0.999, 12, 7), &model, nullptr, 1, 0.0};
  SizingOptions o;
  o.sample_step = 0.001;  // 1,000 states
  const SizingResult r = sizeActuators({task}, axes, catalog, o);
  ASSERT_EQ(r.axes.size(), 1u);
  ASSERT_EQ(r.axes[0].traces.size(), 1u);
  const AxisTrace& tr = r.axes[0].traces[0];
  ASSERT_EQ(tr.t.size(), 1000u);
  int back_driven = 0;
  for (size_t k = 0; k < tr.t.size(); ++k) {
    const double qd = tr.qd[k], qdd = tr.qdd[k];
    // The load: J_l q̈ plus the joint's friction (gravity along the axis does no work).
    const double T_l = kTurntableJ * qdd + c_j * qd + F_j * std::tanh(qd / w_j);
    ASSERT_NEAR(tr.load_torque[k], T_l, 1e-12 * (1.0 + std::abs(T_l))) << "k = " << k;
    // T_m = T_l/(N η) driving, T_l η'/N back-driven; + (J_m + J_r) N q̈ + T_nl sgn(q̇) + b ω + T_c sgn(ω).
    const double omega = N * qd;
    const bool driving = T_l * qd >= 0.0;
    back_driven += driving ? 0 : 1;
    const double T_m = (driving ? T_l / (N * eta) : T_l * eta_back / N) + (J_m + J_r) * N * qdd +
                       T_nl * std::tanh(omega / w_m) + b_m * omega + T_c * std::tanh(omega / w_m);
    EXPECT_NEAR(tr.motor_torque[k], T_m, 1e-12 * (1.0 + std::abs(T_m))) << "k = " << k;
    EXPECT_NEAR(tr.motor_speed[k], omega, 1e-12 * (1.0 + std::abs(omega)));
  }
  EXPECT_GT(back_driven, 100) << "the motion should back-drive the axis often";
}

TEST(RatioSweep, ThePureInertialLoadsRmsOptimalRatioIsRootOfLoadOverRotorInertiaToTheSweepsResolution) {
  test::TempDir dir("rstation_sizing_");
  const Scene scene = loadScene(dir.write("turntable.yaml", kTurntable));
  const Model model = compile(flatten(scene));
  const double J_m = 3.0e-4;
  // A lossless reducer without inertia: T_m = J_l q̈/N + J_m N q̈, whose RMS is least at N* = √(J_l/J_m).
  const Catalog catalog = oneDrive(J_m, 50.0, 1.0, 1.0, 0.0, 0.0);
  std::vector<SizingAxis> axes = sizingAxes(scene);
  axes[0].motor_friction = Friction{};
  VecX start(1), a(1), b(1);
  start << 0.0;
  a << 2.0;
  b << -1.0;
  SizingTask task{"moves", Motion::fromSegments({"spin"}, start, {{a, 0.6}, {b, 0.9}, {start, 0.5}}), &model, nullptr, 3, 0.4};
  SizingOptions o;
  o.sweep_points = 50;
  const SizingResult r = sizeActuators({task}, axes, catalog, o);
  const RatioSweep& s = r.axes[0].sweep;
  const double closed_form = std::sqrt(kTurntableJ / J_m);
  ASSERT_EQ(s.ratio.size(), 50u);
  const double step = std::log(s.ratio[1] / s.ratio[0]);  // geometric: one log step between points
  EXPECT_LE(std::abs(std::log(s.best_ratio / closed_form)), 0.5 * step + 1e-12)
      << "best " << s.best_ratio << ", closed form " << closed_form;
  EXPECT_NEAR(s.optimal_ratio, closed_form, 1e-9 * closed_form);
  EXPECT_NEAR(s.load_inertia, kTurntableJ, 1e-12);
  EXPECT_NEAR(s.inertia_matching_ratio, closed_form, 1e-9 * closed_form);
  EXPECT_GT(s.ratio.front(), 0.0);
  EXPECT_LT(s.ratio.front(), closed_form);
  EXPECT_GT(s.ratio.back(), closed_form);
}

// Harmonic Drive LLC, "Cup Type Component Sets & Housed Units, CSF & CSG Series" catalogue:
// "Selection Example" (p. 15) with the CSF-40-120-2A-GR it selects, rated as in the "Rating
// Table" (p. 10): rated torque at 2000 r/min input 294 N·m, repeated peak 617 N·m, momentary
// peak 1180 N·m, rated life L10 = 7,000 h (CSF). Its load cycle: T1 = 400 N·m for t1 = 0.3 s at
// n1 = 7 r/min (start), T2 = 320 N·m for 3 s at 14 r/min, T3 = 200 N·m for 0.4 s at 7 r/min (stop),
// T4 = 0 for 0.2 s at rest; ratio 120 (R ≤ n_i,max/n_o,max = 1800/14). Its results: T_av = 319 N·m,
// n_o,av = 12 r/min, n_i,av = 12 · 120 = 1440 r/min, n_i,max = 14 · 120 = 1680 r/min, and
// L10 = 7000 · (294/319)³ · (2000/1440) = 7610 h ≥ 7000 h (the catalogue rounds T_av and n_o,av
// before the life formula).
TEST(HarmonicDriveSelectionExample, TheCubeMeanTorqueSpeedsAndLifeOfTheCatalogueExampleAreReproduced) {
  Reducer csf;
  csf.id = "Harmonic Drive CSF-40-120-2A-GR";
  csf.ratio = 120;
  csf.rated_torque = 294;
  csf.peak_torque = 617;
  csf.momentary_torque = 1180;
  csf.rated_input_speed = 2000 * kRpm;
  csf.rated_life = 7000;
  const std::vector<LoadInterval> cycle = {
      {400, 0.3, 7 * kRpm}, {320, 3.0, 14 * kRpm}, {200, 0.4, 7 * kRpm}, {0, 0.2, 0.0}};
  const ReducerLife L = reducerLife(csf, cycle);
  EXPECT_NEAR(L.average_torque, 319.0, 1.0);                       // printed to the N·m, truncated
  EXPECT_NEAR(L.average_output_speed / kRpm, 12.0, 0.05);          // 46.9/3.9 = 12.03 r/min
  EXPECT_NEAR(L.max_input_speed / kRpm, 1680.0, 1e-9);
  EXPECT_NEAR(L.peak_torque, 400.0, 1e-12);
  EXPECT_LE(L.peak_torque, csf.peak_torque);                       // T1 = 400 ≤ 617: the size holds
  EXPECT_NEAR(L.life_hours, 7610.0, 0.01 * 7610.0);                // unrounded: 7,542 h
  EXPECT_GE(L.life_hours, 7000.0);                                 // the required life is met, as there
  // The catalogue's own rounded intermediates in the life formula give its printed figure.
  const ReducerLife rounded = reducerLife(csf, {{319.0, 1.0, 1440.0 / 120.0 * kRpm}});
  EXPECT_NEAR(rounded.average_input_speed / kRpm, 1440.0, 1e-9);
  EXPECT_NEAR(rounded.life_hours, 7610.0, 1.0);
}

// A link on a horizontal joint (axis y), held at rest at 30°: its centre of mass off the joint
// in x, y and z, so that the weight loads the bearing radially, tilts it, and torques the axis.
const char* kArm = R"(
module: arm
ground: base
links:
  - {name: base, ports: [{name: pivot, xyz: [0.1, 0.2, 0.7]}]}
  - {name: arm, mass: 6.5, com: [0.35, 0.12, -0.04], inertia: [0.02, 0.3, 0.3, 0, 0, 0]}
joints:
  - {name: shoulder, type: revolute, parent: base.pivot, child: arm, axis: [0, 1, 0]}
)";

TEST(BearingLoads, ALinkAtRestLoadsItsBearingWithItsWeightsForceAndMoment) {
  test::TempDir dir("rstation_sizing_");
  const Scene scene = loadScene(dir.write("arm.yaml", kArm));
  const Model model = compile(flatten(scene));
  std::vector<SizingAxis> axes = sizingAxes(scene);
  ASSERT_EQ(axes.size(), 1u);
  Catalog catalog = oneDrive(1e-4, 100, 1, 1, 0, 0);
  Bearing b;
  b.id = "test bearing";
  b.dynamic_load = 30000;
  b.static_load = 40000;
  b.pitch_diameter = 0.08;
  catalog.bearings.push_back(b);
  axes[0].bearing = "test bearing";
  const double q0 = 30.0 * std::numbers::pi / 180.0;
  VecX start(1);
  start << q0;
  SizingTask task{"hold", Motion::fromSegments({"shoulder"}, start, {{start, 1.0}}), &model, nullptr, 1, 0.0};
  const SizingResult r = sizeActuators({task}, axes, catalog);
  const BearingResult& br = r.axes[0].bearing;
  ASSERT_EQ(br.loads.size(), 1u);
  ASSERT_FALSE(br.loads[0].empty());
  // Reference: the port frame is the child's, turned by q0 about y. The joint holds the link
  // against gravity: f = m g ẑ (world), m = r × f about the port, r the centre of mass from the port.
  const double m = 6.5, g = 9.81;
  const Vec3 com(0.35, 0.12, -0.04);
  const double c = std::cos(q0), s = std::sin(q0);
  Mat3 R;  // rotation about y by q0: port frame → world
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  const Vec3 f_world(0, 0, m * g);
  const Vec3 m_world = (R * com).cross(f_world);
  const Vec3 f = R.transpose() * f_world, mo = R.transpose() * m_world;  // in the port frame
  const Vec3 a = Vec3::UnitY();
  for (const BearingLoad& l : br.loads[0]) {
    EXPECT_NEAR(l.axial, f.dot(a), 1e-12);
    EXPECT_NEAR(l.radial, (f - f.dot(a) * a).norm(), 1e-12);
    EXPECT_NEAR(l.moment, (mo - mo.dot(a) * a).norm(), 1e-12);
    EXPECT_NEAR(l.torque, mo.dot(a), 1e-12);
  }
  EXPECT_NEAR(br.peak_radial, m * g, 1e-12);  // the whole weight, radial to a horizontal axis
  EXPECT_NEAR(br.peak_moment, m * g * 0.12, 1e-12);  // tilted by the offset along the axis
  // Static equivalent load P₀ = F_r + 2M/d_p + 0.44 F_a (THK, IKO).
  EXPECT_NEAR(br.static_load, m * g + 2.0 * m * g * 0.12 / 0.08, 1e-9);
}

TEST(BearingLoads, TheCrossRollerEquivalentLoadFollowsTheCataloguesFactors) {
  BearingLoad l;
  l.radial = 1000;
  l.moment = 20;  // 2M/d_p = 400 N at d_p = 0.1 m
  l.axial = 500;  // F_a/(F_r + 2M/d_p) = 0.357 ≤ 1.5: X = 1, Y = 0.45
  EXPECT_NEAR(bearingEquivalentLoad(l, 0.1), 1400 + 0.45 * 500, 1e-9);
  l.axial = -3000;  // 3000/1400 > 1.5: X = Y = 0.67
  EXPECT_NEAR(bearingEquivalentLoad(l, 0.1), 0.67 * 1400 + 0.67 * 3000, 1e-9);
}

TEST(LewisFormFactor, TableValuesAndInterpolationBetweenRows) {
  // Shigley's Table 14–2 (20°, full depth).
  EXPECT_DOUBLE_EQ(lewisFormFactor(12), 0.245);
  EXPECT_DOUBLE_EQ(lewisFormFactor(20), 0.322);
  EXPECT_DOUBLE_EQ(lewisFormFactor(100), 0.447);
  EXPECT_NEAR(lewisFormFactor(23), 0.5 * (0.331 + 0.337), 1e-15);
  EXPECT_DOUBLE_EQ(lewisFormFactor(8), 0.245);
  EXPECT_DOUBLE_EQ(lewisFormFactor(1000), 0.480);
}

TEST(MotorEnvelope, TorqueIsInterpolatedAndFallsToZeroAtMaximumSpeed) {
  const std::vector<TorqueSpeedPoint> env = {{0, 10}, {100, 10}, {200, 6}};
  EXPECT_DOUBLE_EQ(envelopeTorque(env, 50, 300, 0), 10);
  EXPECT_DOUBLE_EQ(envelopeTorque(env, -150, 300, 0), 8);
  EXPECT_DOUBLE_EQ(envelopeTorque(env, 250, 300, 0), 3);
  EXPECT_DOUBLE_EQ(envelopeTorque(env, 310, 300, 0), 0);
  EXPECT_DOUBLE_EQ(envelopeTorque({}, 310, 300, 7), 7);
}

TEST(Selection, TheLightestPassingPairIsChosenAndAFailingOneSaysWhy) {
  test::TempDir dir("rstation_sizing_");
  const Scene scene = loadScene(dir.write("turntable.yaml", kTurntable));
  const Model model = compile(flatten(scene));
  Catalog catalog = oneDrive(2e-4, 50, 0.9, 0.9, 0, 0);
  ServoMotor small = catalog.motors[0];
  small.id = "small motor";
  small.mass = 1.0;
  small.rated_torque = 1e-3;  // too weak for any RMS torque
  small.peak_torque = 1e-3;
  catalog.motors.push_back(small);
  std::vector<SizingAxis> axes = sizingAxes(scene);
  VecX start(1), a(1);
  start << 0.0;
  a << 1.0;
  SizingTask task{"move", Motion::fromSegments({"spin"}, start, {{a, 0.5}, {start, 0.5}}), &model, nullptr, 1, 0.0};
  const SizingResult r = sizeActuators({task}, axes, catalog);
  ASSERT_TRUE(r.axes[0].chosen.has_value());
  EXPECT_EQ(r.axes[0].chosen->motor, "test motor");
  ASSERT_EQ(r.axes[0].failing.size(), 1u);
  EXPECT_EQ(r.axes[0].failing[0].motor, "small motor");
  EXPECT_NE(r.axes[0].failing[0].reason.find("motor peak torque"), std::string::npos) << r.axes[0].failing[0].reason;
  EXPECT_TRUE(r.converged);
  EXPECT_GE(r.iterations, 1);
}

TEST(Selection, ADrivesRatioWithoutANamedReducerIsTheWholeRatioBetweenItsMotorAndTheJoint) {
  // A drive naming a motor and `ratio: 5` but no reducer: a gear train of 5:1 outside the
  // catalogue, so the named motor turns 5 times per joint turn (N = 5, not 1).
  test::TempDir dir("rstation_sizing_");
  const Catalog catalog = oneDrive(2e-4, 50, 0.9, 0.9, 0, 0);
  LoadOptions lo;
  lo.catalog = &catalog;
  const Scene scene =
      loadScene(dir.write("geared.yaml", std::string(kTurntable) + "drives:\n  - {joint: spin, motor: test motor, ratio: 5}\n"), lo);
  const Model model = compile(flatten(scene));
  VecX start(1), a(1);
  start << 0.0;
  a << 1.0;
  SizingTask task{"move", Motion::fromSegments({"spin"}, start, {{a, 0.5}, {start, 0.5}}), &model, nullptr, 1, 0.0};
  const SizingResult r = sizeActuators({task}, sizingAxes(scene), catalog);
  ASSERT_TRUE(r.axes[0].named.has_value());
  EXPECT_DOUBLE_EQ(r.axes[0].named->ratio, 5.0);
}

TEST(Drives, AnUnknownCatalogueIdIsRefusedAtItsLineWithTheClosestId) {
  test::TempDir dir("rstation_sizing_");
  const std::string text = std::string(kTurntable) + "drives:\n  - {joint: spin, motor: test motr}\n";
  const std::string path = dir.write("driven.yaml", text);
  const Catalog catalog = oneDrive(1e-4, 50, 1, 1, 0, 0);
  LoadOptions o;
  o.catalog = &catalog;
  try {
    loadScene(path, o);
    FAIL() << "accepted an unknown motor id";
  } catch (const SceneError& e) {
    const Diagnostic& d = e.diagnostics().front();
    EXPECT_EQ(d.mark.file, path);
    EXPECT_EQ(d.mark.line, 10);
    EXPECT_NE(d.message.find("unknown motor 'test motr'"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("did you mean 'test motor'"), std::string::npos) << d.message;
  }
  // Known ids load, and the axis carries them.
  const std::string ok = dir.write("ok.yaml", std::string(kTurntable) +
                                                  "drives:\n  - {joint: spin, motor: test motor, reducer: test reducer}\n");
  const Scene scene = loadScene(ok, o);
  const std::vector<SizingAxis> axes = sizingAxes(scene);
  ASSERT_EQ(axes.size(), 1u);
  EXPECT_EQ(axes[0].motor, "test motor");
  EXPECT_EQ(axes[0].reducer, "test reducer");
  EXPECT_EQ(axes[0].mark.line, 10);
}

TEST(Drives, ADriveNamingAJointThatIsNotAnActuatedMainJointIsRefusedAtItsLine) {
  test::TempDir dir("rstation_sizing_");
  const std::string path = dir.write("bad.yaml", std::string(kTurntable) + "drives:\n  - {joint: spinn}\n");
  const Scene scene = loadScene(path);
  try {
    sizingAxes(scene);
    FAIL() << "accepted a drive of an unknown joint";
  } catch (const SceneError& e) {
    const Diagnostic& d = e.diagnostics().front();
    EXPECT_EQ(d.mark.line, 10);
    EXPECT_NE(d.message.find("did you mean 'spin'"), std::string::npos) << d.message;
  }
}

// ---- Elastic drives (engine/design/elastic_drives.hpp) on the HR120

/// The HR120 with every module at one level.
struct Hr120AtLevel {
  Scene scene;
  Model model;
  explicit Hr120AtLevel(Level level) : scene(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml")) {
    LevelOverrides all;
    for (const FlatModule& m : flatten(scene).modules) all[m.path] = level;
    model = compile(flatten(scene, all));
  }
};

constexpr double kNmPerArcminToNmPerRad = 10800.0 / std::numbers::pi;  // 1 arcmin = π/10800 rad

TEST(ElasticDrives, AtTheIntermediateLevelEachHr120AxisTakesItsCataloguedReducersStiffness) {
  const Hr120AtLevel hr(Level::Intermediate);
  const ElasticDrives e = elasticDrives(hr.scene, hr.model, defaultCatalog());
  ASSERT_EQ(e.spec.joints.size(), 6u) << (e.notes.empty() ? "" : e.notes.front());
  EXPECT_TRUE(e.spec.meshes.empty());
  // The figures of assets/catalog/reducers.yaml, as the datasheets print them: Nabtesco RV-N
  // (K in N·m/arcmin, one slope: K1 = K2 = K3) and Harmonic Drive CSG-2UH (K1, K2, K3 in N·m/rad, T1, T2 in N·m).
  struct Expected {
    const char* joint;
    double k1, k2, k3, t1, t2;
  };
  const Expected expected[] = {
      {"base/S", 948 * kNmPerArcminToNmPerRad, 948 * kNmPerArcminToNmPerRad, 948 * kNmPerArcminToNmPerRad, 0, 0},   // RV-380N i=117
      {"base/L", 2600 * kNmPerArcminToNmPerRad, 2600 * kNmPerArcminToNmPerRad, 2600 * kNmPerArcminToNmPerRad, 0, 0},  // RV-700N i=142.44
      {"base/U", 1620 * kNmPerArcminToNmPerRad, 1620 * kNmPerArcminToNmPerRad, 1620 * kNmPerArcminToNmPerRad, 0, 0},  // RV-500N i=123
      {"wrist/R1", 54000, 78000, 98000, 29, 108},             // CSG-32-50-2UH
      {"wrist/B", 67000, 110000, 120000, 29, 108},            // CSG-32-80-2UH
      {"wrist/R2", 13000, 18000, 23000, 7, 25}};              // CSG-20-50-2UH
  for (const Expected& x : expected) {
    const auto j = std::find_if(e.spec.joints.begin(), e.spec.joints.end(), [&](const ElasticJoint& j) { return j.name == x.joint; });
    ASSERT_NE(j, e.spec.joints.end()) << x.joint;
    EXPECT_EQ(j->q, hr.model.findCoordinate(x.joint));
    EXPECT_NEAR(j->compliance.k1, x.k1, 1e-9 * x.k1) << x.joint;
    EXPECT_NEAR(j->compliance.k2, x.k2, 1e-9 * x.k1) << x.joint;
    EXPECT_NEAR(j->compliance.k3, x.k3, 1e-9 * x.k1) << x.joint;
    EXPECT_DOUBLE_EQ(j->compliance.t1, x.t1) << x.joint;
    EXPECT_DOUBLE_EQ(j->compliance.t2, x.t2) << x.joint;
    EXPECT_GT(j->compliance.damping, 0.0) << x.joint;
  }
  // The high level stays rigid unless asked.
  const Hr120AtLevel high(Level::High);
  EXPECT_TRUE(elasticDrives(high.scene, high.model, defaultCatalog()).spec.joints.empty());
  ElasticDriveOptions o;
  o.elastic_high = true;
  EXPECT_EQ(elasticDrives(high.scene, high.model, defaultCatalog(), o).spec.joints.size(), 6u);
}

TEST(ElasticDrives, AnIntermediateAxisOnItsReducerWithItsMotorHeldVibratesAtSqrtK1OverItsLinkInertia) {
  // One elastic joint (the others rigid and held): the link side on the reducer's first slope,
  // ω = √(K1 / J_l), J_l the inertia about S with the other joints locked, in zero gravity.
  Hr120AtLevel hr(Level::Intermediate);
  hr.model.gravity = Vec3::Zero();
  ElasticDrives e = elasticDrives(hr.scene, hr.model, defaultCatalog());
  PlantSpec one;
  one.joints = {e.spec.joints.front()};
  ASSERT_EQ(one.joints[0].name, "base/S");
  Plant plant(hr.model, one);
  const ModalAnalysis modes = modalAnalysis(plant, hr.model.q_init, VecX::Zero(hr.model.independent.size()));
  ASSERT_EQ(modes.modes.size(), 1u);
  Data data(hr.model);
  MatX M;
  massMatrix(hr.model, data, hr.model.q_init, M);
  const int s = hr.model.findCoordinate("base/S");
  const double J_l = M(s, s) - hr.model.armature(s, s);
  const double f = std::sqrt(948 * kNmPerArcminToNmPerRad / J_l) / (2.0 * std::numbers::pi);
  EXPECT_NEAR(modes.modes[0].frequency, f, 1e-4 * f);
  EXPECT_NEAR(modes.modes[0].damping_ratio, 0.05, 1e-3);  // the stated default
}

TEST(ElasticDrives, AtTheLowLevelATorqueAtEachHr120JointDeflectsItByTOverTheReducersK1WithItsMotorHeld) {
  // Static deflection under a known torque T at the joint, from the plant's own forces: its
  // stiffness K_f = −∂F/∂y_f about the pose with the motors held (modalAnalysis, central
  // differences of the forward dynamics; gravity and the balancer's spring taken out), and
  // g = ∂q_j/∂y_f by closing the loops at shifted states. Δy_f = K_f⁻¹ gᵀ T, δ = g Δy_f = T / K1.
  Hr120AtLevel hr(Level::Low);
  hr.model.gravity = Vec3::Zero();
  hr.model.springs.clear();
  const ElasticDrives e = elasticDrives(hr.scene, hr.model, defaultCatalog());
  ASSERT_EQ(e.axes.size(), 6u) << (e.notes.empty() ? "" : e.notes.front());
  Plant plant(hr.model, e.spec);
  const ModalAnalysis held = modalAnalysis(plant, hr.model.q_init, VecX::Zero(hr.model.independent.size()));
  const int nf = static_cast<int>(held.free.size());
  ASSERT_GE(nf, 6);
  const VecX y0 = plant.stateOf(hr.model.q_init), zero = VecX::Zero(plant.ny());
  const double T = 100.0;  // N·m at the joint
  for (const ElasticAxis& axis : e.axes) {
    const int j = hr.model.findCoordinate(axis.joint);
    VecX g(nf), q = hr.model.q_init, qd = VecX::Zero(hr.model.nq);
    for (int c = 0; c < nf; ++c) {
      const double h = 1e-6;
      VecX yp = y0, ym = y0;
      yp[held.free[c]] += h;
      ym[held.free[c]] -= h;
      plant.coordinates(yp, zero, q, qd);
      const double qp = q[j];
      plant.coordinates(ym, zero, q, qd);
      g[c] = (qp - q[j]) / (2.0 * h);
    }
    const VecX dy = held.stiffness.fullPivLu().solve(g * T);
    const double deflection = g.dot(dy);
    EXPECT_NEAR(deflection, T / axis.stiffness.k1, 1e-4 * T / axis.stiffness.k1) << axis.joint;
    EXPECT_FALSE(axis.meshes.empty()) << axis.joint;
  }
}

}  // namespace
}  // namespace rs
