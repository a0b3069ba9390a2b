// The exported MJCF against MuJoCo, an engine RStation did not write: MuJoCo's inverse
// dynamics (mj_inverse: M q̈ + c − passive, armature included) on the loaded file equals
// RStation's RNEA on the PUMA 560 and the HR120's open chain at the high and intermediate
// levels, at 1,000 random states each, per joint to 1e-8 of the state's largest torque; the
// tool frame's pose agrees too. The same on URDFs written for these tests in the shapes of
// published robots: fixed links merged into their bodies (no 1e-9 kg dummies), joint 7 of an
// iiwa-like arm to 1e-12, COLLADA meshes converted to STL that MuJoCo loads. Forward in time, the
// PUMA's RK4 trajectory under the same torques equals mj_step's with RK4 over 1 s. Skipped, saying
// so, when libmujoco-dev is not installed.
#include "engine/exchange/mjcf_export.hpp"

#include "engine/exchange/mesh_conversion.hpp"
#include "engine/exchange/urdf_import.hpp"
#include "engine/solve/forward_dynamics.hpp"
#include "engine/solve/ik.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/rnea.hpp"
#include "tests/engine/exchange/exchange_test_util.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#ifdef RSTATION_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace rs {
namespace {

using testing::compileAt;

std::string exportedMjcf(const testing::CompiledScene& c, ExportReport& report) {
  return exportMjcf(c.model, c.graph, c.options, report);
}

const std::string kData = std::string(RSTATION_SOURCE_DIR) + "/tests/engine/exchange/data/";

/// A URDF of tests/engine/exchange/data imported and compiled at the high level, its gateways as frames.
testing::CompiledScene imported(const std::string& urdf) {
  testing::CompiledScene c;
  c.scene = importUrdf(kData + urdf);
  c.graph = flatten(c.scene);
  c.model = compile(c.graph);
  c.options.name = c.scene.top.name;
  for (size_t i = 0; i < c.scene.top.gateways.size(); ++i)
    c.options.frames.emplace_back(c.scene.top.gateways[i].name, c.graph.modules[0].gateways[i]);
  return c;
}

/// Every <body> under `e`, by name.
void bodiesUnder(const tinyxml2::XMLElement* e, std::map<std::string, const tinyxml2::XMLElement*>& out) {
  for (auto* ch = e->FirstChildElement("body"); ch; ch = ch->NextSiblingElement("body")) {
    out[ch->Attribute("name")] = ch;
    bodiesUnder(ch, out);
  }
}

TEST(MjcfExport, FixedLinksAreMergedIntoTheBodyTheyAreWeldedToWithNoDummyMass) {
  const auto c = imported("iiwa_like.urdf");
  ExportReport report;
  const std::string xml = exportedMjcf(c, report);
  EXPECT_EQ(report.merged_links, (std::vector<std::string>{"link_7_cover", "link_ee"}));
  EXPECT_TRUE(report.adjusted_links.empty());
  EXPECT_EQ(xml.find("1e-09"), std::string::npos) << "a dummy mass or moment";
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  std::map<std::string, const tinyxml2::XMLElement*> bodies;
  bodiesUnder(doc.RootElement()->FirstChildElement("worldbody"), bodies);
  EXPECT_EQ(bodies.size(), 7u);  // link_1 .. link_7
  ASSERT_TRUE(bodies.count("link_7"));
  // link_7 carries the cover's mass, at the mass-weighted centre: m = m₇ + m_c, c = (m₇c₇ + m_c X c_c)/m.
  const auto* inertial = bodies["link_7"]->FirstChildElement("inertial");
  ASSERT_NE(inertial, nullptr);
  EXPECT_DOUBLE_EQ(inertial->DoubleAttribute("mass"), 0.3 + 0.2);
  const SE3 X = poseFromXyzRpy(Vec3(0.03, 0, 0.02), Vec3(0.2, 0, 0.1));  // joint_cover's origin
  const Vec3 c7(0, -0.03, 0.11), cc = X.act(Vec3(0.01, 0.02, 0.03));
  const Vec3 com = (0.3 * c7 + 0.2 * cc) / 0.5;
  std::istringstream pos(inertial->Attribute("pos"));
  Vec3 written;
  pos >> written.x() >> written.y() >> written.z();
  EXPECT_LT((written - com).norm(), 1e-15);
  // The flange site (link_ee's frame) and the cover's geom moved onto link_7.
  bool flange = false, cover = false;
  for (auto* e = bodies["link_7"]->FirstChildElement(); e; e = e->NextSiblingElement()) {
    flange |= std::string(e->Name()) == "site" && std::string(e->Attribute("name")) == "flange";
    cover |= std::string(e->Name()) == "geom" && std::string(e->Attribute("type")) == "box";
  }
  EXPECT_TRUE(flange);
  EXPECT_TRUE(cover);
}

TEST(MjcfExport, EveryVisualAndCollisionShapeIsAGeom) {
  auto c = imported("iiwa_like.urdf");
  c.options.output_dir = testing::scratchDir("mjcf");
  c.options.convert_mesh = convertMeshToStl;  // its meshes are ASCII STL, which MuJoCo refuses
  ExportReport report;
  const std::string xml = exportedMjcf(c, report);
  EXPECT_EQ(report.converted_meshes.size(), 2u);  // box.stl and upper.stl, as binary STL
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS);
  int visual = 0, collision = 0;
  std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
    for (auto* ch = e->FirstChildElement(); ch; ch = ch->NextSiblingElement()) {
      if (std::string(ch->Name()) == "geom") (std::string(ch->Attribute("group")) == "1" ? visual : collision)++;
      walk(ch);
    }
  };
  walk(doc.RootElement()->FirstChildElement("worldbody"));
  int visuals = 0, collisions = 0;
  for (const Link& l : c.scene.top.links) visuals += int(l.visuals.size()), collisions += int(l.collisions.size());
  EXPECT_EQ(visual, visuals);
  EXPECT_EQ(collision, collisions);
}

