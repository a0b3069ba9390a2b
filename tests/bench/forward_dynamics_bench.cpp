// Forward dynamics and the virtual plant (engine/solve/forward_dynamics, plant, simulate, modes):
//   PUMA 560 forward dynamics, the whole ForwardDynamics::accelerations call (mass matrix, bias,
//     Cholesky) at 256 random states, beside MuJoCo's mj_forward on the exported MJCF in the same
//     run (every stage of mj_forward: kinematics, inertia, factorisation, velocity, acceleration)
//   the HR120 at the low level with its output meshes elastic: one RK4 step (4 Plant::accelerations)
//   the HR120's 4 s pick motion simulated at 1 kHz control (4 RK4 steps a period), its real-time factor;
//     the same with BDF (SUNDIALS CVODE), its steps, evaluations and distance from the RK4 run
//   modal analysis of that plant at the pick's start pose
#include "engine/exchange/mjcf_export.hpp"
#include "engine/model/motion_io.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/forward_dynamics.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/modes.hpp"
#include "engine/solve/plant.hpp"
#include "engine/solve/rnea.hpp"
#include "engine/solve/simulate.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <vector>

#ifdef RSTATION_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace {

using namespace rs;

/// The PUMA at the high level, its graph and 256 random states (q, q̇, τ).
struct PumaStates {
  Scene scene;
  FlatGraph graph;
  Model model;
  std::vector<VecX> q, qd, tau;
  PumaStates() {
    scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/puma560.yaml");
    graph = flatten(scene);
    model = compile(graph);
    std::uint64_t rng = 17;
    q.assign(256, VecX(model.nq));
    qd = tau = q;
    for (int k = 0; k < 256; ++k) {
      randomConfiguration(model, rng, q[k]);
      randomConfiguration(model, rng, qd[k]);
      randomConfiguration(model, rng, tau[k]);
      tau[k] *= 20.0;
    }
  }
};

const PumaStates& puma() {
  static const PumaStates p;
  return p;
}

void BM_ForwardDynamicsPuma_RStation(benchmark::State& state) {
  const PumaStates& p = puma();
  ForwardDynamics fd(p.model);
  VecX qdd(p.model.nq);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 255;
    fd.accelerations(p.q[k], p.qd[k], p.tau[k], nullptr, qdd);
    benchmark::DoNotOptimize(qdd.data());
  }
}
BENCHMARK(BM_ForwardDynamicsPuma_RStation);

#ifdef RSTATION_HAVE_MUJOCO
void BM_ForwardDynamicsPuma_MuJoCo(benchmark::State& state) {
  const PumaStates& p = puma();
  ExportOptions options;
  options.name = "puma560";
  options.frames = {{"flange", "L6.tool"}};
  ExportReport report;
  const auto path = std::filesystem::temp_directory_path() / "rstation_bench_fd_puma560.xml";
  std::ofstream(path) << exportMjcf(p.model, p.graph, options, report);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!m) {
    state.SkipWithError(error);
    return;
  }
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT;  // neither acts in RStation's forward dynamics
  mjData* d = mj_makeData(m);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 255;
    for (int j = 0; j < m->nv; ++j) {  // joints in the same order (one body per joint)
      d->qpos[j] = p.q[k][j];
      d->qvel[j] = p.qd[k][j];
      d->qfrc_applied[j] = p.tau[k][j];
    }
    mj_forward(m, d);
    benchmark::DoNotOptimize(d->qacc);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BM_ForwardDynamicsPuma_MuJoCo);
#endif

