// Inverse dynamics along motions: the power balance at every level, and the gyroscopic
// torque of a spinning rotor, which exists at the low level and not at the intermediate one.
#include "engine/solve/dynamics.hpp"

#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/forces.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "tests/engine/solve/lagrangian.hpp"
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace rs {
namespace {

Model loadModel(const std::string& name, const LevelOverrides& levels = {}) {
  return compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name), levels));
}

/// Kinetic plus gravitational energy of the whole tree at (q, q̇): ½ Σ V_kᵀ G_k V_k − Σ m_k g·c_k,
/// with body twists V_k = J_k q̇ from the body Jacobians.
double energy(const Model& m, Data& data, const VecX& q, const VecX& qd) {
  forwardKinematics(m, data, q);
  Mat6X J(6, m.nq);
  double kinetic = 0.0;
  for (int k = 1; k < m.nlinks; ++k) {
    frameJacobianBody(m, data, m.findFrame(m.link_name[k]), J);
    const Vec6 V = J * qd;
    kinetic += 0.5 * V.dot(m.link_inertia[k] * V);
  }
  // Reflected rotor inertia (intermediate level): ½ q̇ᵀ A q̇.
  if (m.armature.size() > 0) kinetic += 0.5 * qd.dot(m.armature * qd);
  return kinetic + testing::potentialEnergy(m, data, q);
}

/// Σ τ_u·q̇_u = dE/dt + dissipation at interior times of the motion (E: kinetic, gravity and
/// spring energy), dE/dt by the five-point stencil.
void checkPowerBalance(const Model& m, const Motion& motion) {
  Data data(m);
  const double h = 1e-4;
  for (int c = 0; c < 8; ++c) {
    // Off the segment junctions, where the quintic's jerk jumps and the stencil would not hold.
    const double t = motion.start_time() + motion.duration() * (c + 0.37) / 8.0;
    const DynamicsRun run = inverseDynamicsAt(m, motion, {t - 2 * h, t - h, t, t + h, t + 2 * h});
    double E[5];
    for (int k = 0; k < 5; ++k) E[k] = energy(m, data, run.q_all[k], run.qd_all[k]) + springEnergy(m, data, run.q_all[k]);
    const double dEdt = (-E[4] + 8 * E[3] - 8 * E[1] + E[0]) / (12 * h);
    const double dissipated = damperDissipation(m, data, run.q_all[2], run.qd_all[2]);
    const double power = run.tau_actuator[2].dot(run.qd_actuator[2]) - dissipated;
    // Scale: the largest single actuator power, so that cancelling terms do not hide an error.
    double scale = 1e-3;
    for (int i = 0; i < run.tau_actuator[2].size(); ++i)
      scale = std::max(scale, std::abs(run.tau_actuator[2][i] * run.qd_actuator[2][i]));
    EXPECT_NEAR(power, dEdt, 1e-6 * scale) << "t = " << t;
  }
}

Motion segments(std::vector<std::string> joints, const VecX& start, const std::vector<VecX>& targets) {
  std::vector<MotionSegment> segs;
  for (const VecX& t : targets) segs.push_back({t, 0.8});
  return Motion::fromSegments(std::move(joints), start, segs);
}

TEST(PowerBalance, PumaActuatorPowerEqualsTheRateOfEnergyAtTheHighLevel) {
  const Model m = loadModel("puma560.yaml");
  VecX a(6), b(6), c(6);
  a << 0.0, -0.8, 0.8, 0.0, 0.5, 0.0;
  b << 1.0, -0.3, 0.2, 0.8, -0.5, 1.5;
  c << -0.5, -1.0, 1.5, -1.0, 0.9, -1.0;
  checkPowerBalance(m, segments({"j1", "j2", "j3", "j4", "j5", "j6"}, a, {b, c}));
}

TEST(PowerBalance, FourBarCrankPowerEqualsTheRateOfEnergyOfTheWholeLoop) {
  const Model m = loadModel("fourbar.yaml");
  VecX a(1), b(1), c(1);
  a << 0.0;
  b << 2.5;
  c << 6.0;
  checkPowerBalance(m, segments({"crank"}, a, {b, c}));
}

class ParallelogramPowerBalance : public ::testing::TestWithParam<Level> {};

TEST_P(ParallelogramPowerBalance, ActuatorPowerEqualsTheRateOfEnergyAtEveryLevel) {
  const Model m = loadModel("parallelogram_arm.yaml", {{"", GetParam()}});
  VecX a(2), b(2), c(2);
  a << 0.0, 0.0;
  b << 0.5, -0.7;
  c << -0.3, 0.5;
  checkPowerBalance(m, segments({"shoulder", "elbow"}, a, {b, c}));
}

