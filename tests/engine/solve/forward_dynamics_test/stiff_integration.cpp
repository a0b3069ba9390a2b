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


// The stiff integrator (engine/solve/stiff_integrator.hpp, CVODE's BDF) and simulate() with it:
// two inertias on a stiff damped spring against the closed-form damped oscillation; the
// parallelogram arm on a stiff elastic shoulder against RK4 at a fine step, with far fewer
// evaluations than RK4 at the step its stability needs, and the parallelogram closed throughout.
namespace rs {
namespace {

TEST(BdfIntegrator, TwoInertiasOnAStiffDampedSpringFollowTheClosedFormDampedOscillation) {
  test::TempDir dir("rstation_bdf_");
  const Model rigid = compile(flatten(loadScene(dir.write("arm.yaml", kGearedArm)), {{"", Level::Intermediate}}));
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