/// The HR120 at the low level with each axis's last stage elastic: the gear loops of two
/// coordinates one of which is a main joint's (S2, L2, R1b, Bd, R2e; U is driven through the
/// parallelogram and stays rigid). The wrist's differential rows, where R1 or B enters only as a
/// carrier (Bb, Bc, R2b, R2c, R2d), stay rigid: made compliant with these stiffnesses they put
/// modes at 2.6 to 17.5 kHz, which RK4 at 1 kHz × 4 steps cannot integrate (ω h > 2.8), while the
/// last stages alone give 28, 31, 86, 174 and 774 Hz (held motors, the pick's start pose).
/// Stiffness: a reducer's at the joint, K_j = 1e7 N·m/rad on the base axes and 2e5 on the wrist
/// (the order of the RV-N and CSG sizes the HR120 names; a timing model, not a sizing one),
/// carried to the mesh's own deflection δ = k·q − offset: ½ K δ² = ½ K_j q_j² when q_j moves
/// alone, so K = K_j / k_j². Undamped (RK4's timing does not depend on it; BDF's does: it
/// resolves the ringing that every control period's torque step leaves in undamped modes).
struct ElasticHr120 {
  Scene scene;
  Model rigid;
  PlantSpec spec;
  int tool = -1;  // wrist/flange.tool
  ElasticHr120() {
    scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/hr120.yaml");
    rigid = compile(flatten(scene, {{"", Level::Low}, {"base", Level::Low}, {"wrist", Level::Low}}));
    for (int g = 0; g < rigid.ngear; ++g) {
      const GearLoop& loop = rigid.gear_loops[g];
      if (loop.q.size() != 2) continue;
      for (size_t n = 0; n < loop.q.size(); ++n) {
        const int i = loop.q[n];
        if (rigid.q_role[i] != Role::Main) continue;
        const bool wrist = rigid.q_name[i].rfind("wrist/", 0) == 0;
        const double joint_stiffness = wrist ? 2e5 : 1e7;
        spec.meshes.push_back(ElasticMesh{g, joint_stiffness / (loop.k[n] * loop.k[n]), 0.0});
        break;
      }
    }
    for (size_t f = 0; f < rigid.frame_name.size(); ++f)
      if (rigid.frame_name[f] == "wrist/flange.tool") tool = static_cast<int>(f);
  }
};

const ElasticHr120& elasticHr120() {
  static const ElasticHr120 e;
  return e;
}

