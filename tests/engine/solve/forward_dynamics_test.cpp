// Forward dynamics (engine/solve/forward_dynamics.hpp): it inverts the inverse dynamics at random
// states at every level, the HR120 included; its mass matrix gives the kinetic energy the links'
// own twists and inertias give.
#include "engine/solve/forward_dynamics.hpp"
#include "engine/solve/modes.hpp"
#include "engine/solve/plant.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/forces.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/losses.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/rnea.hpp"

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
  EXPECT_LT(worstInversionError(sceneModel("puma560.yaml"), 1000, 1), 1e-10);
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

Scene gearedArm() {
  const auto path = std::filesystem::temp_directory_path() / "rstation_forward_dynamics_geared_arm.yaml";
  std::ofstream(path) << kGearedArm;
  return loadScene(path.string());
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
