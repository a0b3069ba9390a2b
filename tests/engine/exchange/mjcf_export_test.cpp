// The exported MJCF against MuJoCo, an engine RStation did not write: MuJoCo's inverse
// dynamics (mj_inverse: M q̈ + c − passive, armature included) on the loaded file equals
// RStation's RNEA on the PUMA 560 and the HR120's open chain at the high and intermediate
// levels, at 1,000 random states each, per joint to 1e-8 of the state's largest torque; the
// tool frame's pose agrees too. Skipped, saying so, when libmujoco-dev is not installed.
#include "engine/exchange/mjcf_export.hpp"

#include "engine/solve/ik.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/rnea.hpp"
#include "tests/engine/exchange/exchange_test_util.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <fstream>
#include <iostream>

#ifdef RSTATION_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace rs {
namespace {

using testing::compileAt;

std::string exportedMjcf(const testing::CompiledScene& c, ExportReport& report) {
  return exportMjcf(c.model, c.graph, c.options, report);
}

TEST(MjcfExport, IsWellFormedXmlWithOneBodyPerLinkAndOneJointPerCoordinate) {
  const auto c = compileAt("puma560.yaml", Level::High);
  ExportReport report;
  const std::string xml = exportedMjcf(c, report);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  int bodies = 0, joints = 0;
  std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
    for (auto* ch = e->FirstChildElement(); ch; ch = ch->NextSiblingElement()) {
      bodies += std::string(ch->Name()) == "body";
      joints += std::string(ch->Name()) == "joint";
      walk(ch);
    }
  };
  walk(doc.RootElement()->FirstChildElement("worldbody"));
  EXPECT_EQ(bodies, c.model.nlinks - 1);
  EXPECT_EQ(joints, c.model.nq);
}

TEST(MjcfExport, ListsThePumaInertiasMujocoRejectsInsteadOfHidingThem) {
  // L1: mass 0 (published); L3: 0.066 + 0.0125 < 0.086 breaks A + B >= C.
  const auto c = compileAt("puma560.yaml", Level::High);
  ExportReport report;
  exportedMjcf(c, report);
  EXPECT_EQ(report.adjusted_links, (std::vector<std::string>{"L1", "L3"}));
}

TEST(MjcfExport, ListsTheHr120WristsCoupledReflectedInertiaAsNotHeld) {
  // At the intermediate level the R1 motor's rotor turns with R1, B and R2 (coupled wrist):
  // its reflected inertia has off-diagonal terms, which MuJoCo's diagonal armature cannot hold.
  const auto c = compileAt("hr120.yaml", Level::Intermediate);
  ExportReport report;
  exportedMjcf(c, report);
  int coupled = 0;
  for (const std::string& s : report.cannot_hold) coupled += s.find("coupled reflected rotor inertia") != std::string::npos;
  int offdiag = 0;
  for (int i = 0; i < c.model.nq; ++i)
    for (int j = i + 1; j < c.model.nq; ++j)
      offdiag += std::abs(c.model.armature(i, j)) > 1e-12 * c.model.armature.cwiseAbs().maxCoeff();
  EXPECT_GT(offdiag, 0);
  EXPECT_EQ(coupled, offdiag);
}

#ifdef RSTATION_HAVE_MUJOCO

/// Loads the MJCF text with MuJoCo (from a file: 2.2 reads models from files or a VFS).
mjModel* loadWithMujoco(const std::string& xml, const std::string& name) {
  const std::string path = testing::scratchDir("mjcf") + "/" + name + ".xml";
  std::ofstream(path) << xml;
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  EXPECT_NE(m, nullptr) << error;
  return m;
}