TEST_P(ParallelogramPowerBalance, HoldsWithABalancerSpringDamperAGasSpringAndATorsionalSpring) {
  Model m = loadModel("parallelogram_arm.yaml", {{"", GetParam()}});
  const int base = 0, lower = 1;
  ASSERT_EQ(m.link_name[lower], "lower_arm");
  SpringDamper balancer;  // from behind the shoulder on the base to the lower arm
  balancer.name = "balancer";
  balancer.link_a = base;
  balancer.point_a = Vec3(-0.25, 0.0, 0.3);
  balancer.link_b = lower;
  balancer.point_b = Vec3(0.0, 0.0, 0.25);
  balancer.stiffness = 4000.0;
  balancer.damping = 150.0;
  balancer.rest = 0.3;
  balancer.preload = 200.0;
  SpringDamper gas = balancer;  // the same mount with a force–stroke table
  gas.name = "gas";
  gas.stiffness = 0.0;
  gas.table_length = {0.2, 0.35, 0.5, 0.7};
  gas.table_force = {900.0, 700.0, 650.0, 400.0};
  SpringDamper torsion;
  torsion.name = "elbow_spring";
  torsion.torsional = true;
  torsion.q = m.findCoordinate("elbow");
  torsion.stiffness = 80.0;
  torsion.damping = 2.5;
  torsion.rest = 0.2;
  torsion.preload = 5.0;
  m.springs = {balancer, gas, torsion};
  VecX a(2), b(2), c(2);
  a << 0.0, 0.0;
  b << 0.5, -0.7;
  c << -0.3, 0.5;
  checkPowerBalance(m, segments({"shoulder", "elbow"}, a, {b, c}));
}

INSTANTIATE_TEST_SUITE_P(Levels, ParallelogramPowerBalance,
                         ::testing::Values(Level::High, Level::Intermediate, Level::Low));

// A turntable (yaw about z) carrying a fork (pitch about y) that carries a rotor spinning
// about x. Rotor: I_a = 0.01 kg·m² about its axis, 0.006 transverse, centre on the axes.
const char* kGyroscope = R"(
module: gyro
ground: base
links:
  - {name: base}
  - {name: turntable, mass: 2.0, com: [0, 0, 0], inertia: [0.05, 0.05, 0.08, 0, 0, 0]}
  - {name: fork, mass: 1.0, com: [0, 0, 0], inertia: [0.01, 0.012, 0.015, 0, 0, 0]}
  - {name: rotor, role: transmission, host: fork, mass: 0.8, com: [0, 0, 0], inertia: [0.01, 0.006, 0.006, 0, 0, 0]}
joints:
  - {name: yaw, type: revolute, parent: base, child: turntable, axis: [0, 0, 1]}
  - {name: pitch, type: revolute, parent: turntable, child: fork, axis: [0, 1, 0]}
  - {name: spin, type: revolute, role: transmission, host: fork, actuation: motor, parent: fork, child: rotor, axis: [1, 0, 0]}
)";

Model gyroscope(Level level) {
  const std::string path = test::tempPathOfThisTest("rstation_dynamics_test_gyro", ".yaml");
  std::ofstream(path) << kGyroscope;
  Model m = compile(flatten(loadScene(path), {{"", level}}));
  m.gravity.setZero();
  return m;
}

/// Constant rates: straight lines through samples (the spline reproduces them exactly).
Motion constantRates(const std::vector<std::string>& joints, const std::vector<double>& rates) {
  std::vector<double> times{0.0, 0.5, 1.0, 1.5, 2.0};
  std::vector<std::vector<double>> columns;
  for (double r : rates) {
    std::vector<double> col;
    for (double t : times) col.push_back(r * t);
    columns.push_back(col);
  }
  return Motion::fromSamples(joints, times, columns);
}

TEST(Gyroscopic, ASpinningRotorOnATurningLinkNeedsIaOmegaOmegaAtTheLowLevel) {
  const double Omega = 1.5, omega = 120.0, Ia = 0.01;
  const Model m = gyroscope(Level::Low);
  const DynamicsRun run = inverseDynamicsAlong(m, constantRates({"yaw", "pitch", "spin"}, {Omega, 0.0, omega}), 9);
  ASSERT_EQ(run.main_joints, (std::vector<std::string>{"yaw", "pitch"}));
  for (size_t k = 0; k < run.t.size(); ++k) {
    // dh/dt = Ω ẑ × I_a ω x̂ = I_a ω Ω ŷ: the fork's pitch joint supplies it.
    EXPECT_NEAR(run.tau[k][1], Ia * omega * Omega, 1e-9) << "t = " << run.t[k];
    EXPECT_NEAR(run.tau[k][0], 0.0, 1e-9);
  }
}

