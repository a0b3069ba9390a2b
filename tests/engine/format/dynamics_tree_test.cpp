// The dynamics tree folds fixed links and rotors out of the RNEA and the mass matrix: the
// results must stay those of every link as a body, checked against references that walk every
// link (the Lagrangian from energy, M = Σ Jᵀ G J, statics through the Jacobian).
#include "engine/format/dynamics_tree.hpp"

#include "engine/model/scene_io.hpp"
#include "engine/solve/forward_dynamics.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/rnea.hpp"
#include "tests/engine/solve/lagrangian.hpp"
#include "tests/test_util.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace rs {
namespace {

Model hr120Low() {
  const Scene scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
  return compile(flatten(scene, {{"", Level::Low}, {"base", Level::Low}, {"wrist", Level::Low}}));
}

using test::randomVector;

/// The Lagrangian's stencil steps t along q + t q̇: at rotor rates of tens of rad/s a step of 1e-3 s
/// moves q by 0.04 rad and its h⁴ error reaches 1e-6. A step that moves q by 6e-4 rad at most
/// keeps it near 1e-13 (round-off ε/h then dominates, ~1e-11).
double stencilStep(const VecX& qd) { return 6e-4 / std::max(1.0, qd.cwiseAbs().maxCoeff()); }

/// The largest relative difference |τ_RNEA − τ_Lagrange| / |τ_Lagrange| over 20 random states,
/// rates and accelerations uniform within ±rate and ±accel.
double worstErrorAgainstTheLagrangian(const Model& m, std::uint64_t seed, double rate, double accel) {
  Data data(m);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    VecX q(m.nq);
    randomConfiguration(m, seed, q);
    const VecX qd = randomVector(m.nq, seed, rate), qdd = randomVector(m.nq, seed, accel);
    rnea(m, data, q, qd, qdd);
    const VecX reference = testing::lagrangianTorque(m, data, q, qd, qdd, stencilStep(qd));
    worst = std::max(worst, (data.tau - reference).norm() / reference.norm());
  }
  return worst;
}

int linkNamed(const Model& m, const std::string& name) {
  for (int k = 0; k < m.nlinks; ++k)
    if (m.link_name[k] == name) return k;
  ADD_FAILURE() << "no link " << name;
  return 0;
}

TEST(DynamicsTree, TheHr120sFortyLowLevelLinksFoldIntoTenBodiesAndSeventeenRotors) {
  const Model m = hr120Low();
  const DynamicsTree tree = dynamicsTreeOf(m);
  ASSERT_EQ(m.nlinks, 41);
  EXPECT_EQ(tree.bodies.size(), 11u);  // the ground, 8 main links, the parallelogram's rod and crank
  EXPECT_EQ(tree.rotors.size(), 17u);  // 6 motor rotors, 6 shafts and the wrist's 5 gears
  // Every main link keeps its body (its joint wrench stays readable), and so do the crank and rod.
  for (int k = 1; k < m.nlinks; ++k) {
    if (m.link_role[k] == Role::Main) EXPECT_GE(tree.link_body[k], 1) << m.link_name[k];
  }
  EXPECT_GE(tree.link_body[linkNamed(m, "base/crank")], 1);
  // A motor rotor and a shaft with its pinion are rotors of the waist; the ring gear is folded into the base.
  const int waist = tree.link_body[linkNamed(m, "base/waist")];
  EXPECT_EQ(tree.rotors[tree.link_rotor[linkNamed(m, "base/rotor_S")]].body, waist);
  EXPECT_EQ(tree.link_rotor[linkNamed(m, "base/pinion_S")], tree.link_rotor[linkNamed(m, "base/shaft_S")]);
  EXPECT_EQ(tree.link_body[linkNamed(m, "base/ring_S")], tree.link_body[linkNamed(m, "base/base")]);
}

TEST(DynamicsTree, TheFoldedHr120sTreeDynamicsEqualTheLagrangianOfEveryLinkGyroscopicTermsIncluded) {
  // The spanning tree of the low level (every coordinate free, the loops not imposed): the motor
  // rotors spin at tens of rad/s on moving links, so their gyroscopic torques are large.
  EXPECT_LT(worstErrorAgainstTheLagrangian(hr120Low(), 7, 30.0, 50.0), 1e-9);
}

