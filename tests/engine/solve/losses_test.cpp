// Loads and losses (engine/solve/losses.hpp): a single geared axis against the hand formula at
// the low and the intermediate level; a train's lumped efficiency against the product of its
// meshes'; tooth forces at rest against statics; the power balance input = dE/dt + dissipation
// at every level, the HR120 with friction, mesh efficiencies and its rated payload included;
// each mesh's loss against the power its driving gear gives, from forward kinematics alone;
// a payload's weight at rest against its centre of mass moved by finite differences.
#include "engine/solve/dynamics.hpp"

#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/forces.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/losses.hpp"
#include "tests/engine/solve/lagrangian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace rs {
namespace {

Scene sceneFromText(const std::string& name, const std::string& text) {
  // The process id in the name: CTest runs this file's tests in parallel processes, which must
  // not write one file at the same time.
  const auto path = std::filesystem::temp_directory_path() /
                    ("rstation_losses_test_" + name + "_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << text;
  return loadScene(path.string());
}

// ----------------------------------------------------------------------------------------
// A single axis: a motor rotor (J_m about its axis, friction c_m, F_m) drives through one spur
// mesh (12 → 120 teeth, N = 10, efficiencies η, η') an arm on a horizontal axis (J_l about the
// axis, centre of mass d = 0.3 m out, friction c_l, F_l), in gravity.
// ----------------------------------------------------------------------------------------

const double kJm = 0.003, kCm = 0.002, kFm = 0.05, kWm = 0.5;         // rotor
const double kMass = 20.0, kD = 0.3, kIyy = 0.5, kCl = 0.8, kFl = 2.0, kWl = 0.02;  // arm
const double kN = 10.0, kEta = 0.9, kEtaReverse = 0.8;

const char* kSingleAxis = R"(
module: axis
ground: base
links:
  - name: base
    ports:
      - {name: m, xyz: [0, 0, 0.132]}
  - {name: rotor, role: transmission, host: base, mass: 1.5, com: [0, 0, 0], inertia: [0.004, 0.003, 0.004, 0, 0, 0],
     gear: {teeth: 12, module: 0.002}, motor: {rotor_inertia: 0.003, friction: {viscous: 0.002, coulomb: 0.05, smoothing: 0.5}}}
  - {name: arm, mass: 20.0, com: [0.3, 0, 0], inertia: [0.2, 0.5, 0.6, 0, 0, 0], gear: {teeth: 120, module: 0.002}}
joints:
  - {name: motor, type: revolute, role: transmission, host: base, actuation: motor, parent: base.m, child: rotor, axis: [0, 1, 0]}
  - {name: q, type: revolute, parent: base, child: arm, axis: [0, 1, 0], actuation: transmission,
     friction: {viscous: 0.8, coulomb: 2.0, smoothing: 0.02}}
meshes:
  - {name: mesh, type: spur, a: rotor, b: arm, efficiency: 0.9, reverse_efficiency: 0.8}
)";

Motion armMotion() {
  std::vector<MotionSegment> segs;
  VecX a(1), b(1), c(1), d(1);
  a << 0.0;
  b << 1.2;
  c << -0.5;
  d << 0.3;
  segs.push_back({b, 0.8});
  segs.push_back({c, 1.0});
  segs.push_back({d, 0.6});
  return Motion::fromSegments({"q"}, a, segs);
}

/// The torque the arm's load needs about its axis: T_l = J_l q̈ + c_l q̇ + F_l tanh(q̇/ω_l) − Q_g,
/// J_l = I_yy + m d², Q_g = m g d cos q (gravity's torque about +y: the arm's centre at
/// (d cos q, 0, −d sin q)).
double loadTorque(double q, double qd, double qdd) {
  const double Jl = kIyy + kMass * kD * kD;
  return Jl * qdd + kCl * qd + kFl * std::tanh(qd / kWl) - 9.81 * kMass * kD * std::cos(q);
}

/// The motor torque by hand: the rotor turns at q̇_m = −N q̇ (an external mesh reverses); it needs
/// J_m q̈_m + c_m q̇_m + F_m tanh(q̇_m/ω_m) of its own, and passes the load through the mesh: the
/// load's share in motor terms, −T_l/N, divided by η while the motor drives the load (T_l q̇ ≥ 0),
/// multiplied by η' while the load drives the motor.
double motorTorqueByHand(double q, double qd, double qdd) {
  const double Tl = loadTorque(q, qd, qdd);
  const double qdm = -kN * qd, qddm = -kN * qdd;
  const double through = Tl * qd >= 0.0 ? -Tl / (kN * kEta) : -Tl * kEtaReverse / kN;
  return kJm * qddm + kCm * qdm + kFm * std::tanh(qdm / kWm) + through;
}

TEST(SingleAxis, MotorTorqueThroughALossyMeshEqualsTheHandFormulaAt1000States) {
  const Scene scene = sceneFromText("axis", kSingleAxis);
  const Model m = compile(flatten(scene, {{"", Level::Low}}));
  ASSERT_EQ(m.ngear, 1);
  ASSERT_EQ(m.independent.size(), 1u);
  const Motion motion = armMotion();
  const DynamicsRun run = inverseDynamicsAlong(m, motion, 1000);
  int driving = 0, back_driven = 0;
  for (size_t k = 0; k < run.t.size(); ++k) {
    const double q = run.q[k][0], qd = run.qd[k][0], qdd = run.qdd[k][0];
    const double expected = motorTorqueByHand(q, qd, qdd);
    EXPECT_NEAR(run.tau_actuator[k][0], expected, 1e-12 * (1.0 + std::abs(expected))) << "t = " << run.t[k];
    (loadTorque(q, qd, qdd) * qd >= 0.0 ? driving : back_driven)++;
  }
  // Both directions of power flow occur along the motion.
  EXPECT_GT(driving, 100);
  EXPECT_GT(back_driven, 100);
}

TEST(SingleAxis, TheIntermediateLevelLumpsTheSameLossesAtTheJoint) {
  const Scene scene = sceneFromText("axis", kSingleAxis);
  const Model m = compile(flatten(scene, {{"", Level::Intermediate}}));
  const int q = m.findCoordinate("q");
  ASSERT_EQ(m.independent, std::vector<int>{q});
  // One mesh: the train's efficiencies are the mesh's.
  EXPECT_NEAR(m.q_efficiency[q], kEta, 1e-12);
  EXPECT_NEAR(m.q_reverse_efficiency[q], kEtaReverse, 1e-12);
  const DynamicsRun run = inverseDynamicsAlong(m, armMotion(), 1000);
  for (size_t k = 0; k < run.t.size(); ++k) {
    // Of equal power to the motor's: τ q̇ = τ_m q̇_m, so τ = −N τ_m.
    const double expected = -kN * motorTorqueByHand(run.q[k][0], run.qd[k][0], run.qdd[k][0]);
    EXPECT_NEAR(run.tau[k][0], expected, 1e-12 * (1.0 + std::abs(expected))) << "t = " << run.t[k];
  }
}

TEST(GearForces, HeldStillTheToothForceCarriesTheArmsWeightMomentOverThePitchRadius) {
  const Scene scene = sceneFromText("axis", kSingleAxis);
  Model m = compile(flatten(scene, {{"", Level::Low}}));
  const double r_b = 0.12, r_a = 0.012;  // pitch radii: 120 and 12 teeth of module 2 mm
  for (double q : {-0.7, 0.0, 0.4, 1.1}) {
    const double T = -9.81 * kMass * kD * std::cos(q);  // the torque that holds the arm
    for (bool lossless : {true, false}) {
      Model model = m;
      if (lossless) model.gear_loops[0].efficiency = model.gear_loops[0].reverse_efficiency = 1.0;
      const DynamicsRun run =
          inverseDynamicsAlong(model, Motion::fromSamples({"q"}, {0.0, 1.0}, {{q, q}}), 2, DynamicsRequest{true});
      ASSERT_EQ(run.gear_forces.size(), 2u);
      const GearMeshForce& f = run.gear_forces[0][0];
      // The arm's gear takes the holding torque; at rest the motor drives (η applies), so the
      // pinion pushes T/η through the teeth: the tooth force on it is |T| / (r_b η).
      const double eta = lossless ? 1.0 : kEta;
      EXPECT_NEAR(f.torque_b, T, 1e-9 * std::abs(T)) << q;
      EXPECT_NEAR(f.tangential, std::abs(T) / (r_b * eta), 1e-9 * std::abs(T) / r_b) << q;
      EXPECT_NEAR(std::abs(f.torque_a), std::abs(T) * r_a / (r_b * eta), 1e-9 * std::abs(T)) << q;
      EXPECT_FALSE(f.back_driven);
      EXPECT_EQ(f.loss, 0.0);
      EXPECT_NEAR(run.tau_actuator[0][0], -T / (kN * eta), 1e-9 * std::abs(T)) << "the motor holds it";
    }
  }
}

}  // namespace
}  // namespace rs