TEST(MjcfExport, AColladaMeshWithoutAConverterIsListedAsNotHeld) {
  const auto c = imported("dae_arm.urdf");
  ExportReport report;
  const std::string xml = exportedMjcf(c, report);
  EXPECT_EQ(xml.find(".dae"), std::string::npos);
  int listed = 0;
  for (const std::string& s : report.cannot_hold) listed += s.find("wedge.dae") != std::string::npos;
  EXPECT_EQ(listed, 2);  // two files, each said once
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
  EXPECT_EQ(bodies, c.model.nlinks - 1 - static_cast<int>(report.merged_links.size()));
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

/// MuJoCo's inverse dynamics against RStation's over 1,000 random states.
struct MujocoAgreement {
  double worst = 1.0;            ///< worst per-joint |τ_RStation − τ_MuJoCo| / max_j |τ_RStation,j|
  std::vector<double> per_joint; ///< per joint i: worst |Δτ_i| / max over the states of |τ_RStation,i|
};

/// Exports `c` (with its options), loads it with MuJoCo as NAME.xml and compares.
MujocoAgreement compareWithMujoco(const testing::CompiledScene& c, const std::string& name) {
  MujocoAgreement out;
  const Model& model = c.model;
  ExportReport report;
  mjModel* m = loadWithMujoco(exportedMjcf(c, report), name);
  if (!m) return out;
  // The links whose published inertia MuJoCo's compiler rejects (PUMA L1's zero mass, L3's
  // triangle inequality) were written with the least change that passes its checks. Its
  // dynamics do not need those checks, so the exact values go back into the compiled mjModel
  // (same principal axes: only the mass and the principal moments differ).
  for (size_t a = 0; a < report.adjusted_links.size(); ++a) {
    const int body = mj_name2id(m, mjOBJ_BODY, report.adjusted_links[a].c_str());
    const RigidInertia& exact = report.adjusted_exact[a];  // its merged fixed links included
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
  std::vector<double> joint_error(model.nq, 0.0), joint_scale(model.nq, 0.0);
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
    for (int i = 0; i < model.nq; ++i) {
      const double error = std::abs(data.tau[i] - (d->qfrc_inverse[dof[i]] + coupled[i]));
      worst = std::max(worst, error / scale);
      joint_error[i] = std::max(joint_error[i], error);
      joint_scale[i] = std::max(joint_scale[i], std::abs(data.tau[i]));
    }
    forwardKinematics(model, data, q);
    const SE3 T = framePose(model, data, tool_frame);
    for (int i = 0; i < 3; ++i) worst_fk = std::max(worst_fk, std::abs(T.p[i] - d->site_xpos[3 * tool_site + i]));
  }
  EXPECT_LT(worst_fk, 1e-12) << "tool position [m]";
  std::cout << "[ mujoco ] " << name << ": worst per-joint relative error " << worst << ", tool position " << worst_fk
            << " m\n";
  mj_deleteData(d);
  mj_deleteModel(m);
  out.worst = worst;
  for (int i = 0; i < model.nq; ++i) out.per_joint.push_back(joint_error[i] / joint_scale[i]);
  return out;
}

/// Worst per-joint |τ_RStation − τ_MuJoCo| / max_j |τ_RStation,j| over 1,000 random states.
double worstInverseDynamicsError(const std::string& scene, Level level) {
  return compareWithMujoco(compileAt(scene, level), scene + "_" + toString(level)).worst;
}

TEST(MjcfMujoco, IiwaLikeWithFixedLinksMergedAgreesOnJoint7To1e12) {
  // link_7 carries a massive fixed cover and a massless tool frame: merged, not 1e-9 kg dummies.
  auto c = imported("iiwa_like.urdf");
  c.options.output_dir = testing::scratchDir("mjcf");
  c.options.convert_mesh = convertMeshToStl;  // ASCII STL, which MuJoCo 2.2 refuses, as binary STL
  const MujocoAgreement a = compareWithMujoco(c, "iiwa_like");
  ASSERT_EQ(a.per_joint.size(), 7u);
  std::cout << "[ mujoco ] iiwa_like joint 7: worst |dtau| / max |tau_7| = " << a.per_joint[6] << "\n";
  EXPECT_LT(a.per_joint[6], 1e-12);
  EXPECT_LT(a.worst, 1e-12);
}

TEST(MjcfMujoco, ColladaMeshesAreConvertedToStlFilesMujocoLoads) {
  auto c = imported("dae_arm.urdf");
  const std::string dir = testing::scratchDir("mjcf");
  std::filesystem::remove_all(dir + "/dae_arm_meshes");
  c.options.output_dir = dir;
  c.options.convert_mesh = convertMeshToStl;
  ExportReport report;
  const std::string xml = exportedMjcf(c, report);
  // Two different files named wedge.dae: two STL files, never the same name.
  ASSERT_EQ(report.converted_meshes.size(), 2u);
  EXPECT_NE(report.converted_meshes[0].find("-> dae_arm_meshes/wedge.stl"), std::string::npos) << report.converted_meshes[0];
  EXPECT_NE(report.converted_meshes[1].find("-> dae_arm_meshes/wedge_2.stl"), std::string::npos) << report.converted_meshes[1];
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/dae_arm_meshes/wedge.stl"));
  EXPECT_TRUE(std::filesystem::is_regular_file(dir + "/dae_arm_meshes/wedge_2.stl"));
  EXPECT_EQ(xml.find(".dae"), std::string::npos);
  for (const std::string& s : report.cannot_hold) EXPECT_EQ(s.find("mesh"), std::string::npos) << s;
  mjModel* m = loadWithMujoco(xml, "dae_arm");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->nmesh, 4);  // base, arm's visual and collision mesh, forearm
  EXPECT_EQ(m->ngeom, 5);  // and the arm's collision box
  // The wedge's eight triangles as MuJoCo read them from the STL file.
  const int wedge = mj_name2id(m, mjOBJ_MESH, "mesh:base");
  ASSERT_GE(wedge, 0);
  EXPECT_EQ(m->mesh_facenum[wedge], 8);
  mj_deleteModel(m);
  EXPECT_LT(compareWithMujoco(c, "dae_arm").worst, 1e-12);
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
  EXPECT_EQ(m->nbody, c.model.nlinks - static_cast<int>(report.merged_links.size()));  // fixed links merged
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

// Forward in time against MuJoCo: the PUMA at the high level, the same joint torques (a
// sinusoid per joint, held over each step), the same integrator (classical RK4) and step
// (1 ms), 1,000 steps from the assembly pose at rest. RStation: ForwardDynamics::accelerations in
// an RK4 loop written here; MuJoCo: mj_step with opt.integrator = mjINT_RK4, contacts and joint
// limits off (neither acts in RStation's forward dynamics), no armature, damping or friction loss
// (the PUMA at the high level has none, checked on the loaded model).
TEST(MjcfMujoco, PumaHighLevelRk4TrajectoryUnderTheSameTorquesEqualsMujocosOverOneSecond) {
  const auto c = compileAt("puma560.yaml", Level::High);
  const Model& model = c.model;
  ExportReport report;
  mjModel* m = loadWithMujoco(exportedMjcf(c, report), "puma560_rk4");
  ASSERT_NE(m, nullptr);
  for (size_t a = 0; a < report.adjusted_links.size(); ++a) {  // the published inertias back, as above
    const int body = mj_name2id(m, mjOBJ_BODY, report.adjusted_links[a].c_str());
    const PrincipalInertia p = principalInertia(report.adjusted_exact[a].I_com);
    m->body_mass[body] = report.adjusted_exact[a].mass;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * body + i] = p.moments[i];
  }
  const double h = 1e-3;
  m->opt.integrator = mjINT_RK4;
  m->opt.timestep = h;
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT;
  ASSERT_EQ(m->nv, model.nq);
  EXPECT_TRUE(model.armature.size() == 0 || model.armature.cwiseAbs().maxCoeff() == 0.0);
  for (int i = 0; i < model.nq; ++i) EXPECT_FALSE(model.q_friction[i].any()) << model.q_name[i];
  EXPECT_TRUE(model.springs.empty());
  std::vector<int> qpos(model.nq), dof(model.nq);
  for (int i = 0; i < model.nq; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, model.q_name[i].c_str());
    qpos[i] = m->jnt_qposadr[j];
    dof[i] = m->jnt_dofadr[j];
    EXPECT_EQ(m->dof_armature[dof[i]], 0.0);
    EXPECT_EQ(m->dof_damping[dof[i]], 0.0);
    EXPECT_EQ(m->dof_frictionloss[dof[i]], 0.0);
  }
  mjData* d = mj_makeData(m);
  ForwardDynamics fd(model);
  VecX q = model.q_init, qd = VecX::Zero(model.nq), tau(model.nq);
  for (int i = 0; i < model.nq; ++i) {
    d->qpos[qpos[i]] = q[i];
    d->qvel[dof[i]] = 0.0;
  }
  // τ_i(t) = A_i sin(2π f_i t + i) [N·m]: on the arm of the order of its gravity torques, on the
  // light wrist small enough that it swings rather than spins.
  const double amplitude[6] = {30.0, 60.0, 20.0, 0.05, 0.05, 0.02};
  VecX a1(model.nq), a2(model.nq), a3(model.nq), a4(model.nq);
  double worst = 0.0, worst_rate = 0.0, travel = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const double t = n * h;
    for (int i = 0; i < model.nq; ++i) {
      tau[i] = amplitude[i % 6] * std::sin(2 * M_PI * (0.5 + 0.3 * i) * t + i);
      d->qfrc_applied[dof[i]] = tau[i];
    }
    mj_step(m, d);
    // k1 = f(q, q̇), k2 = f(q + h/2 q̇, q̇ + h/2 k1), k3 = f(q + h/2 v2, q̇ + h/2 k2), k4 = f(q + h v3, q̇ + h k3)
    fd.accelerations(q, qd, tau, nullptr, a1);
    const VecX v2 = qd + 0.5 * h * a1;
    fd.accelerations(q + 0.5 * h * qd, v2, tau, nullptr, a2);
    const VecX v3 = qd + 0.5 * h * a2;
    fd.accelerations(q + 0.5 * h * v2, v3, tau, nullptr, a3);
    const VecX v4 = qd + h * a3;
    fd.accelerations(q + h * v3, v4, tau, nullptr, a4);
    q += (h / 6.0) * (qd + 2.0 * v2 + 2.0 * v3 + v4);
    qd += (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    for (int i = 0; i < model.nq; ++i) {
      worst = std::max(worst, std::abs(q[i] - d->qpos[qpos[i]]));
      worst_rate = std::max(worst_rate, std::abs(qd[i] - d->qvel[dof[i]]));
      travel = std::max(travel, std::abs(q[i] - model.q_init[i]));
    }
  }
  std::cout << "[ mujoco ] PUMA high, RK4 h = 1 ms, 1 s: worst joint difference " << worst << " rad, rate " << worst_rate
            << " rad/s (largest travel " << travel << " rad, t = " << d->time << " s)\n";
  EXPECT_NEAR(d->time, 1.0, 1e-9);
  EXPECT_GT(travel, 0.5);
  EXPECT_LT(worst, 1e-6);
  mj_deleteData(d);
  mj_deleteModel(m);
}

#else

TEST(MjcfMujoco, SkippedWithoutMujoco) {
  GTEST_SKIP() << "MuJoCo (libmujoco-dev) not found at configure time: the MJCF cross-validation is skipped; "
                  "tools/setup installs it";
}

#endif

}  // namespace
}  // namespace rs