TEST(Gyroscopic, TheLumpedRotorOfTheIntermediateLevelHasNoGyroscopicTorque) {
  const Model m = gyroscope(Level::Intermediate);
  const DynamicsRun run = inverseDynamicsAlong(m, constantRates({"yaw", "pitch"}, {1.5, 0.0}), 9);
  for (size_t k = 0; k < run.t.size(); ++k) {
    EXPECT_NEAR(run.tau[k][0], 0.0, 1e-12);
    EXPECT_NEAR(run.tau[k][1], 0.0, 1e-12);
  }
}

TEST(DynamicsRun, AMotionNamingAJointThatIsNotACoordinateIsRejectedByName) {
  const Model m = gyroscope(Level::High);
  try {
    inverseDynamicsAlong(m, constantRates({"yaw", "spin"}, {1.0, 1.0}), 3);
    FAIL() << "accepted a motion of a joint absent at the high level";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'spin'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

const Scene& hr120() {
  static const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
  return scene;
}

/// Every module of the HR120 (the scene's top, base and wrist) at one level.
LevelOverrides everyModule(Level level) { return {{"", level}, {"base", level}, {"wrist", level}}; }

class Hr120PowerBalance : public ::testing::TestWithParam<std::pair<const char*, LevelOverrides>> {};

TEST_P(Hr120PowerBalance, ActuatorPowerEqualsTheRateOfEnergyPlusDamperLosses) {
  const Model m = compile(flatten(hr120(), GetParam().second));
  checkPowerBalance(m, loadSceneMotion(hr120(), "pick"));
}

INSTANTIATE_TEST_SUITE_P(
    Levels, Hr120PowerBalance,
    ::testing::Values(std::pair<const char*, LevelOverrides>{"high", everyModule(Level::High)},
                      std::pair<const char*, LevelOverrides>{"intermediate", everyModule(Level::Intermediate)},
                      std::pair<const char*, LevelOverrides>{"low", everyModule(Level::Low)},
                      std::pair<const char*, LevelOverrides>{"wrist_focused",
                                                             {{"base", Level::High}, {"wrist", Level::Low}}}),
    [](const auto& info) { return std::string(info.param.first); });

TEST(MixedLevels, EveryModuleSetToOneLevelEqualsThatLevelNumberForNumber) {
  const Motion motion = loadSceneMotion(hr120(), "pick");
  for (Level level : {Level::High, Level::Intermediate, Level::Low}) {
    // The top module holds only the world and two fixed joints: its own level must not matter.
    const DynamicsRun pure = inverseDynamicsAlong(compile(flatten(hr120(), everyModule(level))), motion, 21);
    const Level other = level == Level::Low ? Level::High : Level::Low;
    const DynamicsRun mixed =
        inverseDynamicsAlong(compile(flatten(hr120(), {{"", other}, {"base", level}, {"wrist", level}})), motion, 21);
    ASSERT_EQ(pure.main_joints, mixed.main_joints);
    for (size_t k = 0; k < pure.t.size(); ++k) EXPECT_EQ(pure.tau[k], mixed.tau[k]) << toString(level);
  }
}

/// RMS over the samples of the difference of one main joint's torque between two runs.
double rmsDifference(const DynamicsRun& a, const DynamicsRun& b, int joint) {
  double sum = 0.0;
  for (size_t k = 0; k < a.tau.size(); ++k) sum += std::pow(a.tau[k][joint] - b.tau[k][joint], 2);
  return std::sqrt(sum / static_cast<double>(a.tau.size()));
}

// The paper (sec. 4, Figs. 18–19): on the waist S the low level differs most from the others.
// Here the intermediate level also carries the rotors' reflected inertia N²·I (DESIGN.md §3),
// which the paper's lumping left out, so it moves towards the low level; the low level still
// stands furthest from the high one, by what only it has: the reducer shafts spinning at their
// own speed instead of riding rigidly on the waist, and the rotors' gyroscopic torques.
TEST(Hr120Levels, OnTheWaistTheLowLevelDiffersMostFromTheHighLevel) {
  const Motion motion = loadSceneMotion(hr120(), "pick");
  const DynamicsRun high = inverseDynamicsAlong(compile(flatten(hr120(), everyModule(Level::High))), motion, 101);
  const DynamicsRun mid = inverseDynamicsAlong(compile(flatten(hr120(), everyModule(Level::Intermediate))), motion, 101);
  const DynamicsRun low = inverseDynamicsAlong(compile(flatten(hr120(), everyModule(Level::Low))), motion, 101);
  ASSERT_EQ(high.main_joints[0], "base/S");
  const double low_high = rmsDifference(low, high, 0);
  EXPECT_GT(low_high, rmsDifference(mid, high, 0));
  EXPECT_GT(low_high, rmsDifference(low, mid, 0));
  // The transmission is a real share of the waist's load, not a rounding difference.
  EXPECT_GT(low_high, 0.1 * peakAndRms(high.tau, 0).rms);
}

/// The HR120 with the base module's balancer taken out.
Scene hr120WithoutBalancer() {
  Scene scene = hr120();
  for (Module& module : scene.top.modules)
    if (module.name == "base") module.springs.clear();
  return scene;
}

// The balancer (hr120_base.yaml) is a spring between A on the waist, a = 0.60 m behind the
// shoulder O, and B on a lever b = 0.15 m behind O, in line with O at q_L = 0. Its tension is
// T = k (|AB| − L0) + P with |AB|² = a² + b² − 2ab cos q_L, and its moment about the shoulder
// T·ab sin q_L / |AB| relieves the L actuator. It is a body only at the low level: held still,
// the low-minus-intermediate L torque changes by exactly that moment when it is taken out.
TEST(Hr120Levels, TheBalancerRelievesTheShoulderByItsSpringMomentAtTheLowLevelOnly) {
  const double k = 30117, L0 = 0.45, P = 13553, a = 0.60, b = 0.15;
  const Scene without = hr120WithoutBalancer();
  auto heldStill = [](const Scene& scene, Level level, double q_L) {
    const Model m = compile(flatten(scene, everyModule(level)));
    const Model high = compile(flatten(scene, everyModule(Level::High)));
    std::vector<std::string> joints;
    std::vector<std::vector<double>> columns;
    for (int i : high.independent) {
      joints.push_back(high.q_name[i]);
      const double q = high.q_name[i] == "base/L" ? q_L : 0.2;
      columns.push_back({q, q});
    }
    const DynamicsRun run = inverseDynamicsAlong(m, Motion::fromSamples(joints, {0.0, 1.0}, columns), 2);
    EXPECT_EQ(run.main_joints[1], "base/L");
    return run.tau[0][1];
  };
  for (double q_L : {-0.5, 0.3, 0.9, 1.3}) {
    const double with = heldStill(hr120(), Level::Low, q_L) - heldStill(hr120(), Level::Intermediate, q_L);
    const double wout = heldStill(without, Level::Low, q_L) - heldStill(without, Level::Intermediate, q_L);
    const double ab = std::sqrt(a * a + b * b - 2 * a * b * std::cos(q_L));
    const double moment = (k * (ab - L0) + P) * a * b * std::sin(q_L) / ab;
    // Positive q_L leans the arm forward, where gravity pulls it: the actuator holds it with a
    // negative torque, and the spring's moment adds back +moment.
    EXPECT_NEAR(with - wout, moment, 1e-9 * std::abs(moment)) << "q_L = " << q_L;
    EXPECT_LT(std::abs(heldStill(hr120(), Level::Low, q_L)), std::abs(heldStill(without, Level::Low, q_L)))
        << "the balancer relieves the shoulder at q_L = " << q_L;
  }
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

TEST(GatewayWrench, AtRestTheWristMountCarriesTheWholeWeightOfTheWrist) {
  const Model m = compile(flatten(hr120(), everyModule(Level::High)));
  // Total mass of the wrist module's bodies, from the link inertias alone.
  double wrist_mass = 0.0;
  for (int k = 1; k < m.nlinks; ++k)
    if (m.link_name[k].rfind("wrist/", 0) == 0) wrist_mass += m.link_mass[k];
  ASSERT_GT(wrist_mass, 0.0);
  std::vector<std::string> joints;
  std::vector<std::vector<double>> columns;
  for (int i : m.independent) {
    joints.push_back(m.q_name[i]);
    columns.push_back({0.3, 0.3});  // held still
  }
  const DynamicsRun run = inverseDynamicsAlong(m, Motion::fromSamples(joints, {0.0, 1.0}, columns), 3);
  const auto it = std::find_if(run.gateways.begin(), run.gateways.end(),
                               [](const std::string& g) { return g.rfind("wrist/", 0) == 0; });
  ASSERT_NE(it, run.gateways.end());
  const Vec6& F = run.gateway_wrench[1][it - run.gateways.begin()];
  EXPECT_NEAR(F.tail<3>().norm(), wrist_mass * 9.81, 1e-9 * wrist_mass * 9.81);
}

}  // namespace
}  // namespace rs