TEST(DynamicsTree, TheFoldedHr120sMassMatrixEqualsTheSumOfEveryLinksJacobianInertiaProduct) {
  const Model m = hr120Low();
  Data data(m);
  std::uint64_t rng = 11;
  for (int trial = 0; trial < 5; ++trial) {
    VecX q(m.nq);
    randomConfiguration(m, rng, q);
    MatX M;
    massMatrix(m, data, q, M);
    const MatX reference = testing::massMatrix(m, data, q);
    EXPECT_LT((M - reference).norm(), 1e-12 * reference.norm());
  }
}

TEST(DynamicsTree, AWrenchOnAFoldedGearOrRotorIsHeldByMinusItsJacobianTransposeTimesTheWrench) {
  // Statics with no gravity: τ = −Σ_k J_kᵀ f_k, J_k the body Jacobian of link k in its own frame.
  Model m = hr120Low();
  m.gravity.setZero();
  Data data(m);
  const DynamicsTree& tree = data.tree;
  std::uint64_t rng = 3;
  VecX q(m.nq);
  randomConfiguration(m, rng, q);
  const VecX zero = VecX::Zero(m.nq);
  std::vector<Vec6> f_ext(m.nlinks, Vec6::Zero());
  VecX expected = VecX::Zero(m.nq);
  forwardKinematics(m, data, q);
  Mat6X J(6, m.nq);
  int folded = 0, rotors = 0;
  for (int k = 1; k < m.nlinks; ++k) {
    f_ext[k] = randomVector(6, rng, 10.0);
    frameJacobianBody(m, data, m.findFrame(m.link_name[k]), J);
    expected -= J.transpose() * f_ext[k];
    folded += tree.link_body[k] >= 0 && tree.bodies[tree.link_body[k]].link != k;
    rotors += tree.link_rotor[k] >= 0;
  }
  ASSERT_GT(folded, 0);
  ASSERT_GT(rotors, 0);
  rnea(m, data, q, zero, zero, &f_ext);
  EXPECT_LT((data.tau - expected).norm(), 1e-11 * expected.norm());
}

// A turntable carrying two wheels on axles along its radius: one balanced (its mass on its axis,
// folded as a rotor), one with its centre of mass off its axle (a body of its own).
const char* kTurntable = R"(
module: turntable
ground: base
links:
  - {name: base}
  - name: table
    mass: 5.0
    com: [0, 0, 0.05]
    inertia: [0.2, 0.2, 0.3, 0, 0, 0]
    ports: [{name: axle_a, xyz: [0.3, 0, 0.1]}, {name: axle_b, xyz: [-0.3, 0, 0.1], rpy: [0.4, 0, 0]}]
  - {name: balanced, role: transmission, host: table, mass: 1.0, com: [0, 0, 0], inertia: [0.02, 0.01, 0.01, 0, 0, 0]}
  - {name: unbalanced, role: transmission, host: table, mass: 1.0, com: [0, 0.03, 0], inertia: [0.02, 0.01, 0.01, 0, 0, 0]}
joints:
  - {name: turn, type: revolute, parent: base, child: table, axis: [0, 0, 1]}
  - {name: spin_a, type: revolute, role: transmission, host: table, parent: table.axle_a, child: balanced, axis: [1, 0, 0]}
  - {name: spin_b, type: revolute, role: transmission, host: table, parent: table.axle_b, child: unbalanced, axis: [1, 0, 0]}
)";

TEST(DynamicsTree, AWheelWithItsMassOffItsAxleIsNotFoldedAndBothGiveTheLagrangian) {
  const test::TempDir dir("rstation_dynamics_tree_");
  const Model m = compile(flatten(loadScene(dir.write("turntable.yaml", kTurntable)), {{"", Level::Low}}));
  Data data(m);
  EXPECT_EQ(data.tree.link_rotor[linkNamed(m, "balanced")] >= 0, true);
  EXPECT_GE(data.tree.link_body[linkNamed(m, "unbalanced")], 1);
  EXPECT_LT(worstErrorAgainstTheLagrangian(m, 5, 40.0, 20.0), 1e-8);  // its torques are small: round-off ε/h
}

}  // namespace
}  // namespace rs