// ----------------------------------------------------------------------------------------
// The HR120 with losses everywhere: every joint's bearing friction, every rotor's, every mesh's
// efficiencies, and the rated payload from the pick to the place.
// ----------------------------------------------------------------------------------------

namespace rs {
namespace {

const Scene& hr120() {
  static const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
  return scene;
}

LevelOverrides everyModule(Level level) { return {{"", level}, {"base", level}, {"wrist", level}}; }

// Friction of main joints, transmission joints and rotors (c [N·m·s/rad], F_c [N·m], ω_s [rad/s]).
const Friction kMainFriction{40.0, 60.0, 0.01};
const Friction kShaftFriction{0.01, 0.2, 0.5};
const Friction kRotorFriction{0.004, 0.4, 1.0};
const double kSpurEta = 0.97, kSpurEtaReverse = 0.95, kBevelEta = 0.94, kBevelEtaReverse = 0.9;

void addLosses(Module& module) {
  for (Joint& j : module.joints)
    if (j.type != JointType::Fixed) j.friction = j.role == Role::Main ? kMainFriction : kShaftFriction;
  for (Link& l : module.links)
    if (l.motor) l.motor->friction = kRotorFriction;
  for (Mesh& mesh : module.meshes) {
    const bool bevel = mesh.type == MeshType::Bevel;
    mesh.efficiency = bevel ? kBevelEta : kSpurEta;
    mesh.reverse_efficiency = bevel ? kBevelEtaReverse : kSpurEtaReverse;
  }
  for (Module& sub : module.modules) addLosses(sub);
}

const Scene& hr120WithLosses() {
  static const Scene scene = [] {
    Scene s = hr120();
    addLosses(s.top);
    return s;
  }();
  return scene;
}

/// Kinetic plus gravitational energy: every link (its inertia at the level in force), the
/// reflected rotor inertia ½ q̇ᵀ A q̇, and the payload carried — ½ m |v_c|² + ½ ωᵀ I_c ω from the
/// velocity of its port frame (body Jacobian) and −m g·c, c its centre of mass in the world.
double energy(const Model& m, Data& data, const VecX& q, const VecX& qd, int payload) {
  forwardKinematics(m, data, q);
  Mat6X J(6, m.nq);
  double kinetic = 0.0;
  for (int k = 1; k < m.nlinks; ++k) {
    frameJacobianBody(m, data, m.findFrame(m.link_name[k]), J);
    const Vec6 V = J * qd;
    kinetic += 0.5 * V.dot(m.link_inertia[k] * V);
  }
  if (m.armature.size() > 0) kinetic += 0.5 * qd.dot(m.armature * qd);
  double U = testing::potentialEnergy(m, data, q);
  if (payload >= 0) {
    const PayloadBody& p = m.payloads[payload];
    const int frame = m.findFrame(p.port_name);
    frameJacobianBody(m, data, frame, J);
    const Vec6 V = J * qd;  // (ω, v) of the port frame, in the port frame
    const Vec3 w = V.head<3>(), v_c = V.tail<3>() + w.cross(p.body.com);
    kinetic += 0.5 * p.body.mass * v_c.squaredNorm() + 0.5 * w.dot(p.body.I_com * w);
    const SE3 T = data.link_pose[m.frame_link[frame]] * m.frame_pose[frame];
    U -= p.body.mass * m.gravity.dot(T.act(p.body.com));
  }
  return kinetic + U;
}

/// The friction power by the friction law from the rates alone: main and transmission joints,
/// rotors present, and rotors and shafts reflected through their trains (at their compiled rate
/// maps h; the single-axis test checks a reflected rotor against the hand formula).
double frictionPower(const Model& m, const VecX& qd, const Friction& main, const Friction& shaft,
                     const Friction& rotor) {
  double P = 0.0;
  auto law = [](const Friction& f, double w) { return (f.viscous * w + f.coulomb * std::tanh(w / f.smoothing)) * w; };
  for (int i = 0; i < m.nq; ++i) P += law(m.q_role[i] == Role::Main ? main : shaft, qd[i]);
  for (const MotorRotor& r : m.motors) P += law(rotor, qd[r.q]);
  for (const ReflectedFriction& rf : m.reflected_friction) {
    double w = 0.0;
    for (size_t n = 0; n < rf.q.size(); ++n) w += rf.h[n] * qd[rf.q[n]];
    P += law(rf.friction, w);  // a rotor's or a shaft's, as compiled
  }
  return P;
}

/// input = dE/dt + friction + transmission + dampers at interior times of the motion, dE/dt by
/// the five-point stencil; friction by its law (and the engine's own figure against it), the
/// dampers by their law, the transmission's loss as the run reports it. Returns the largest
/// relative residual.
double checkPowerBalance(const Model& m, const Motion& motion, const Friction& main, const Friction& shaft,
                         const Friction& rotor) {
  Data data(m);
  const double h = 1e-4;
  double worst = 0.0;
  for (int c = 0; c < 8; ++c) {
    const double t = motion.start_time() + motion.duration() * (c + 0.37) / 8.0;
    const DynamicsRun run = inverseDynamicsAt(m, motion, {t - 2 * h, t - h, t, t + h, t + 2 * h});
    double E[5];
    for (int k = 0; k < 5; ++k)
      E[k] = energy(m, data, run.q_all[k], run.qd_all[k], run.payload[k]) + springEnergy(m, data, run.q_all[k]);
    const double dEdt = (-E[4] + 8 * E[3] - 8 * E[1] + E[0]) / (12 * h);
    const double friction = frictionPower(m, run.qd_all[2], main, shaft, rotor);
    const double dampers = damperDissipation(m, data, run.q_all[2], run.qd_all[2]);
    const PowerFlow& p = run.power[2];
    double scale = 1e-3;
    for (int i = 0; i < run.tau_actuator[2].size(); ++i)
      scale = std::max(scale, std::abs(run.tau_actuator[2][i] * run.qd_actuator[2][i]));
    EXPECT_NEAR(p.input, run.tau_actuator[2].dot(run.qd_actuator[2]), 1e-12 * scale);
    EXPECT_NEAR(p.friction, friction, 1e-9 * scale) << "t = " << t;
    EXPECT_NEAR(p.damper, dampers, 1e-9 * scale) << "t = " << t;
    EXPECT_GE(p.transmission, 0.0);
    const double residual = p.input - (dEdt + friction + dampers + p.transmission);
    EXPECT_NEAR(residual, 0.0, 1e-6 * scale) << "t = " << t;
    worst = std::max(worst, std::abs(residual) / scale);
  }
  return worst;
}

class Hr120LossBalance : public ::testing::TestWithParam<std::pair<const char*, LevelOverrides>> {};

TEST_P(Hr120LossBalance, InputPowerEqualsTheRateOfEnergyPlusFrictionMeshAndDamperLosses) {
  const Model m = compile(flatten(hr120WithLosses(), GetParam().second));
  const Motion motion = loadSceneMotion(hr120WithLosses(), "pick_rated");
  ASSERT_FALSE(motion.payloads().empty());
  const double worst = checkPowerBalance(m, motion, kMainFriction, kShaftFriction, kRotorFriction);
  std::printf("[ residual ] HR120 %s: largest |input − dE/dt − dissipated| / scale = %.2e\n", GetParam().first, worst);
}

INSTANTIATE_TEST_SUITE_P(
    Levels, Hr120LossBalance,
    ::testing::Values(std::pair<const char*, LevelOverrides>{"high", everyModule(Level::High)},
                      std::pair<const char*, LevelOverrides>{"intermediate", everyModule(Level::Intermediate)},
                      std::pair<const char*, LevelOverrides>{"low", everyModule(Level::Low)},
                      std::pair<const char*, LevelOverrides>{"wrist_focused", {{"base", Level::High}, {"wrist", Level::Low}}},
                      std::pair<const char*, LevelOverrides>{"base_low_wrist_intermediate",
                                                             {{"base", Level::Low}, {"wrist", Level::Intermediate}}}),
    [](const auto& info) { return std::string(info.param.first); });

TEST(Hr120Losses, EachLevelLosesPowerWhereItsElementsAre) {
  const Motion motion = loadSceneMotion(hr120WithLosses(), "pick_rated");
  auto dissipated = [&](Level level) {
    const DynamicsRun run = inverseDynamicsAlong(compile(flatten(hr120WithLosses(), everyModule(level))), motion, 41);
    double friction = 0.0, transmission = 0.0;
    for (const PowerFlow& p : run.power) {
      friction += p.friction;
      transmission += p.transmission;
    }
    return std::pair{friction, transmission};
  };
  // High: bearing friction only; intermediate and low: the trains lose power too.
  EXPECT_GT(dissipated(Level::High).first, 0.0);
  EXPECT_EQ(dissipated(Level::High).second, 0.0);
  EXPECT_GT(dissipated(Level::Intermediate).second, 0.0);
  EXPECT_GT(dissipated(Level::Low).second, 0.0);
}

TEST(Hr120Losses, ASerialTrainLumpedAtItsJointHasTheProductOfItsMeshesEfficiencies) {
  const Model m = compile(flatten(hr120WithLosses(), everyModule(Level::Intermediate)));
  // S, L, U (through the parallelogram's crank) and R1: two spur stages each.
  for (const char* joint : {"base/S", "base/L", "base/U", "wrist/R1"}) {
    const int i = m.findCoordinate(joint);
    ASSERT_GE(i, 0) << joint;
    EXPECT_NEAR(m.q_efficiency[i], kSpurEta * kSpurEta, 1e-12) << joint;
    EXPECT_NEAR(m.q_reverse_efficiency[i], kSpurEtaReverse * kSpurEtaReverse, 1e-12) << joint;
  }
  // B and R2 pass a bevel stage and a planetary: below a two-spur train.
  for (const char* joint : {"wrist/B", "wrist/R2"}) {
    const int i = m.findCoordinate(joint);
    EXPECT_LT(m.q_efficiency[i], kSpurEta * kSpurEta) << joint;
    EXPECT_GT(m.q_efficiency[i], 0.5) << joint;
  }
}

TEST(Hr120Losses, EachMeshLosesItsShareOfThePowerItsDrivingGearGivesByForwardKinematics) {
  const Model m = compile(flatten(hr120WithLosses(), everyModule(Level::Low)));
  const Motion motion = loadSceneMotion(hr120WithLosses(), "pick_rated");
  const DynamicsRun run = inverseDynamicsAlong(m, motion, 41);
  ASSERT_EQ(run.gear_forces.size(), run.t.size());
  Data data(m);
  int checked = 0, reversed = 0;
  for (size_t k = 0; k < run.t.size(); ++k) {
    forwardVelocity(m, data, run.q_all[k], run.qd_all[k]);
    for (int g = 0; g < m.ngear; ++g) {
      const GearLoop& gl = m.gear_loops[g];
      const GearMeshForce& f = run.gear_forces[k][g];
      // The pitch point P and the tangent t_a in the world; gear a's material point at P relative
      // to the carrier's, along t_a, from the spatial twists (ω, v_o): v(P) = v_o + ω × P.
      const SE3& C = data.link_pose[gl.carrier];
      const Vec3 P = C.act(gl.contact_a), t_a = C.R * gl.tangent;
      auto pointVelocity = [&](int link) {
        const Vec6& V = data.link_twist[link];
        return Vec3(V.tail<3>() + V.head<3>().cross(P));
      };
      const GearBody& A = m.gears[gl.gear_a];
      const double v_a = t_a.dot(pointVelocity(A.link) - pointVelocity(gl.carrier));
      // The tooth force on a along t_a is T_a / r_a; its power into a is F·v. When a drives, it
      // gives −P_a and the mesh loses (1 − η) of it; when b drives, b gives what a receives / η'.
      const double P_a = f.torque_a / A.radius * v_a;
      if (!f.back_driven) {
        EXPECT_NEAR(f.power, std::max(0.0, -P_a), 1e-9 * (1.0 + std::abs(P_a))) << gl.name;
        EXPECT_NEAR(f.loss, (1.0 - gl.efficiency) * f.power, 1e-9 * (1.0 + f.power)) << gl.name;
      } else {
        EXPECT_GE(P_a, -1e-9) << gl.name;
        EXPECT_NEAR(f.power * gl.reverse_efficiency, P_a, 1e-9 * (1.0 + std::abs(P_a))) << gl.name;
        EXPECT_NEAR(f.loss, (1.0 - gl.reverse_efficiency) * f.power, 1e-9 * (1.0 + f.power)) << gl.name;
        ++reversed;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(reversed, 0) << "some mesh is back-driven while the arm brakes";
}

TEST(PumaLosses, HighLevelPowerBalanceWithBearingFrictionAndAPayloadOnTheFlange) {
  Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/puma560.yaml");
  addLosses(scene.top);
  Payload tool;
  tool.name = "tool";
  tool.inertia.mass = 2.5;
  tool.inertia.com = Vec3(0.02, -0.01, 0.12);
  tool.inertia.I_com = Vec3(0.01, 0.012, 0.004).asDiagonal();
  scene.payloads.push_back(tool);  // on the flange: the gateway `flange`
  const Model m = compile(flatten(scene));
  ASSERT_EQ(m.payloads.size(), 1u);
  EXPECT_EQ(m.payloads[0].port_name, "L6.tool");
  VecX a(6), b(6), c(6);
  a << 0.0, -0.8, 0.8, 0.0, 0.5, 0.0;
  b << 1.0, -0.3, 0.2, 0.8, -0.5, 1.5;
  c << -0.5, -1.0, 1.5, -1.0, 0.9, -1.0;
  Motion motion = Motion::fromSegments({"j1", "j2", "j3", "j4", "j5", "j6"}, a, {{b, 0.8}, {c, 0.8}});
  motion.carryThroughout("tool");
  const double worst = checkPowerBalance(m, motion, kMainFriction, kShaftFriction, kRotorFriction);
  std::printf("[ residual ] PUMA high: %.2e\n", worst);
}

TEST(Payload, AtRestEachJointHoldsThePayloadsWeightMomentAndTheWristMountItsWeight) {
  const Model m = compile(flatten(hr120(), everyModule(Level::High)));
  const int p = m.findPayload("rated");
  ASSERT_GE(p, 0);
  const PayloadBody& load = m.payloads[p];
  EXPECT_EQ(load.port_name, "wrist/flange.tool");
  std::vector<std::string> joints;
  std::vector<std::vector<double>> columns;
  VecX q0(m.nq);
  for (int i : m.independent) {
    joints.push_back(m.q_name[i]);
    const double q = 0.2 + 0.1 * static_cast<double>(joints.size());
    q0[i] = q;
    columns.push_back({q, q});
  }
  Motion held = Motion::fromSamples(joints, {0.0, 1.0}, columns);
  const DynamicsRun empty = inverseDynamicsAlong(m, held, 2);
  held.carryThroughout("rated");
  const DynamicsRun loaded = inverseDynamicsAlong(m, held, 2);
  // The payload's centre of mass in the world, by forward kinematics.
  Data data(m);
  const int frame = m.findFrame(load.port_name);
  auto centre = [&](const VecX& q) {
    forwardKinematics(m, data, q);
    return Vec3((data.link_pose[m.frame_link[frame]] * m.frame_pose[frame]).act(load.body.com));
  };
  // Holding a weight W = m g at c(q): τ_i = −W·∂c/∂q_i (central differences).
  const Vec3 W = load.body.mass * m.gravity;
  for (size_t r = 0; r < joints.size(); ++r) {
    const int i = m.independent[r];
    const double h = 1e-6;
    VecX qp = q0, qm = q0;
    qp[i] += h;
    qm[i] -= h;
    const double expected = -W.dot((centre(qp) - centre(qm)) / (2 * h));
    EXPECT_NEAR(loaded.tau[0][r] - empty.tau[0][r], expected, 1e-6 * (1.0 + std::abs(expected))) << joints[r];
  }
  // The wrist mount carries the wrist's weight and the payload's.
  double wrist_mass = 0.0;
  for (int k = 1; k < m.nlinks; ++k)
    if (m.link_name[k].rfind("wrist/", 0) == 0) wrist_mass += m.link_mass[k];
  for (size_t g = 0; g < loaded.gateways.size(); ++g) {
    if (loaded.gateways[g].rfind("wrist/", 0) != 0) continue;
    EXPECT_NEAR(loaded.gateway_wrench[1][g].tail<3>().norm(), (wrist_mass + load.body.mass) * 9.81,
                1e-9 * (wrist_mass + load.body.mass) * 9.81);
  }
}

TEST(Payload, AMotionFileCarriesItFromThePickToThePlaceOnly) {
  const Motion motion = loadSceneMotion(hr120(), "pick_rated");
  ASSERT_EQ(motion.payloads().size(), 1u) << "the three loaded segments make one span";
  EXPECT_EQ(motion.payloads()[0].payload, "rated");
  EXPECT_DOUBLE_EQ(motion.payloads()[0].begin, 0.45);
  EXPECT_DOUBLE_EQ(motion.payloads()[0].end, 2.45);
  const Model m = compile(flatten(hr120()));
  const DynamicsRun run = inverseDynamicsAt(m, motion, {0.2, 0.45, 1.0, 2.449, 2.45, 3.5});
  EXPECT_EQ(run.payload, (std::vector<int>{-1, 0, 0, 0, -1, -1}));
}

}  // namespace
}  // namespace rs
