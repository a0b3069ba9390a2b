// The virtual plant (engine/solve/plant.hpp): an elastic joint or mesh refused by name; two
// inertias on a torsional spring at their closed-form frequency; the reflected rotors split
// between link and motor sides with the rigid model's kinetic energy kept; the elastic HR120 lower
// arm rings at its modal frequency; a link on an elastic reducer under gravity at its closed form.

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

namespace rs {
namespace {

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
    // The motor side held at q0, the link side sags until the reducer carries the arm's weight,
    // k (q0 − q) + m g d cos q = 0 (Newton), and vibrates about there: ω² = (k + m g d sin q)/J.
    double rest = q0[q];
    for (int it = 0; it < 50; ++it)
      rest -= (k * (q0[q] - rest) + m * g * d * std::cos(rest)) / (-k - m * g * d * std::sin(rest));
    EXPECT_NEAR(held.rest[held.free[0]], rest, 1e-9);
    const double f = std::sqrt((k + m * g * d * std::sin(rest)) / J) / (2 * M_PI);
    std::cout << "[ geared arm ] φ = " << phi << ": sags " << q0[q] - rest << " rad, modal " << held.modes[0].frequency
              << " Hz, closed form " << f << " Hz, relative " << held.modes[0].frequency / f - 1 << "\n";
    EXPECT_NEAR(held.modes[0].frequency, f, 1e-6 * f);
  }
}

}  // namespace
}  // namespace rs