/// Worst per-joint |τ_RStation − τ_MuJoCo| / max_j |τ_RStation,j| over 1,000 random states.
double worstInverseDynamicsError(const std::string& scene, Level level) {
  const auto c = compileAt(scene, level);
  const Model& model = c.model;
  ExportReport report;
  mjModel* m = loadWithMujoco(exportedMjcf(c, report), scene + "_" + toString(level));
  if (!m) return 1.0;
  // The links whose published inertia MuJoCo's compiler rejects (PUMA L1's zero mass, L3's
  // triangle inequality) were written with the least change that passes its checks. Its
  // dynamics do not need those checks, so the exact values go back into the compiled mjModel
  // (same principal axes: only the mass and the principal moments differ).
  for (const std::string& name : report.adjusted_links) {
    const int k = std::find(model.link_name.begin(), model.link_name.end(), name) - model.link_name.begin();
    const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    const RigidInertia exact = rigidInertiaOf(model.link_inertia[k]);
    const PrincipalInertia p = principalInertia(exact.I_com);
    m->body_mass[body] = exact.mass;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * body + i] = p.moments[i];
  }
  mjData* d = mj_makeData(m);
  EXPECT_EQ(m->nv, model.nq);
  std::vector<int> qpos(model.nq), dof(model.nq);
  for (int i = 0; i < model.nq; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, model.q_name[i].c_str());
    qpos[i] = m->jnt_qposadr[j];
    dof[i] = m->jnt_dofadr[j];
  }
  // MuJoCo holds the armature's diagonal (dof_armature); the coupled terms of the wrist's
  // reflected rotor inertia, which it cannot hold, are added to its result as A_off q̈, so that
  // the comparison is of the same model and says what MuJoCo is missing.
  MatX A_off = MatX::Zero(model.nq, model.nq);
  if (model.armature.size() > 0) {
    A_off = model.armature;
    A_off.diagonal().setZero();
  }
  const int tool_site = mj_name2id(m, mjOBJ_SITE, c.options.frames.back().first.c_str());
  const int tool_frame = model.findFrame(c.options.frames.back().second);
  Data data(model);
  std::uint64_t rng = 8;
  double worst = 0.0, worst_fk = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    VecX q(model.nq);
    randomConfiguration(model, rng, q);
    const VecX qd = testing::randomVector(model.nq, rng, 2.0), qdd = testing::randomVector(model.nq, rng, 5.0);
    rnea(model, data, q, qd, qdd);
    for (int i = 0; i < model.nq; ++i) {
      d->qpos[qpos[i]] = q[i];
      d->qvel[dof[i]] = qd[i];
      d->qacc[dof[i]] = qdd[i];
    }
    mj_inverse(m, d);
    const VecX coupled = A_off * qdd;
    const double scale = data.tau.cwiseAbs().maxCoeff();
    for (int i = 0; i < model.nq; ++i)
      worst = std::max(worst, std::abs(data.tau[i] - (d->qfrc_inverse[dof[i]] + coupled[i])) / scale);
    forwardKinematics(model, data, q);
    const SE3 T = framePose(model, data, tool_frame);
    for (int i = 0; i < 3; ++i) worst_fk = std::max(worst_fk, std::abs(T.p[i] - d->site_xpos[3 * tool_site + i]));
  }
  EXPECT_LT(worst_fk, 1e-12) << "tool position [m]";
  std::cout << "[ mujoco ] " << scene << " " << toString(level) << ": worst per-joint relative error "
            << worst << ", tool position " << worst_fk << " m\n";
  mj_deleteData(d);
  mj_deleteModel(m);
  return worst;
}

TEST(MjcfMujoco, Hr120LowLevelLoadsWithOneEqualityPerGearLoopOffTheCutJoint) {
  // Every gear of the HR120 a body, each gear loop k·q = offset an equality (joint or tendon);
  // the loops through the parallelogram's cut joint are listed as not held instead.
  const auto c = compileAt("hr120.yaml", Level::Low);
  ExportReport report;
  mjModel* m = loadWithMujoco(exportedMjcf(c, report), "hr120_low");
  ASSERT_NE(m, nullptr);
  int through_cut = 0;
  for (const GearLoop& g : c.model.gear_loops)
    for (int q : g.q)
      if (c.model.q_link[q] < 0) {
        ++through_cut;
        break;
      }
  EXPECT_EQ(m->nbody, c.model.nlinks);
  EXPECT_EQ(m->neq, c.model.ngear - through_cut);
  mj_deleteModel(m);
}

TEST(MjcfMujoco, PumaHighLevelInverseDynamicsEqualsMujocosInverse) {
  EXPECT_LT(worstInverseDynamicsError("puma560.yaml", Level::High), 1e-8);
}
TEST(MjcfMujoco, PumaIntermediateLevelInverseDynamicsEqualsMujocosInverse) {
  EXPECT_LT(worstInverseDynamicsError("puma560.yaml", Level::Intermediate), 1e-8);
}
TEST(MjcfMujoco, Hr120HighLevelInverseDynamicsEqualsMujocosInverse) {
  EXPECT_LT(worstInverseDynamicsError("hr120.yaml", Level::High), 1e-8);
}
TEST(MjcfMujoco, Hr120IntermediateLumpedInertiasAndArmatureEqualMujocosInverse) {
  EXPECT_LT(worstInverseDynamicsError("hr120.yaml", Level::Intermediate), 1e-8);
}

#else

TEST(MjcfMujoco, SkippedWithoutMujoco) {
  GTEST_SKIP() << "MuJoCo (libmujoco-dev) not found at configure time: the MJCF cross-validation is skipped; "
                  "tools/setup installs it";
}

#endif

}  // namespace
}  // namespace rs
