// Forward dynamics (engine/solve/forward_dynamics.hpp): it inverts the inverse dynamics at random
// states at every level, the HR120 included, mixed levels and the loop and gear scenes; its mass
// matrix gives the kinetic energy the links' own twists and inertias give. Free runs by RK4 conserve
// the energy (PUMA; the HR120 with elastic joints) and keep the parallelogram closed; the elastic
// HR120 lower arm rings at its modal frequency; a link on an elastic reducer under gravity has its
// closed-form frequency. MuJoCo (mjcf_export_test) and KDL (urdf_export_test) check it too.
// The stiff integrator (CVODE's BDF) follows a damped two-inertia spring's closed form and RK4
// on a stiff elastic parallelogram arm, the loop closed (at the end of the file).
#include "engine/solve/forward_dynamics.hpp"
#include "engine/solve/frequency_map.hpp"
#include "engine/solve/modes.hpp"
#include "engine/solve/plant.hpp"
#include "engine/solve/simulate.hpp"
#include "engine/solve/stiff_integrator.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/forces.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/losses.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/rnea.hpp"
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

namespace rs {
namespace {

Model sceneModel(const std::string& name, const LevelOverrides& levels = {}) {
  return compile(flatten(loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name), levels));
}

LevelOverrides everyModule(Level level) { return {{"", level}, {"base", level}, {"wrist", level}}; }

/// A random closed state: independent coordinates near q_init, rates and accelerations of order 1.
struct RandomState {
  VecX q, qd, qdd_u;
};

/// τ_u = Γ̃ᵀ (M q̈ + h − Q) from closedChainInverseDynamics at a random state, then forward
/// dynamics of τ_u: q̈_u must come back.
double worstInversionError(const Model& model, int states, unsigned seed) {
  const Model m = withDeterminingCoordinates(model);
  ForwardDynamics fd(m);
  Data inverse_data(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  const int nu = static_cast<int>(m.independent.size());
  for (int s = 0; s < states; ++s) {
    VecX q = m.q_init, qd = VecX::Zero(m.nq), qdd = VecX::Zero(m.nq), qdd_u(nu);
    for (int c = 0; c < nu; ++c) {
      q[m.independent[c]] += 0.3 * u(rng);
      qd[m.independent[c]] = u(rng);
      qdd_u[c] = 2.0 * u(rng);
    }
    fd.closeLoops(q, qd);
    // complete q̈ = Γ̃ q̈_u + γ̃ for the inverse dynamics
    if (m.nc > 0) {
      loopVelocityMap(m, inverse_data, q);
      loopAccelerationBias(m, inverse_data, q, qd);
      for (int c = 0; c < nu; ++c) qdd[m.independent[c]] = qdd_u[c];
      const VecX v = inverse_data.gamma * qdd_u + inverse_data.gamma_bias;
      for (size_t r = 0; r < m.dependent.size(); ++r) qdd[m.dependent[r]] = v[r];
    } else {
      for (int c = 0; c < nu; ++c) qdd[m.independent[c]] = qdd_u[c];
    }
    // The inverse dynamics as DynamicsSampler forms it: springs' wrenches in the RNEA, the
    // torsional springs' and friction's generalized forces Q taken off, then d'Alembert.
    std::vector<Vec6> f_ext(m.nlinks, Vec6::Zero());
    VecX q_force = VecX::Zero(m.nq), tau_u;
    springDamperForces(m, inverse_data, q, qd, f_ext, q_force);
    addFrictionForces(m, qd, q_force);
    if (m.nc > 0) loopVelocityMap(m, inverse_data, q);
    rnea(m, inverse_data, q, qd, qdd, &f_ext);
    inverse_data.tau -= q_force;
    projectTreeForces(m, inverse_data, tau_u);
    VecX qdd_back(m.nq);
    fd.accelerations(q, qd, tau_u, nullptr, qdd_back);
    double err = 0.0;
    for (int c = 0; c < nu; ++c) err = std::max(err, std::abs(qdd_back[m.independent[c]] - qdd_u[c]));
    worst = std::max(worst, err / std::max(1.0, qdd_u.cwiseAbs().maxCoeff()));
  }
  return worst;
}

TEST(ForwardDynamics, InvertsTheInverseDynamicsOfThePumaAtAThousandStates) {
  const Model puma = sceneModel("puma560.yaml");
  ASSERT_TRUE(ForwardDynamics(puma).articulatedBody());  // a tree: the articulated-body algorithm
  EXPECT_LT(worstInversionError(puma, 1000, 1), 1e-10);
}

TEST(ForwardDynamics, TheArticulatedBodyAlgorithmSolvesTheMassMatrixEquationOfTheLoadedHr120) {
  // HR120 high level (a tree) carrying its rated 120 kg payload: q̈ by the articulated-body
  // algorithm against q̈ = M⁻¹ (τ − h), M by the composite rigid bodies and h by the RNEA, at
  // 200 random states and torques.
  const Model m = sceneModel("hr120.yaml", everyModule(Level::High));
  ForwardDynamics fd(m);
  ASSERT_TRUE(fd.articulatedBody());
  ASSERT_GE(m.findPayload("rated"), 0);
  fd.payload = m.findPayload("rated");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    VecX q(m.nq), qd(m.nq), tau(m.nq), qdd(m.nq);
    for (int i = 0; i < m.nq; ++i) {
      q[i] = m.q_init[i] + u(rng);
      qd[i] = 2.0 * u(rng);
      tau[i] = 1000.0 * u(rng);
    }
    fd.accelerations(q, qd, tau, nullptr, qdd);
    const VecX expected = fd.massMatrix().llt().solve(tau - fd.reducedBias());
    worst = std::max(worst, (qdd - expected).cwiseAbs().maxCoeff() / std::max(1.0, expected.cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(worst, 1e-10);
}

TEST(ForwardDynamics, InvertsTheInverseDynamicsOfTheHr120AtEveryLevel) {
  for (Level level : {Level::High, Level::Intermediate, Level::Low}) {
    SCOPED_TRACE(static_cast<int>(level));
    EXPECT_LT(worstInversionError(sceneModel("hr120.yaml", everyModule(level)), 200, 2), 1e-10);
  }
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

// One arm on a vertical axis (no gravity torque about it), driven at the intermediate level by a
// motor rotor through a 10:1 mesh: its reflected rotor inertia is N² J_m. Made elastic at the joint
// with stiffness k, it is two inertias on a torsional spring.
const char* kGearedArm = R"(
module: arm
ground: base
links:
  - name: base
    ports:
      - {name: m, xyz: [0.132, 0, 0]}
  - {name: rotor, role: transmission, host: base, mass: 1.0, com: [0, 0, 0], inertia: [0.001, 0.001, 0.001, 0, 0, 0],
     gear: {teeth: 12, module: 0.002}, motor: {rotor_inertia: 0.002}}
  - {name: arm, mass: 4.0, com: [0.5, 0, 0], inertia: [0.01, 0.1, 0.1, 0, 0, 0], gear: {teeth: 120, module: 0.002}}
joints:
  - {name: motor, type: revolute, role: transmission, host: base, actuation: motor, parent: base.m, child: rotor, axis: [0, 0, 1]}
  - {name: q, type: revolute, parent: base, child: arm, axis: [0, 0, 1], actuation: transmission}
meshes:
  - {name: mesh, type: spur, a: rotor, b: arm}
)";

/// The scene read from a file of the running test's own (CTest runs the tests of one file at once).
Scene sceneFromText(const std::string& text) {
  test::TempDir dir("rstation_forward_dynamics_");
  return loadScene(dir.write("arm.yaml", text));
}

Scene gearedArm() { return sceneFromText(kGearedArm); }

TEST(Plant, AnElasticJointThatIsNoActuatorOrAMeshThatIsNoGearLoopIsRefusedNamingIt) {
  const Model rigid = compile(flatten(gearedArm(), {{"", Level::Intermediate}}));
  PlantSpec joint;
  joint.joints.push_back({"nowhere", rigid.nq + 3, TorsionalCompliance{1e4}, -1.0});
  try {
    Plant plant(rigid, joint);
    FAIL() << "accepted an elastic joint that is no actuator";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'nowhere' is not an actuated coordinate"), std::string::npos) << e.what();
  }
  PlantSpec mesh;
  mesh.meshes.push_back({5, 1e4, 0.0});
  try {
    Plant plant(rigid, mesh);
    FAIL() << "accepted a gear loop the model does not have";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no gear loop 5"), std::string::npos) << e.what();
  }
}

TEST(Plant, TwoInertiasOnATorsionalSpringVibrateAtTheirClosedFormFrequency) {
  const Model rigid = compile(flatten(gearedArm(), {{"", Level::Intermediate}}));
  const int q = rigid.findCoordinate("q");
  ASSERT_GE(q, 0);
  const double k = 5.0e4;
  PlantSpec spec;
  spec.joints.push_back({"q", q, TorsionalCompliance{k}, -1.0});
  Plant plant(rigid, spec);
  // J1: the reflected rotor inertia the intermediate level lumps at q; J2: the arm about its axis.
  const double J1 = rigid.armature(q, q), J2 = 0.1 + 4.0 * 0.5 * 0.5;
  const ModalAnalysis free = modalAnalysis(plant, rigid.q_init, VecX::Zero(1), false);
  ASSERT_EQ(free.modes.size(), 2u);
  const double w = std::sqrt(k * (J1 + J2) / (J1 * J2));  // ω = √(k (J1 + J2) / (J1 J2))
  EXPECT_NEAR(free.modes[1].frequency, w / (2 * M_PI), 1e-9 * w);
  EXPECT_NEAR(free.modes[0].frequency, 0.0, 1e-3);
  // The motor held: the arm alone on the spring, ω = √(k / J2).
  const ModalAnalysis held = modalAnalysis(plant, rigid.q_init, VecX::Zero(1));
  ASSERT_EQ(held.modes.size(), 1u);
  EXPECT_NEAR(held.modes[0].frequency, std::sqrt(k / J2) / (2 * M_PI), 1e-9 * w);
}

}  // namespace
}  // namespace rs

// ---------------------------------------------------------------------------------------------
// Independent references: the links' own kinetic energy, more scenes and levels, energy
// conservation, the loops along a free run, the elastic HR120 axis, a link on an elastic reducer.
// ---------------------------------------------------------------------------------------------
#include "engine/design/catalog.hpp"

#include <iostream>

namespace rs {
namespace {

/// Every module of scenes/NAME at `level`.
Model sceneAtLevel(const std::string& name, Level level) {
  const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/" + name);
  LevelOverrides all;
  for (const FlatModule& m : flatten(scene).modules) all[m.path] = level;
  return compile(flatten(scene, all));
}

/// T = Σ_k ½ V_kᵀ J_k⁰ V_k + ½ q̇ᵀ A q̇: V_k the link's twist in the ground frame (forwardVelocity),
/// J_k⁰ = Ad_{T_0k⁻¹}ᵀ J_k Ad_{T_0k⁻¹} its inertia carried to the ground frame, A the armature.
double kineticEnergyOfTheLinks(const Model& m, Data& d, const VecX& q, const VecX& qd, bool with_armature = true) {
  forwardVelocity(m, d, q, qd);
  double T = 0.0;
  for (int k = 1; k < m.nlinks; ++k) {
    const Mat6 J0 = transformInertia(d.link_pose[k], m.link_inertia[k]);
    T += 0.5 * d.link_twist[k].dot(J0 * d.link_twist[k]);
  }
  if (with_armature && m.armature.size() > 0) T += 0.5 * qd.dot(m.armature * qd);
  return T;
}

/// Σ_r ½ I_r ω_r² over the rigid model's reflected rotors, each spinning at ω_r = Σ_n h_n ṡ_n,
/// ṡ_n the motor side's rate θ̇ where q_n is the rotor's own drive's joint and that joint is
/// elastic, q̇_n otherwise: the rotor turns with its motor, the rest of its motion with the links.
double rotorKineticEnergy(const Model& rigid, const Plant& plant, const VecX& qd, const VecX& yd) {
  double T = 0.0;
  for (const ReflectedRotor& r : rigid.reflected_rotors) {
    double w = 0.0;
    for (size_t n = 0; n < r.q.size(); ++n) {
      double rate = qd[r.q[n]];
      for (int e = 0; e < plant.ne; ++e)
        if (r.q[n] == r.joint && plant.joints[e].q == r.joint) rate = yd[plant.nu + e];
      w += r.h[n] * rate;
    }
    T += 0.5 * r.inertia * w * w;
  }
  return T;
}

/// V_g = −Σ_k m_k g·c_k: c_k = T_0k r_k, r_k = vee(J_k[0:3, 3:6]) / m_k from J = [.., m[r]; m[r]ᵀ, m 1].
/// Needs data.link_pose at q.
double gravityPotential(const Model& m, const Data& d) {
  double V = 0.0;
  for (int k = 1; k < m.nlinks; ++k) {
    const double mass = m.link_inertia[k](5, 5);
    if (mass <= 0.0) continue;
    const Vec3 r = vee(m.link_inertia[k].block<3, 3>(0, 3)) / mass;
    V -= mass * m.gravity.dot(d.link_pose[k].R * r + d.link_pose[k].p);
  }
  return V;
}

/// A closed random state of `fd`'s model: independent coordinates q_init ± 0.3, rates ± 1.
void randomClosedState(ForwardDynamics& fd, std::mt19937& rng, VecX& q, VecX& qd) {
  const Model& m = fd.model;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q = m.q_init;
  qd = VecX::Zero(m.nq);
  for (int i : m.independent) {
    q[i] += 0.3 * u(rng);
    qd[i] = u(rng);
  }
  fd.closeLoops(q, qd);
}

struct MassMatrixCheck {
  double energy = 0.0;     ///< worst |½ q̇ᵀ M q̇ − Σ ½ VᵀJV| / Σ ½ VᵀJV
  double asymmetry = 0.0;  ///< worst max|M − Mᵀ| / max|M|
  double least_eigenvalue = 1e300;  ///< smallest eigenvalue of M on the tree coordinates, over max|M|
};

MassMatrixCheck checkMassMatrix(const Model& model, int states, unsigned seed) {
  const Model m = withDeterminingCoordinates(model);
  ForwardDynamics fd(m);
  Data data(m);
  std::mt19937 rng(seed);
  std::vector<int> tree;  // cut joints' coordinates have zero rows and columns
  for (int i = 0; i < m.nq; ++i)
    if (m.q_link[i] >= 0) tree.push_back(i);
  MassMatrixCheck out;
  MatX M;
  VecX q, qd;
  for (int s = 0; s < states; ++s) {
    randomClosedState(fd, rng, q, qd);
    massMatrix(m, data, q, M);
    const double scale = M.cwiseAbs().maxCoeff();
    out.asymmetry = std::max(out.asymmetry, (M - M.transpose()).cwiseAbs().maxCoeff() / scale);
    MatX Mt(tree.size(), tree.size());
    for (size_t r = 0; r < tree.size(); ++r)
      for (size_t c = 0; c < tree.size(); ++c) Mt(r, c) = M(tree[r], tree[c]);
    Eigen::SelfAdjointEigenSolver<MatX> eig(0.5 * (Mt + Mt.transpose()), Eigen::EigenvaluesOnly);
    out.least_eigenvalue = std::min(out.least_eigenvalue, eig.eigenvalues()[0] / scale);
    const double T_links = kineticEnergyOfTheLinks(m, data, q, qd);
    out.energy = std::max(out.energy, std::abs(0.5 * qd.dot(M * qd) - T_links) / T_links);
  }
  return out;
}

TEST(MassMatrix, IsSymmetricPositiveDefiniteAndGivesTheLinksOwnKineticEnergy) {
  for (const auto& [name, level] : {std::pair{"puma560.yaml", Level::High}, std::pair{"hr120.yaml", Level::Low}}) {
    SCOPED_TRACE(name);
    const MassMatrixCheck c = checkMassMatrix(sceneAtLevel(name, level), 500, 3);
    std::cout << "[ mass matrix ] " << name << " " << toString(level) << ": kinetic energy " << c.energy
              << ", asymmetry " << c.asymmetry << ", least eigenvalue / max|M| " << c.least_eigenvalue << "\n";
    EXPECT_LT(c.energy, 1e-10);
    EXPECT_LT(c.asymmetry, 1e-14);
    EXPECT_GT(c.least_eigenvalue, 0.0);
  }
}

TEST(ForwardDynamics, InvertsTheInverseDynamicsOfTheLoopAndGearScenesAtEveryLevel) {
  for (const char* name : {"fourbar.yaml", "parallelogram_arm.yaml", "planetary.yaml", "gearbox.yaml",
                           "bendix_wrist.yaml", "three_axis_wrist.yaml"})
    for (Level level : {Level::High, Level::Intermediate, Level::Low}) {
      SCOPED_TRACE(std::string(name) + " " + toString(level));
      const double e = worstInversionError(sceneAtLevel(name, level), 200, 4);
      std::cout << "[ forward∘inverse ] " << name << " " << toString(level) << ": " << e << "\n";
      EXPECT_LT(e, 1e-10);
    }
}

TEST(ForwardDynamics, InvertsTheInverseDynamicsOfTheHr120WithMixedLevels) {
  const LevelOverrides base_low{{"", Level::High}, {"base", Level::Low}, {"wrist", Level::High}};
  const LevelOverrides wrist_low{{"", Level::High}, {"base", Level::High}, {"wrist", Level::Low}};
  const double a = worstInversionError(sceneModel("hr120.yaml", base_low), 200, 5);
  const double b = worstInversionError(sceneModel("hr120.yaml", wrist_low), 200, 6);
  std::cout << "[ forward∘inverse ] hr120 base low, wrist high: " << a << "; base high, wrist low: " << b << "\n";
  EXPECT_LT(a, 1e-10);
  EXPECT_LT(b, 1e-10);
}

/// The model without friction and with its springs undamped: a conservative system.
Model conservative(Model m) {
  for (Friction& f : m.q_friction) f = Friction{};
  m.reflected_friction.clear();
  for (SpringDamper& s : m.springs) s.damping = 0.0;
  return m;
}

/// One classical Runge–Kutta step of the plant at zero actuator torques:
/// k1 = f(y), k2 = f(y + h/2 k1), k3 = f(y + h/2 k2), k4 = f(y + h k3), y += h/6 (k1 + 2k2 + 2k3 + k4).
void rk4Step(Plant& plant, const VecX& tau, double h, VecX& y, VecX& yd, VecX& q, VecX& qd) {
  VecX a1, a2, a3, a4;
  plant.accelerations(y, yd, tau, q, qd, a1);
  const VecX v2 = yd + 0.5 * h * a1;
  plant.accelerations(y + 0.5 * h * yd, v2, tau, q, qd, a2);
  const VecX v3 = yd + 0.5 * h * a2;
  plant.accelerations(y + 0.5 * h * v2, v3, tau, q, qd, a3);
  const VecX v4 = yd + h * a3;
  plant.accelerations(y + h * v3, v4, tau, q, qd, a4);
  y += (h / 6.0) * (yd + 2.0 * v2 + 2.0 * v3 + v4);
  yd += (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
}

struct EnergyRun {
  double drift = 0.0;        ///< max_t |E(t) − E(0)| / max_t T(t)
  double peak_kinetic = 0.0; ///< max_t T(t) [J]
  double peak_elastic = 0.0; ///< max_t of the elastic elements' energy [J]
};

/// E = T + V_g + V_springs + V_elastic along a free run (zero torques) from rest at q_init,
/// T and V_g from the links (kineticEnergyOfTheLinks, gravityPotential) and the rotors'
/// spin (rotorKineticEnergy), not from the plant's mass matrix.
EnergyRun energyAlongAFreeRun(const Model& rigid, const PlantSpec& spec, double h, int steps) {
  Plant plant(rigid, spec);
  const Model& m = plant.model;
  Data data(m);
  VecX q = m.q_init, qd = VecX::Zero(m.nq);
  VecX y = plant.stateOf(q), yd = VecX::Zero(plant.ny());
  const VecX tau = VecX::Zero(rigid.independent.size());
  auto energy = [&](EnergyRun& run) {
    plant.coordinates(y, yd, q, qd);
    double T = kineticEnergyOfTheLinks(m, data, q, qd, false) + rotorKineticEnergy(rigid, plant, qd, yd);
    const double V_g = gravityPotential(m, data), V_e = plant.elasticEnergy(q, y);
    run.peak_kinetic = std::max(run.peak_kinetic, T);
    run.peak_elastic = std::max(run.peak_elastic, V_e);
    return T + V_g + springEnergy(m, data, q) + V_e;
  };
  EnergyRun run;
  const double E0 = energy(run);
  std::vector<double> E(steps);
  for (int n = 0; n < steps; ++n) {
    rk4Step(plant, tau, h, y, yd, q, qd);
    E[n] = energy(run);
  }
  for (double e : E) run.drift = std::max(run.drift, std::abs(e - E0) / run.peak_kinetic);
  return run;
}

TEST(ForwardDynamics, ConservesTheEnergyOfTheFreePumaOverTenSecondsWithRk4) {
  // RK4 (our own loop over Plant::accelerations), h = 1 ms, 10,000 steps, zero torques.
  const EnergyRun run = energyAlongAFreeRun(conservative(sceneAtLevel("puma560.yaml", Level::High)), {}, 1e-3, 10000);
  std::cout << "[ energy ] PUMA high, RK4 h = 1 ms, 10 s: drift / peak T " << run.drift << ", peak T "
            << run.peak_kinetic << " J\n";
  EXPECT_LT(run.drift, 1e-6);
}

TEST(ForwardDynamics, ConservesTheEnergyOfTheElasticHr120OverTenSecondsWithRk4) {
  // Intermediate level, the reducers of S, L and U elastic (k1 = 1e6 N·m/rad, undamped), the
  // motor sides free: RK4, h = 0.5 ms, 20,000 steps, zero torques.
  const Model rigid = conservative(sceneAtLevel("hr120.yaml", Level::Intermediate));
  ASSERT_EQ(rigid.reflected_rotors.size(), 6u);  // every reflected inertia is a rotor's
  PlantSpec spec;
  for (const char* j : {"base/S", "base/L", "base/U"}) spec.joints.push_back({j, rigid.findCoordinate(j), {1e6}, -1.0});
  const EnergyRun run = energyAlongAFreeRun(rigid, spec, 5e-4, 20000);
  std::cout << "[ energy ] HR120 intermediate, S L U elastic, RK4 h = 0.5 ms, 10 s: drift / peak T " << run.drift
            << ", peak T " << run.peak_kinetic << " J, peak elastic " << run.peak_elastic << " J\n";
  EXPECT_LT(run.drift, 1e-6);
  EXPECT_GT(run.peak_elastic, 0.0);
}

TEST(Plant, ElasticReducersMovingWithTheirJointsKeepTheRigidModelsKineticEnergy) {
  // HR120 intermediate, S, L and U elastic: with every motor side turning with its joint
  // (θ̇ = q̇), ½ ẏᵀ M_y ẏ of the plant equals ½ q̇ᵀ M q̇ of the rigid model, whose armature the
  // formatter sums from the rotors: the split into link side, motor sides and their coupling
  // loses and doubles no rotor inertia. The U rotor turns with q_L + q_U (parallelogram), so it
  // couples q_L to the U motor side.
  const Model rigid = sceneAtLevel("hr120.yaml", Level::Intermediate);
  PlantSpec spec;
  for (const char* j : {"base/S", "base/L", "base/U"}) spec.joints.push_back({j, rigid.findCoordinate(j), {1e6}, -1.0});
  Plant plant(rigid, spec);
  ForwardDynamics fd(rigid);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> rate(-1.0, 1.0);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    VecX q = rigid.q_init, qd(rigid.nq), qdd(rigid.nq);
    for (int i = 0; i < rigid.nq; ++i) qd[i] = rate(rng);
    fd.accelerations(q, qd, VecX::Zero(rigid.independent.size()), nullptr, qdd);
    const double T_rigid = fd.kineticEnergy(qd);
    VecX y = plant.stateOf(q), yd(plant.ny()), ydd(plant.ny());
    for (int c = 0; c < plant.nu; ++c) yd[c] = qd[plant.model.independent[c]];
    for (int e = 0; e < plant.ne; ++e) yd[plant.nu + e] = qd[plant.joints[e].q];
    VecX qp = q, qdp = qd;
    plant.accelerations(y, yd, VecX::Zero(rigid.independent.size()), qp, qdp, ydd);
    const double T_plant = 0.5 * yd.dot(plant.massMatrix() * yd);
    worst = std::max(worst, std::abs(T_plant - T_rigid) / T_rigid);
  }
  EXPECT_LT(worst, 1e-12);
  const int L = rigid.findCoordinate("base/L");
  EXPECT_GT(std::abs(plant.cross_inertia(L, 2)), 1.0);  // the U rotor's share on q_L and θ_U [kg·m²]
}

TEST(Plant, TheLowerArmOnItsElasticReducerCarriesTheUpperArmsRotorThatTurnsWithIt) {
  // HR120 intermediate, L alone elastic, motors held: one free coordinate, q_L, whose inertia is
  // the rigid model's M_LL less the L rotor's own N²I (which turns with the held motor side).
  // The U rotor turns with q_L + q_U, so its share stays on q_L.
  const Model rigid = sceneAtLevel("hr120.yaml", Level::Intermediate);
  const int L = rigid.findCoordinate("base/L");
  PlantSpec spec;
  spec.joints.push_back({"base/L", L, {1e6}, -1.0});
  Plant plant(rigid, spec);
  ForwardDynamics fd(rigid);
  VecX qdd(rigid.nq);
  fd.accelerations(rigid.q_init, VecX::Zero(rigid.nq), VecX::Zero(rigid.independent.size()), nullptr, qdd);
  double own = -1.0;
  for (const ReflectedRotor& r : rigid.reflected_rotors)
    if (r.joint == L)
      for (size_t n = 0; n < r.q.size(); ++n)
        if (r.q[n] == L) own = r.inertia * r.h[n] * r.h[n];
  ASSERT_GT(own, 0.0);
  Data data(rigid);
  rnea(rigid, data, rigid.q_init, VecX::Zero(rigid.nq), VecX::Zero(rigid.nq));
  VecX hold(rigid.independent.size());
  for (size_t r = 0; r < rigid.independent.size(); ++r) hold[r] = data.tau[rigid.independent[r]];
  const ModalAnalysis modal = modalAnalysis(plant, rigid.q_init, hold);
  ASSERT_EQ(modal.free.size(), 1u);
  EXPECT_NEAR(modal.mass(0, 0), fd.massMatrix()(L, L) - own, 1e-9 * fd.massMatrix()(L, L));
  EXPECT_GT(fd.massMatrix()(L, L) - own, fd.massMatrix()(L, L) - rigid.armature(L, L) + 1.0);  // more than the links alone
}

}  // namespace
}  // namespace rs

namespace rs {
namespace {

TEST(ForwardDynamics, KeepsTheParallelogramClosedAlongATenSecondFreeRun) {
  // scenes/parallelogram_arm.yaml at the low level (crank, rod and the loop present), zero
  // torques, RK4 at h = 1 ms for 10,000 steps. Gravity is switched off on the copy: under gravity
  // the free arm hangs with the lower and upper arm parallel, where the parallelogram folds flat
  // (a singular configuration, q_e = ±90°), and Newton may leave the parallelogram there for the
  // crossed branch; free of gravity it turns with the rates it starts with (shoulder and crank
  // 0.6 rad/s), the elbow passing ±90° too. Checked with a Data of its own after every step: the
  // loop residual (loopResidual), the velocity constraint |Φ_q q̇|, and the scene's closed form of
  // the parallelogram branch, q_K = −q_e and q_R = q_e (scenes/parallelogram_arm.yaml).
  Model rigid = conservative(sceneAtLevel("parallelogram_arm.yaml", Level::Low));
  rigid.gravity.setZero();
  ASSERT_EQ(rigid.ncut, 1);
  Plant plant(rigid, {});
  const Model& m = plant.model;
  Data check(m);
  VecX q = m.q_init, qd = VecX::Zero(m.nq), y = plant.stateOf(q), yd = VecX::Zero(plant.ny());
  const int shoulder = m.findCoordinate("shoulder"), crank = m.findCoordinate("crank"), elbow = m.findCoordinate("elbow");
  const int rod_K = m.findCoordinate("rod_K"), rod_R = m.findCoordinate("rod_R");
  ASSERT_GE(rod_K, 0);
  ASSERT_GE(rod_R, 0);
  ASSERT_GE(shoulder, 0);
  ASSERT_GE(crank, 0);
  for (int c = 0; c < plant.nu; ++c) {
    if (m.independent[c] == shoulder) yd[c] = 0.6;
    if (m.independent[c] == crank) yd[c] = 0.6;
  }
  const VecX tau = VecX::Zero(rigid.independent.size());
  double worst = 0.0, worst_rate = 0.0, elbow_travel = 0.0, branch = 0.0;
  auto wrapped = [](double a) { return std::remainder(a, 2 * M_PI); };
  const double elbow0 = q[elbow];
  for (int n = 0; n < 10000; ++n) {
    rk4Step(plant, tau, 1e-3, y, yd, q, qd);
    plant.coordinates(y, yd, q, qd);
    worst = std::max(worst, loopResidual(m, check, q));
    loopJacobian(m, check, q);
    worst_rate = std::max(worst_rate, (check.constraint_jacobian * qd).cwiseAbs().maxCoeff() / qd.cwiseAbs().maxCoeff());
    elbow_travel = std::max(elbow_travel, std::abs(q[elbow] - elbow0));
    branch = std::max({branch, std::abs(wrapped(q[rod_K] + q[elbow])), std::abs(wrapped(q[rod_R] - q[elbow]))});
  }
  std::cout << "[ loops ] parallelogram arm, 10 s free run: worst loop residual " << worst << ", |Φ_q q̇| / |q̇| "
            << worst_rate << ", off the parallelogram branch " << branch << " rad, elbow travel " << elbow_travel
            << " rad, shoulder at " << q[shoulder] << " rad\n";
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worst_rate, 1e-9);
  EXPECT_LT(branch, 1e-9);
}

/// ÿ of a plant with every actuator held still (a locked servo: each actuator's torque is what
/// makes its own acceleration zero): ÿ is affine in the torques, ÿ(τ) = ÿ(0) + B τ, so B's
/// columns come from unit torques and the holding torques solve B_hh τ = −ÿ_h(0).
void heldAccelerations(Plant& plant, const VecX& y, const VecX& yd, VecX& q, VecX& qd, VecX& ydd) {
  const int na = static_cast<int>(plant.actuator.size());
  VecX tau = VecX::Zero(na), a0, ar;
  plant.accelerations(y, yd, tau, q, qd, a0);
  MatX B(plant.ny(), na), Bhh(na, na);
  for (int r = 0; r < na; ++r) {
    tau.setZero();
    tau[r] = 1.0;
    plant.accelerations(y, yd, tau, q, qd, ar);
    B.col(r) = ar - a0;
  }
  VecX a0h(na);
  for (int i = 0; i < na; ++i) {
    Bhh.row(i) = B.row(plant.actuator[i]);
    a0h[i] = a0[plant.actuator[i]];
  }
  ydd = a0 + B * Bhh.partialPivLu().solve(-a0h);
}

TEST(Plant, TheElasticHr120LowerArmRingsAtTheFrequencyOfItsModalAnalysis) {
  // The L axis's reducer, from the catalogue: Nabtesco RV-700N i=142.44, K = 2600 N·m/arcmin
  // (Nabtesco RV N catalogue RVN_E0102, p. 38, as assets/catalog/reducers.yaml gives it), so
  // K = 2600 · 60 · 180/π N·m/rad.
  const Reducer* rv = defaultCatalog().findReducer("Nabtesco RV-700N i=142.44");
  ASSERT_NE(rv, nullptr);
  const double K = 2600.0 * 60.0 * 180.0 / M_PI;
  ASSERT_NEAR(rv->stiffness.k1, K, 1e-9 * K);
  const Model rigid = conservative(sceneAtLevel("hr120.yaml", Level::Intermediate));
  const int L = rigid.findCoordinate("base/L");
  const PiecewiseStiffness& s = rv->stiffness;
  PlantSpec spec;
  spec.joints.push_back({"base/L", L, TorsionalCompliance{s.k1, s.k2, s.k3, s.t1, s.t2, 0.0}, -1.0});
  Plant plant(rigid, spec);
  // The pick motion's start pose (the scene's initial pose), its actuators holding it.
  const VecX q0 = rigid.q_init;
  Data data(rigid);
  rnea(rigid, data, q0, VecX::Zero(rigid.nq), VecX::Zero(rigid.nq));
  VecX hold(rigid.independent.size());
  for (size_t r = 0; r < rigid.independent.size(); ++r) hold[r] = data.tau[rigid.independent[r]];
  const ModalAnalysis modal = modalAnalysis(plant, q0, hold);
  ASSERT_EQ(modal.modes.size(), 1u);  // the lower arm on its reducer, every motor held
  const double f = modal.modes[0].frequency;
  // Released undeflected (θ = q) with every actuator held: the lower arm rings about its
  // deflected rest. 20 periods by RK4 at 200 steps a period; frequency from the zero crossings
  // of its rate (linearly interpolated), (n − 1) half periods between the first and the last.
  const int free = modal.free[0];
  VecX q = q0, qd = VecX::Zero(rigid.nq), y = plant.stateOf(q0), yd = VecX::Zero(plant.ny());
  const double h = 1.0 / (200.0 * f);
  VecX a1, a2, a3, a4;
  std::vector<double> crossings;
  double amplitude = 0.0;
  for (int n = 0; n < 4000; ++n) {
    const double v_before = yd[free];
    heldAccelerations(plant, y, yd, q, qd, a1);
    const VecX v2 = yd + 0.5 * h * a1;
    heldAccelerations(plant, y + 0.5 * h * yd, v2, q, qd, a2);
    const VecX v3 = yd + 0.5 * h * a2;
    heldAccelerations(plant, y + 0.5 * h * v2, v3, q, qd, a3);
    const VecX v4 = yd + h * a3;
    heldAccelerations(plant, y + h * v3, v4, q, qd, a4);
    y += (h / 6.0) * (yd + 2.0 * v2 + 2.0 * v3 + v4);
    yd += (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    amplitude = std::max(amplitude, std::abs(y[free] - q0[L]));
    if (n > 0 && (v_before < 0.0) != (yd[free] < 0.0))
      crossings.push_back(h * (n + v_before / (v_before - yd[free])));
  }
  ASSERT_GE(crossings.size(), 30u);
  const double f_run = (crossings.size() - 1) / (2.0 * (crossings.back() - crossings.front()));
  const double J = modal.mass(0, 0);
  std::cout << "[ elastic L ] RV-700N K = " << rv->stiffness.k1 << " N·m/rad, link side " << J
            << " kg·m²: modal " << f << " Hz, step response " << f_run << " Hz (" << crossings.size()
            << " crossings, swing " << amplitude << " rad), √(K/J)/2π " << std::sqrt(K / J) / (2 * M_PI) << " Hz\n";
  EXPECT_NEAR(f_run, f, 0.01 * f);
}

// The same arm with its axes horizontal (y), so that gravity swings it: the arm's centre of mass
// at d = 0.5 m along its x axis turns as R_y(q) x̂ = (cos q, 0, −sin q), so V = −m g d sin q and
// the gravity stiffness is V'' = m g d sin q = m g d cos φ, φ = q − π/2 its angle from hanging
// straight down.
Scene horizontalGearedArm() {
  std::string text = kGearedArm;
  const std::string vertical = "axis: [0, 0, 1]", horizontal = "axis: [0, 1, 0]";
  for (size_t at = text.find(vertical); at != std::string::npos; at = text.find(vertical, at))
    text.replace(at, vertical.size(), horizontal);
  return sceneFromText(text);
}

TEST(Plant, ALinkOnAnElasticReducerUnderGravityVibratesAtItsClosedFormFrequency) {
  const Model rigid = compile(flatten(horizontalGearedArm(), {{"", Level::Intermediate}}));
  const int q = rigid.findCoordinate("q");
  ASSERT_GE(q, 0);
  const double k = 50.0, m = 4.0, d = 0.5, g = 9.81, J = 0.1 + m * d * d;  // J = I_yy + m d² about the axis
  PlantSpec spec;
  spec.joints.push_back({"q", q, TorsionalCompliance{k}, -1.0});
  Plant plant(rigid, spec);
  for (double phi : {0.0, 0.6, -1.1}) {
    VecX q0 = rigid.q_init;
    q0[q] = M_PI / 2 + phi;
    const VecX hold = VecX::Constant(1, -m * g * d * std::cos(q0[q]));  // τ = −τ_g = ∂V/∂q
    const ModalAnalysis held = modalAnalysis(plant, q0, hold);
    ASSERT_EQ(held.modes.size(), 1u);
    const double f = std::sqrt((k + m * g * d * std::cos(phi)) / J) / (2 * M_PI);  // ω² = (k + m g d cos φ)/J
    std::cout << "[ geared arm ] φ = " << phi << ": modal " << held.modes[0].frequency << " Hz, closed form " << f
              << " Hz, relative " << held.modes[0].frequency / f - 1 << "\n";
    EXPECT_NEAR(held.modes[0].frequency, f, 1e-6 * f);
  }
}

}  // namespace
}  // namespace rs

// The stiff integrator (engine/solve/stiff_integrator.hpp, CVODE's BDF) and simulate() with it:
// two inertias on a stiff damped spring against the closed-form damped oscillation; the
// parallelogram arm on a stiff elastic shoulder against RK4 at a fine step, with far fewer
// evaluations than RK4 at the step its stability needs, and the parallelogram closed throughout.
namespace rs {
namespace {

// One arm on a vertical axis (no gravity torque about it) driven by a motor rotor through a
// 10:1 mesh: at the intermediate level the rotor's inertia is reflected onto the arm's joint,
// N² (J_m + I_zz).
const char* kBdfToolArm = R"(
module: arm
ground: base
links:
  - name: base
    ports:
      - {name: m, xyz: [0.132, 0, 0]}
  - {name: rotor, role: transmission, host: base, mass: 1.0, com: [0, 0, 0], inertia: [0.001, 0.001, 0.001, 0, 0, 0],
     gear: {teeth: 12, module: 0.002}, motor: {rotor_inertia: 0.002}}
  - {name: arm, mass: 4.0, com: [0.5, 0, 0], inertia: [0.01, 0.1, 0.1, 0, 0, 0], gear: {teeth: 120, module: 0.002}}
joints:
  - {name: motor, type: revolute, role: transmission, host: base, actuation: motor, parent: base.m, child: rotor, axis: [0, 0, 1]}
  - {name: q, type: revolute, parent: base, child: arm, axis: [0, 0, 1], actuation: transmission}
meshes:
  - {name: mesh, type: spur, a: rotor, b: arm}
)";

TEST(BdfIntegrator, TwoInertiasOnAStiffDampedSpringFollowTheClosedFormDampedOscillation) {
  test::TempDir dir("rstation_bdf_");
  const Model rigid = compile(flatten(loadScene(dir.write("arm.yaml", kBdfToolArm)), {{"", Level::Intermediate}}));
  const int q = rigid.findCoordinate("q");
  ASSERT_GE(q, 0);
  // J1: the motor side, the reflected rotor inertia; J2: the arm about its axis, I_zz + m d².
  const double J1 = rigid.armature(q, q), J2 = 0.1 + 4.0 * 0.5 * 0.5;
  // δ = θ − q obeys μ δ̈ = −k δ − c δ̇, μ = J1 J2 / (J1 + J2): ω0 = √(k/μ), c = 2 ζ √(k μ).
  const double k = 2e6, zeta = 0.02, mu = J1 * J2 / (J1 + J2), w0 = std::sqrt(k / mu);
  PlantSpec spec;
  spec.joints.push_back({"q", q, TorsionalCompliance{k, 0.0, 0.0, 0.0, 0.0, 2.0 * zeta * std::sqrt(k * mu)}, -1.0});
  Plant plant(rigid, spec);
  ASSERT_EQ(plant.ny(), 2);
  // Released at rest with the spring wound by δ0, no torque; closed form
  //   δ(t) = δ0 e^(−ζ ω0 t) (cos ω_d t + ζ ω0 / ω_d sin ω_d t),  ω_d = ω0 √(1 − ζ²),
  // and the momentum J1 θ̇ + J2 q̇ stays 0, so J1 θ + J2 q stays J1 δ0.
  const double d0 = 1e-3, wd = w0 * std::sqrt(1.0 - zeta * zeta);
  VecX qq = rigid.q_init, qd = VecX::Zero(rigid.nq), a(2);
  const VecX tau = VecX::Zero(rigid.independent.size());
  OdeRhs f = [&](double, const VecX& x, VecX& xdot) {
    plant.accelerations(x.head(2), x.tail(2), tau, qq, qd, a);
    xdot.resize(4);
    xdot << x.tail(2), a;
  };
  // 50 ms (27 cycles of the mode), restarted every 1 ms as simulate() does at each control
  // period: at 10 times simulate()'s default tolerances at 1 kHz (rtol 1e-8; atol 1e-9 on
  // positions, 1e-6 on rates), then at a tenth of them: the error follows the tolerance.
  // A frequency off by a relative ε puts δ off by about δ0 e^(−ζ ω0 t) ε ω0 t, 17 ε δ0 at 10 ms:
  // the bound 1e-3 δ0 catches ε = 1e-4.
  struct Case {
    double rtol, atol, bound;
  };
  for (const Case& c : {Case{1e-7, 1e-8, 1e-3 * d0}, Case{1e-9, 1e-10, 3e-5 * d0}}) {
    VecX atol(4);
    atol << c.atol, c.atol, 1e3 * c.atol, 1e3 * c.atol;
    BdfIntegrator bdf(4, f, c.rtol, atol);
    VecX x(4);
    x << 0.0, d0, 0.0, 0.0;
    double worst = 0.0, drift = 0.0;
    for (int n = 0; n < 50; ++n) {
      bdf.restart(n * 1e-3, x);
      bdf.advance((n + 1) * 1e-3, x);
      const double t = (n + 1) * 1e-3;
      const double exact = d0 * std::exp(-zeta * w0 * t) * (std::cos(wd * t) + zeta * w0 / wd * std::sin(wd * t));
      worst = std::max(worst, std::abs((x[1] - x[0]) - exact));
      drift = std::max(drift, std::abs(J1 * x[1] + J2 * x[0] - J1 * d0));
    }
    std::cout << "[ bdf ] two inertias, k " << k << " N·m/rad (" << w0 / (2 * M_PI) << " Hz, ζ " << zeta << "), rtol "
              << c.rtol << ", atol " << c.atol << ", 50 ms: |δ − δ_exact| ≤ " << worst << " rad (" << worst / d0
              << " δ0), momentum drift " << drift << "; " << bdf.steps() << " steps, " << bdf.evaluations()
              << " evaluations, " << bdf.jacobians() << " Jacobians\n";
    EXPECT_LT(worst, c.bound) << "rtol " << c.rtol;
    EXPECT_LT(drift, 1e-12) << "rtol " << c.rtol;
  }
}

/// The parallelogram arm at the low level (crank, rod and the loop present) with its shoulder on
/// a stiff elastic drive: K = 1e9 N·m/rad (as stiff as a gear mesh, not a reducer), a motor side
/// of 0.5 kg·m² (a rotor of 1e-4 kg·m² behind a 70:1 reducer), damping ratio 0.05 of the
/// motor-held mode: a mode at 7.5 kHz, against a 10 Hz PD at 1 kHz. The crank is rigid. Plain
/// PD (no feed-forward), so that the tool lags the reference by about a millimetre.
struct StiffParallelogram {
  Scene scene;
  Model rigid;
  PlantSpec spec;
  Motion motion;
  int tool = -1;
  StiffParallelogram() {
    scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/parallelogram_arm.yaml");
    rigid = compile(flatten(scene, {{"", Level::Low}}));
    const int s = rigid.findCoordinate("shoulder");
    const double k = 1e9;
    const Model determined = withDeterminingCoordinates(rigid);
    ForwardDynamics fd(determined);
    VecX qdd(rigid.nq);
    fd.accelerations(rigid.q_init, VecX::Zero(rigid.nq), VecX::Zero(fd.model.independent.size()), nullptr, qdd);
    const int r = static_cast<int>(std::find(fd.model.independent.begin(), fd.model.independent.end(), s) -
                                   fd.model.independent.begin());
    const double J = fd.reducedMassMatrix()(r, r);  // the link side about the shoulder, the crank held
    spec.joints.push_back({"shoulder", s, TorsionalCompliance{k, 0.0, 0.0, 0.0, 0.0, 2.0 * 0.05 * std::sqrt(k * J)}, 0.5});
    // 0.25 s: shoulder +0.15 rad, elbow −0.2 rad from the initial pose, quintic.
    Eigen::VectorXd start(2), target(2);
    start << 0.2, 0.3;
    target << 0.35, 0.1;
    motion = Motion::fromSegments({"shoulder", "elbow"}, start, {{target, 0.25}});
    for (size_t f = 0; f < rigid.frame_name.size(); ++f)
      if (rigid.frame_name[f].find("tip") != std::string::npos) tool = static_cast<int>(f);
  }
  SimulationRun run(Integrator integrator, int substeps) const {
    SimulationOptions o;
    o.integrator = integrator;
    o.substeps = substeps;
    o.settle = 0.1;
    o.tool_frame = tool;
    o.controller = Controller::PD;
    Plant plant(rigid, spec);
    return simulate(rigid, plant, rigid, motion, o);
  }
};

TEST(Simulate, BdfFollowsFineRk4OnAStiffElasticShoulderWithFarFewerEvaluations) {
  // RK4 at the step simulate() gives it (h ω_max ≤ 1, 47 steps a period here: its stability
  // needs h ω_max < 2.8) and at half that step, the reference; BDF at its default tolerances.
  const StiffParallelogram arm;
  ASSERT_GE(arm.tool, 0);
  const SimulationRun rk4 = arm.run(Integrator::RK4, 0);
  const SimulationRun fine = arm.run(Integrator::RK4, 2 * rk4.substeps);
  const SimulationRun bdf = arm.run(Integrator::BDF, 0);
  ASSERT_EQ(bdf.t.size(), fine.t.size());
  double gap = 0.0, gap_rk4 = 0.0, peak = 0.0;
  for (size_t n = 0; n < bdf.t.size(); ++n) {
    gap = std::max(gap, (bdf.tool_position[n] - fine.tool_position[n]).norm());
    gap_rk4 = std::max(gap_rk4, (rk4.tool_position[n] - fine.tool_position[n]).norm());
    peak = std::max(peak, fine.tool_error[n]);
  }
  std::cout << "[ bdf ] stiff shoulder, " << bdf.t.size() - 1 << " periods: RK4 " << rk4.substeps << " steps a period, "
            << rk4.rhs_evaluations << " evaluations (" << rk4.seconds << " s), off the fine RK4 by " << gap_rk4
            << " m; BDF " << bdf.steps << " steps, " << bdf.rhs_evaluations << " evaluations, " << bdf.jacobians
            << " Jacobians (" << bdf.seconds << " s), off by " << gap << " m; peak tool error " << peak
            << " m; loop residual " << bdf.max_loop_residual << "\n";
  // The tool's path: BDF within 0.1 µm of the fine RK4 (15 nm measured) where the tool lags the
  // reference by 0.93 mm; RK4 at its own step within 1 nm. BDF at a third of RK4's evaluations
  // or fewer (3.8 times fewer measured: BDF's cost hardly depends on K, RK4's grows as √K).
  EXPECT_GT(peak, 5e-4);
  EXPECT_LT(gap, 1e-7);
  EXPECT_LT(gap_rk4, 1e-9);
  EXPECT_EQ(bdf.substeps, 0);
  EXPECT_GT(bdf.steps, 0);
  EXPECT_EQ(rk4.rhs_evaluations, 4L * rk4.steps);
  EXPECT_LT(3 * bdf.rhs_evaluations, rk4.rhs_evaluations);
}

TEST(Simulate, BdfKeepsTheParallelogramClosedOnAStiffElasticShoulder) {
  // The scene's closed form of its parallelogram branch, q_e = q_c − q_s (scenes/parallelogram_arm.yaml),
  // on every sample: the elbow from the loop, the crank (rigid: its motor position is q_c) and the
  // shoulder from the state.
  const StiffParallelogram arm;
  const SimulationRun bdf = arm.run(Integrator::BDF, 0);
  ASSERT_EQ(bdf.joints.size(), 2u);
  ASSERT_EQ(bdf.actuators.size(), 2u);
  const int elbow = bdf.joints[0] == "elbow" ? 0 : 1, shoulder = 1 - elbow;
  const int crank = bdf.actuators[0] == "crank" ? 0 : 1;
  ASSERT_EQ(bdf.joints[shoulder], "shoulder");
  ASSERT_EQ(bdf.actuators[crank], "crank");
  double off = 0.0;
  for (size_t n = 0; n < bdf.t.size(); ++n)
    off = std::max(off, std::abs(bdf.q[n][elbow] - (bdf.motor[n][crank] - bdf.q[n][shoulder])));
  std::cout << "[ bdf ] parallelogram: |q_e − (q_c − q_s)| ≤ " << off << " rad, loop residual " << bdf.max_loop_residual << "\n";
  EXPECT_LT(off, 1e-10);
  EXPECT_LT(bdf.max_loop_residual, 1e-10);
}

}  // namespace
}  // namespace rs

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
