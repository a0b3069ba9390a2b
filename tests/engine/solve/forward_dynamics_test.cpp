// Forward dynamics (engine/solve/forward_dynamics.hpp): it inverts the inverse dynamics at random
// states at every level, the HR120 included, mixed levels and the loop and gear scenes, by the
// articulated-body algorithm on trees (a branched one with a slide, a screw, springs and friction
// too); its mass matrix gives the kinetic energy the links' own twists and inertias give. Free
// runs by RK4 conserve the energy (PUMA; the HR120 with elastic joints) and keep the
// parallelogram closed. MuJoCo (mjcf_export_test) and KDL (urdf_export_test) check it too.
// Beside this file, in forward_dynamics_test/ (one executable): the plant (plant.cpp), the stiff
// integrator (stiff_integration.cpp), the frequency map (frequency_map.cpp).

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

TEST(ForwardDynamics, ANonFiniteInputIsRefusedNamingTheCoordinateNotPassedOnAsNaN) {
  // NaN or ±inf in q, q̇ or a force gives no q̈: an error naming what and whose, on the tree
  // (articulated bodies) and on a closed chain (the reduced system).
  for (const char* scene : {"puma560.yaml", "hr120.yaml"}) {
    const Model m = sceneAtLevel(scene, std::string(scene) == "hr120.yaml" ? Level::Low : Level::High);
    const Model determined = withDeterminingCoordinates(m);
    ForwardDynamics fd(determined);
    VecX q = determined.q_init, qd = VecX::Zero(determined.nq), qdd(determined.nq);
    fd.closeLoops(q, qd);
    VecX tau = VecX::Zero(determined.independent.size());
    tau[0] = std::numeric_limits<double>::infinity();
    try {
      fd.accelerations(q, qd, tau, nullptr, qdd);
      ADD_FAILURE() << scene << ": no error";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("the actuator force of '" + determined.q_name[determined.independent[0]] + "' is inf"),
                std::string::npos) << what;
    }
    tau[0] = 0.0;
    qd[determined.independent[0]] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(fd.accelerations(q, qd, tau, nullptr, qdd), std::runtime_error) << scene;
  }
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

/// A branched tree at the low level (its springs act): a revolute, a prismatic and a screw joint
/// in a row with a fixed tool at the end, and a revolute branch on an oblique axis; ports turned
/// every way; a linear spring-damper from the ground to the screw's link (link wrenches), a
/// torsional one on the branch; viscous and Coulomb friction on two joints.
const char* const kBranchedTreeWithSlides = R"(
module: slides
ground: base
level: low
links:
  - name: base
    ports:
      - {name: s, xyz: [0, 0, 0.3]}
      - {name: anchor, xyz: [0.2, 0.1, 0]}
  - name: L1
    mass: 3.0
    com: [0.05, 0.02, 0.1]
    inertia: [0.02, 0.03, 0.015, 0.001, -0.002, 0.0005]
    ports:
      - {name: slide, xyz: [0.1, 0, 0.2], rpy: [0.3, -0.2, 0.5]}
      - {name: side, xyz: [0, 0.1, 0.05], rpy: [1.0, 0, 0]}
  - name: L2
    mass: 2.0
    com: [0.1, -0.03, 0.02]
    inertia: [0.004, 0.01, 0.012, 0, 0.0008, 0]
    ports:
      - {name: nut, xyz: [0.05, 0, 0.1], rpy: [0, 0.4, 0]}
  - name: L3
    mass: 1.0
    com: [0.01, 0.04, 0.06]
    inertia: [0.003, 0.002, 0.004, 0.0002, 0, -0.0003]
    ports:
      - {name: tool, xyz: [0, 0, 0.15], rpy: [0.2, 0.1, -0.3]}
      - {name: pin, xyz: [0.05, 0.05, 0]}
  - {name: L4, mass: 0.5, com: [0.02, 0, 0.03], inertia: [0.0005, 0.0006, 0.0004, 0, 0, 0]}
  - {name: B1, mass: 1.5, com: [0, 0.12, 0.02], inertia: [0.008, 0.002, 0.007, 0, 0, 0.0004]}
joints:
  - {name: q1, type: revolute, parent: base.s, child: L1, axis: [0, 0, 1], friction: {viscous: 0.5, coulomb: 0.8}}
  - {name: q2, type: prismatic, parent: L1.slide, child: L2, axis: [1, 0, 0],
     friction: {viscous: 2.0, coulomb: 1.5, smoothing: 0.05}}
  - {name: q3, type: screw, parent: L2.nut, child: L3, axis: [0, 1, 0], pitch: 0.02}
  - {name: fix, type: fixed, parent: L3.tool, child: L4}
  - {name: q4, type: revolute, parent: L1.side, child: B1, axis: [0.6, 0, 0.8]}
springs:
  - {name: pull, type: linear, a: base.anchor, b: L3.pin, stiffness: 300, damping: 5, rest_length: 0.3, preload: 10}
  - {name: twist, type: torsional, joint: q4, stiffness: 20, rest_deg: 5, damping: 0.3}
)";

TEST(ForwardDynamics, TheArticulatedBodyAlgorithmInvertsTheInverseDynamicsOfATreeWithSlidesAScrewSpringsAndFriction) {
  // The joints and forces the scenes' trees do not have (kBranchedTreeWithSlides): the RNEA with
  // the springs' wrenches and the friction taken off, then the articulated-body algorithm, at 500
  // random states.
  const Model m = compile(flatten(sceneFromText(kBranchedTreeWithSlides)));
  ASSERT_TRUE(ForwardDynamics(m).articulatedBody());
  ASSERT_EQ(m.springs.size(), 2u);
  EXPECT_LT(worstInversionError(m, 500, 7), 1e-10);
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


}  // namespace
}  // namespace rs
