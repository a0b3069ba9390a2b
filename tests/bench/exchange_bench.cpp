// RStation's RNEA beside MuJoCo's and KDL's on the same PUMA 560, in the same run: the model
// is exported to MJCF and URDF (engine/exchange) and loaded by each engine, then all three
// compute inverse dynamics with their kinematics included, at the same 256 random states.
//   RStation: rnea (forward and backward pass)
//   MuJoCo:   mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 1) (what mj_rne needs)
//   KDL:      ChainIdSolver_RNE::CartToJnt
// The PUMA's L1 and L3 inertias are the published, unphysical ones: MuJoCo's copy gets them
// back after compiling (tests/engine/exchange/mjcf_export_test.cpp does the same).
#include "engine/exchange/mjcf_export.hpp"
#include "engine/exchange/urdf_export.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/rnea.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#ifdef RSTATION_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif
#ifdef RSTATION_HAVE_KDL
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl_parser/kdl_parser.hpp>
#endif

namespace {

using namespace rs;

/// The PUMA compiled, its graph, export options, and 256 random states.
struct Puma {
  Scene scene;
  FlatGraph graph;
  Model model;
  ExportOptions options;
  std::vector<VecX> q, qd, qdd;
  Puma() {
    scene = loadScene(std::string(RSTATION_SOURCE_DIR) + "/scenes/puma560.yaml");
    graph = flatten(scene);
    model = compile(graph);
    options.name = "puma560";
    options.frames = {{"flange", "L6.tool"}};
    std::uint64_t rng = 11;
    q.assign(256, VecX(model.nq));
    qd = qdd = q;
    for (int k = 0; k < 256; ++k) {
      randomConfiguration(model, rng, q[k]);
      randomConfiguration(model, rng, qd[k]);
      randomConfiguration(model, rng, qdd[k]);
    }
  }
};

const Puma& puma() {
  static const Puma p;
  return p;
}

void BM_ExchangePumaRnea_RStation(benchmark::State& state) {
  const Puma& p = puma();
  Data data(p.model);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 255;
    rnea(p.model, data, p.q[k], p.qd[k], p.qdd[k]);
    benchmark::DoNotOptimize(data.tau.data());
  }
}
BENCHMARK(BM_ExchangePumaRnea_RStation);

#ifdef RSTATION_HAVE_MUJOCO
void BM_ExchangePumaRnea_MuJoCo(benchmark::State& state) {
  const Puma& p = puma();
  ExportReport report;
  const auto path = std::filesystem::temp_directory_path() / "rstation_bench_puma560.xml";
  std::ofstream(path) << exportMjcf(p.model, p.graph, p.options, report);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!m) {
    state.SkipWithError(error);
    return;
  }
  for (const std::string& name : report.adjusted_links) {  // the published inertias back
    const int k = std::find(p.model.link_name.begin(), p.model.link_name.end(), name) - p.model.link_name.begin();
    const RigidInertia exact = rigidInertiaOf(p.model.link_inertia[k]);
    const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    m->body_mass[body] = exact.mass;
    const Vec3 d = principalInertia(exact.I_com).moments;
    for (int c = 0; c < 3; ++c) m->body_inertia[3 * body + c] = d[c];
  }
  mjData* d = mj_makeData(m);
  std::vector<mjtNum> tau(m->nv);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 255;
    for (int j = 0; j < m->nv; ++j) {  // joints in the same order (one body per joint)
      d->qpos[j] = p.q[k][j];
      d->qvel[j] = p.qd[k][j];
      d->qacc[j] = p.qdd[k][j];
    }
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 1, tau.data());
    benchmark::DoNotOptimize(tau.data());
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BM_ExchangePumaRnea_MuJoCo);
#endif

#ifdef RSTATION_HAVE_KDL
void BM_ExchangePumaRnea_KDL(benchmark::State& state) {
  const Puma& p = puma();
  ExportReport report;
  KDL::Tree tree;
  KDL::Chain chain;
  if (!kdl_parser::treeFromString(exportUrdf(p.model, p.graph, p.options, report), tree) ||
      !tree.getChain("base", "L6", chain)) {
    state.SkipWithError("kdl_parser could not read the exported URDF");
    return;
  }
  KDL::ChainIdSolver_RNE id(chain, KDL::Vector(0, 0, -9.81));
  const int n = static_cast<int>(chain.getNrOfJoints());
  std::vector<KDL::JntArray> q(256, KDL::JntArray(n)), qd = q, qdd = q;
  for (int k = 0; k < 256; ++k)
    for (int j = 0; j < n; ++j) q[k](j) = p.q[k][j], qd[k](j) = p.qd[k][j], qdd[k](j) = p.qdd[k][j];
  KDL::Wrenches f(chain.getNrOfSegments(), KDL::Wrench::Zero());
  KDL::JntArray tau(n);
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ & 255;
    id.CartToJnt(q[k], qd[k], qdd[k], f, tau);
    benchmark::DoNotOptimize(tau.data.data());
  }
}
BENCHMARK(BM_ExchangePumaRnea_KDL);
#endif

}  // namespace