void BM_Hr120LowElasticRk4Step(benchmark::State& state) {
  const ElasticHr120& e = elasticHr120();
  Plant plant(e.rigid, e.spec);
  VecX q = plant.model.q_init, qd = VecX::Zero(plant.model.nq);
  VecX y = plant.stateOf(q), yd = VecX::Zero(plant.ny());
  const VecX tau = VecX::Zero(e.rigid.independent.size());
  VecX a1, a2, a3, a4, ys, vs, y0 = y;
  const double h = 2.5e-4;
  int steps = 0;
  for (auto _ : state) {
    // k1 = f(y), k2 = f(y + h/2 k1), k3 = f(y + h/2 k2), k4 = f(y + h k3)
    plant.accelerations(y, yd, tau, q, qd, a1);
    vs = yd + 0.5 * h * a1;
    ys = y + 0.5 * h * yd;
    plant.accelerations(ys, vs, tau, q, qd, a2);
    const VecX v2 = vs;
    vs = yd + 0.5 * h * a2;
    ys = y + 0.5 * h * v2;
    plant.accelerations(ys, vs, tau, q, qd, a3);
    const VecX v3 = vs;
    vs = yd + h * a3;
    ys = y + h * v3;
    plant.accelerations(ys, vs, tau, q, qd, a4);
    y += (h / 6.0) * (yd + 2.0 * v2 + 2.0 * v3 + vs);
    yd += (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    // A free fall from rest: start again every 400 steps (0.1 s) so the poses stay near the pick's.
    if (++steps == 400) {
      steps = 0;
      y = y0;
      yd.setZero();
    }
    benchmark::DoNotOptimize(y.data());
  }
  state.counters["elastic_meshes"] = static_cast<double>(e.spec.meshes.size());
  state.counters["ny"] = plant.ny();
}
BENCHMARK(BM_Hr120LowElasticRk4Step)->Unit(benchmark::kMicrosecond);

/// simulate: the pick motion (4 s, then 0.5 s settling) at 1 kHz control, 4 RK4 steps a period,
/// PD with computed-torque feed-forward at the plant's level. real_time_factor: simulated time over
/// the integration's wall time (references and feed-forward excluded, SimulationRun::seconds);
/// whole_call_factor: over the whole call's; peak_joint_error_mrad: the worst main joint's tracking error.
void BM_Hr120LowElasticPickSimulation(benchmark::State& state) {
  const ElasticHr120& e = elasticHr120();
  const Motion motion = loadSceneMotion(e.scene, "pick");
  SimulationOptions options;
  options.rate = 1000.0;
  options.substeps = 4;
  double simulated = 0.0, integration = 0.0, whole = 0.0, loop = 0.0, peak_error = 0.0;
  long evaluations = 0;
  for (auto _ : state) {
    Plant plant(e.rigid, e.spec);
    const auto start = std::chrono::steady_clock::now();
    const SimulationRun run = simulate(e.rigid, plant, e.rigid, motion, options);
    whole += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += run.t.back() - run.t.front();
    integration += run.seconds;
    loop = std::max(loop, run.max_loop_residual);
    for (double e : run.peak_joint_error) peak_error = std::max(peak_error, e);
    evaluations = run.rhs_evaluations;
    benchmark::DoNotOptimize(run.q.back().data());
  }
  state.counters["real_time_factor"] = simulated / integration;
  state.counters["whole_call_factor"] = simulated / whole;
  state.counters["max_loop_residual"] = loop;
  state.counters["peak_joint_error_mrad"] = 1e3 * peak_error;
  state.counters["rhs_evaluations"] = static_cast<double>(evaluations);  // 4 a step
}
BENCHMARK(BM_Hr120LowElasticPickSimulation)->Unit(benchmark::kMillisecond)->Iterations(2);

/// The tool's path along the pick under RK4 at 4 steps a period (one run, outside any timing).
const std::vector<Vec3>& rk4PickToolPath() {
  static const std::vector<Vec3> path = [] {
    const ElasticHr120& e = elasticHr120();
    SimulationOptions options;
    options.substeps = 4;
    options.tool_frame = e.tool;
    Plant plant(e.rigid, e.spec);
    return simulate(e.rigid, plant, e.rigid, loadSceneMotion(e.scene, "pick"), options).tool_position;
  }();
  return path;
}

/// The pick of BM_Hr120LowElasticPickSimulation by BDF (CVODE, the default tolerances: rtol 1e-8,
/// atol 1e-9 rad on positions and 1e-6 rad/s on rates), restarted every control period. Counters:
/// its steps, evaluations (those of its Jacobians included) and Jacobians over the run;
/// tool_gap_um: the largest |p_BDF − p_RK4| of the tool over the 4,501 samples.
void BM_Hr120LowElasticPickSimulationBdf(benchmark::State& state) {
  const ElasticHr120& e = elasticHr120();
  const Motion motion = loadSceneMotion(e.scene, "pick");
  const std::vector<Vec3>& reference = rk4PickToolPath();
  SimulationOptions options;
  options.integrator = Integrator::BDF;
  options.tool_frame = e.tool;
  double simulated = 0.0, integration = 0.0, gap = 0.0, loop = 0.0;
  SimulationRun last;
  for (auto _ : state) {
    Plant plant(e.rigid, e.spec);
    last = simulate(e.rigid, plant, e.rigid, motion, options);
    simulated += last.t.back() - last.t.front();
    integration += last.seconds;
    loop = std::max(loop, last.max_loop_residual);
    benchmark::DoNotOptimize(last.q.back().data());
  }
  for (size_t n = 0; n < reference.size() && n < last.tool_position.size(); ++n)
    gap = std::max(gap, (last.tool_position[n] - reference[n]).norm());
  state.counters["real_time_factor"] = simulated / integration;
  state.counters["steps"] = last.steps;
  state.counters["rhs_evaluations"] = static_cast<double>(last.rhs_evaluations);
  state.counters["jacobians"] = static_cast<double>(last.jacobians);
  state.counters["tool_gap_um"] = 1e6 * gap;
  state.counters["max_loop_residual"] = loop;
}
BENCHMARK(BM_Hr120LowElasticPickSimulationBdf)->Unit(benchmark::kMillisecond)->Iterations(1);

/// modalAnalysis at the pick's start pose, the actuators holding it (gravity torques).
void BM_Hr120LowElasticModalAnalysis(benchmark::State& state) {
  const ElasticHr120& e = elasticHr120();
  Plant plant(e.rigid, e.spec);
  const Model determined = withDeterminingCoordinates(e.rigid);
  ForwardDynamics fd(determined);
  VecX q = e.rigid.q_init, qd = VecX::Zero(e.rigid.nq), qdd(e.rigid.nq);
  fd.closeLoops(q, qd);
  // Holding torques: τ_u = h_r at rest (q̈ = 0), from the rigid model's reduced system.
  fd.accelerations(q, qd, VecX::Zero(determined.independent.size()), nullptr, qdd);
  VecX hold = VecX::Zero(e.rigid.independent.size());
  for (size_t r = 0; r < e.rigid.independent.size(); ++r) hold[r] = fd.reducedBias()[r];
  size_t modes = 0;
  double first = 0.0;
  for (auto _ : state) {
    const ModalAnalysis m = modalAnalysis(plant, q, hold);
    modes = m.modes.size();
    first = m.modes.empty() ? 0.0 : m.modes[0].frequency;
    benchmark::DoNotOptimize(first);
  }
  state.counters["modes"] = static_cast<double>(modes);
  state.counters["first_Hz"] = first;
}
BENCHMARK(BM_Hr120LowElasticModalAnalysis)->Unit(benchmark::kMicrosecond);

}  // namespace
