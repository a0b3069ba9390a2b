// Random scenes (issue 17): every model of the generator (random_model_test/generator.hpp) goes
// through the CLI's path, loadScene → flatten → compile, then forward kinematics, loop closure
// and inverse dynamics at random states, emit → load, and (trees without gears) URDF export →
// import. On each model, facts checked against references that share no code with the engine:
//   - forward kinematics and loop closure: a breadth-first walk of our own over the joints
//     present (another spanning tree than the formatter's depth-first one), each joint moved
//     by Eigen's AngleAxis or a slide, reaches every link where forwardKinematics puts it and
//     closes every joint the walk did not take;
//   - gear trains and planar loops: the relations the generator derived from where it put the
//     gears (no slip at the pitch points) and the bars (the turns round a planar loop add up to
//     zero; a parallelogram's opposite bars stay parallel) hold for the rates and, integrated,
//     for the positions;
//   - power balance: τ_u·q̇_u = dE/dt through closed configurations (q_u moving on a parabola,
//     the loops closed at every sample), E = ½ q̇ᵀ(M + A)q̇ + V with M from the body Jacobians
//     and V from the centres of mass (tests/engine/solve/lagrangian.hpp), dE/dt by the
//     five-point central difference — as tests/engine/solve/dynamics_test.cpp does along motions;
//   - trees: the RNEA equals the Lagrangian M q̈ + C q̇ + ∂V/∂q (lagrangian.hpp) plus A q̈;
//   - emit → load (the saver's merge into the generated text, and the emitter's own text) gives
//     the same model, and saving the reloaded scene again changes nothing; URDF export →
//     import gives the same link poses and torques.
// Seeds: RSTATION_RANDOM_MODELS=N (default 100, for CI) from RSTATION_RANDOM_MODELS_FIRST=S
// (default 1); `tools/fuzz --target random_models` runs 10,000. A failure names its seed and
// writes its scene to BUILD/random_model_test/seed_S.yaml (RSTATION_RANDOM_MODELS_KEEP=1: every scene).
#include "tests/engine/model/random_model_test/generator.hpp"

#include "engine/exchange/urdf_export.hpp"
#include "engine/exchange/urdf_import.hpp"
#include "engine/format/model.hpp"
#include "engine/model/scene_io.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/rnea.hpp"
#include "tests/engine/solve/lagrangian.hpp"
#include "tests/test_util.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

namespace rs {
namespace {

namespace fs = std::filesystem;
using testing::Draws;
using testing::GeneratedScene;

// Tolerances, each about ten times the worst seen over seeds 1–10,000 [in brackets], which is
// what each reference allows.
// [9e-14] m and rotation entries: rounding over chains of ~30 poses within ~3 m.
constexpr double kFkTol = 1e-12;
// [9e-14] the same round a loop, closed by Newton to 1e-13.
constexpr double kClosureTol = 1e-12;
// [2.5e-12] relative to Σ|c_j q̇_j|: rounding of Γ (gear rows; loop Jacobians, a parallelogram
// may be 26° from folding).
constexpr double kRateTol = 3e-11;
// [9e-11] against Σ|c_j| max(|Δq_j|, 0.1): compile assembles q_init to a residual of 1e-12 only.
constexpr double kPositionTol = 1e-9;
// [2e-10] relative to Σ|τ_k q̇_k|: the stencil's h⁴ E⁽⁵⁾/30 at h = 1e-3 with every |q̇| ≤ 1, and
// the loops' closure divided by h.
constexpr double kPowerTol = 2e-9;
// [1.5e-11] relative to max(1, |τ|): lagrangian.hpp's fourth-order differences (~1e-12 each).
constexpr double kLagrangeTol = 2e-10;
// [1.8e-15] emit → load: numbers read back bit for bit, port rotations to rounding (the emitter
// re-derives rpy; pitches beyond ±90° come back as an equivalent triple).
constexpr double kSameTol = 1e-14;
// [8e-14] URDF: relative to max(1, |τ|∞), the link frames moved onto the joint axes.
constexpr double kTorqueTol = 1e-12;

std::uint64_t envNumber(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  return std::strtoull(v, nullptr, 10);
}

/// What one model showed: its kind, the worst error of each check, and every problem.
struct Result {
  bool tree = false, loops = false, gears = false, modules = false, urdf = false, lagrangian = false;
  bool mixed = false, armature = false;  ///< modules at different levels; reflected rotor inertia (intermediate)
  double fk = 0, closure = 0, relation = 0, relation_position = 0, power = 0, lagrange = 0, structure = 0, emitted = 0;
  double urdf_fk = 0, urdf_tau = 0;
  std::vector<std::string> problems;
  void fail(const std::string& what) { problems.push_back(what); }
};

std::string str(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

/// The model of a scene file, as the CLI builds it.
struct Loaded {
  Scene scene;
  FlatGraph graph;
  Model model;
};

Loaded loadModel(const std::string& path) {
  Loaded l;
  l.scene = loadScene(path);
  l.graph = flatten(l.scene);
  l.model = compile(l.graph);
  return l;
}

// ----------------------------------------------------------------------------------------
// Forward kinematics of our own: a breadth-first walk over the joints present
// ----------------------------------------------------------------------------------------

Eigen::Isometry3d iso(const SE3& T) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = T.R;
  X.translation() = T.p;
  return X;
}

/// The motion of a joint at q in its parent port's frame: a turn about the axis, a slide along
/// it, or both (a screw).
Eigen::Isometry3d jointMotion(const FlatJoint& j, double q) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (j.type == JointType::Revolute || j.type == JointType::Screw)
    X.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  if (j.type == JointType::Prismatic) X.translation() = q * j.axis;
  if (j.type == JointType::Screw) X.translation() = j.pitch * q * j.axis;  // h·q along the axis
  return X;
}

double poseGap(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::max((a.linear() - b.linear()).cwiseAbs().maxCoeff(),
                  (a.translation() - b.translation()).cwiseAbs().maxCoeff());
}

/// Walks the present joints breadth-first from the ground (child = parent · P_p · X(q) · P_c⁻¹,
/// or backwards), compares every link with data.link_pose (forwardKinematics at q) and returns
/// the worst gap; `closure` gets the worst mismatch P_p·X(q) vs P_c over the joints not walked.
double checkKinematics(const Model& m, const FlatGraph& g, Data& data, const VecX& q, double& closure, Result& res) {
  forwardKinematics(m, data, q);
  std::vector<int> present;
  for (int k = 1; k < m.nlinks; ++k) present.push_back(m.link_joint[k]);
  for (const CutJoint& c : m.cuts) present.push_back(c.joint);
  std::vector<std::vector<int>> at(g.links.size());
  for (int j : present) {
    at[g.joints[j].parent_link].push_back(j);
    at[g.joints[j].child_link].push_back(j);
  }
  auto coordinate = [&](int j) {
    const int i = m.findCoordinate(g.joints[j].name);
    return i < 0 ? 0.0 : q[i];
  };
  std::vector<Eigen::Isometry3d> T(g.links.size(), Eigen::Isometry3d::Identity());
  std::vector<bool> reached(g.links.size(), false), walked(g.joints.size(), false);
  std::deque<int> queue{g.ground};
  reached[g.ground] = true;
  while (!queue.empty()) {
    const int l = queue.front();
    queue.pop_front();
    for (int j : at[l]) {
      const FlatJoint& fj = g.joints[j];
      const int other = fj.parent_link == l ? fj.child_link : fj.parent_link;
      if (reached[other]) continue;
      const Eigen::Isometry3d X = jointMotion(fj, coordinate(j));
      T[other] = fj.parent_link == l ? T[l] * iso(fj.parent_port) * X * iso(fj.child_port).inverse()
                                     : T[l] * iso(fj.child_port) * X.inverse() * iso(fj.parent_port).inverse();
      reached[other] = walked[j] = true;
      queue.push_back(other);
    }
  }
  closure = 0.0;
  for (int j : present) {
    if (walked[j]) continue;
    const FlatJoint& fj = g.joints[j];
    closure = std::max(closure, poseGap(T[fj.parent_link] * iso(fj.parent_port) * jointMotion(fj, coordinate(j)),
                                        T[fj.child_link] * iso(fj.child_port)));
  }
  double worst = 0.0;
  for (int k = 0; k < m.nlinks; ++k) {
    const int l = m.link_flat[k];
    if (!reached[l]) {
      res.fail("link " + m.link_name[k] + " is not reached by the joints present");
      continue;
    }
    worst = std::max(worst, poseGap(T[l], iso(data.link_pose[k])));
  }
  return worst;
}

// ----------------------------------------------------------------------------------------
// States
// ----------------------------------------------------------------------------------------

/// The coordinates on joint loops (their closure is nonlinear: small moves only).
std::vector<bool> onJointLoops(const Model& m) {
  std::vector<bool> on(m.nq, false);
  for (const LoopMap& l : m.loops)
    for (int i : l.q) on[i] = true;
  return on;
}

/// A random closed configuration: every coordinate of a tree anywhere (turns within ±π,
/// slides within ±0.3 m); the independent ones of a closed chain moved from q_init so that no
/// coordinate on a joint loop moves more than ~0.15 rad or 2 cm (an independent coordinate that
/// drives a loop through a gear train, by Γ at q_init, proportionally less), reached in four
/// steps, and the loops closed. False when they do not close.
bool randomState(const Model& m, Data& data, Draws& draws, VecX& q) {
  q = m.q_init;
  auto amplitude = [&](int i, bool loop) {
    return m.q_type[i] == JointType::Prismatic ? (loop ? 0.02 : 0.3) : (loop ? 0.15 : std::numbers::pi);
  };
  if (m.nc == 0) {
    for (int i = 0; i < m.nq; ++i) q[i] += draws.symmetric(amplitude(i, false));
    return true;
  }
  const std::vector<bool> on = onJointLoops(m);
  loopVelocityMap(m, data, q);
  VecX delta = VecX::Zero(m.nq);
  for (size_t k = 0; k < m.independent.size(); ++k) {
    const int u = m.independent[k];
    double gain = on[u] ? 1.0 : 0.0;  // the largest rate of a loop coordinate per unit rate of u
    for (size_t j = 0; j < m.dependent.size(); ++j)
      if (on[m.dependent[j]]) gain = std::max(gain, std::abs(data.gamma(j, k)));
    const double a = gain > 0.0 ? std::min(amplitude(u, false), amplitude(u, true) / gain) : amplitude(u, false);
    delta[u] = draws.symmetric(a);
  }
  for (int step = 1; step <= 4; ++step) {
    for (int i : m.independent) q[i] = m.q_init[i] + 0.25 * step * delta[i];
    solveLoops(m, data, q, 1e-13, 50);
  }
  return loopResidual(m, data, q) <= 1e-11;
}

/// Total energy E = ½ q̇ᵀ(M + A)q̇ + V: M from the body Jacobians, A the armature, V gravity.
double energy(const Model& m, Data& data, const VecX& q, const VecX& qd) {
  const MatX M = testing::massMatrix(m, data, q);
  double T = 0.5 * qd.dot(M * qd);
  if (m.armature.size() > 0) T += 0.5 * qd.dot(m.armature * qd);
  return T + testing::potentialEnergy(m, data, q);
}

/// Power balance along q_u(t) = q_u + t q̇_u + ½ t² q̈_u through closed configurations:
/// |τ_u·q̇_u − dE/dt| against Σ|τ_k q̇_k| (or the stencil's rounding when that is smaller),
/// dE/dt = (E(−2h) − 8E(−h) + 8E(h) − E(2h)) / 12h.
double powerBalance(const Model& m, Data& data, const VecX& q0, Draws& draws, Result& res) {
  const int nu = static_cast<int>(m.independent.size());
  VecX qd_u(nu), qdd_u(nu);
  for (int k = 0; k < nu; ++k) qd_u[k] = draws.symmetric(1.0), qdd_u[k] = draws.symmetric(1.0);
  if (m.nc > 0 && nu > 0) {
    // No coordinate faster than 1 (rad or m) per second, nor accelerated by more than 1 per s²
    // through Γ (a gear ratio or a linkage's gain): the stencil's error grows as (h q̇)⁴.
    VecX q = q0;
    loopVelocityMap(m, data, q);
    qd_u /= std::max(1.0, (data.gamma * qd_u).cwiseAbs().maxCoeff());
    qdd_u /= std::max(1.0, (data.gamma * qdd_u).cwiseAbs().maxCoeff());
  }
  // The state at time t: independent coordinates on the parabola, loops closed, q̇ = [q̇_u; Γ q̇_u].
  auto state = [&](double t, VecX& q, VecX& qd) {
    q = q0;
    qd = VecX::Zero(m.nq);
    for (int k = 0; k < nu; ++k) {
      const int i = m.independent[k];
      q[i] = q0[i] + t * qd_u[k] + 0.5 * t * t * qdd_u[k];
      qd[i] = qd_u[k] + t * qdd_u[k];
    }
    if (m.nc == 0) return;
    const LoopSolveResult r = solveLoops(m, data, q, 1e-14, 50);
    if (r.residual > 1e-12)
      res.fail("power balance: the loops do not close at t = " + str(t) + " (residual " + str(r.residual) + ")");
    loopVelocityMap(m, data, q);
    completeVelocity(m, data, qd);
  };
  const double h = 1e-3;
  double E[5] = {0, 0, 0, 0, 0};
  VecX q, qd;
  for (int s : {-2, -1, 1, 2}) {
    state(s * h, q, qd);
    E[s + 2] = energy(m, data, q, qd);
  }
  const double dEdt = (E[0] - 8 * E[1] + 8 * E[3] - E[4]) / (12 * h);
  state(0.0, q, qd);
  VecX qdd = VecX::Zero(m.nq), tau_u(nu);
  for (int k = 0; k < nu; ++k) qdd[m.independent[k]] = qdd_u[k];
  if (m.nc == 0) {
    rnea(m, data, q, qd, qdd);
    for (int k = 0; k < nu; ++k) tau_u[k] = data.tau[m.independent[k]];
  } else {
    loopVelocityMap(m, data, q);
    loopAccelerationBias(m, data, q, qd);
    const VecX qdd_v = data.gamma * qdd_u + data.gamma_bias;  // q̈_v = Γ q̈_u + γ
    for (size_t k = 0; k < m.dependent.size(); ++k) qdd[m.dependent[k]] = qdd_v[k];
    closedChainInverseDynamics(m, data, q, qd, qdd, tau_u);
  }
  // Allowed: kPowerTol of the largest single actuator power (so that cancelling terms do not
  // hide an error), plus ten times the stencil's rounding, (1 + 8 + 8 + 1)/12 · ε max|E| / h
  // (a model whose actuators do no work).
  const double power = tau_u.dot(qd_u);
  const double noise = 1.5 * std::numeric_limits<double>::epsilon() *
                       std::max({std::abs(E[0]), std::abs(E[1]), std::abs(E[3]), std::abs(E[4])}) / h;
  const double scale = std::max({tau_u.cwiseProduct(qd_u).cwiseAbs().sum(), 10.0 * noise / kPowerTol, 1e-300});
  const double rel = std::abs(power - dEdt) / scale;
  if (!(rel <= kPowerTol))
    res.fail("power balance: τ_u·q̇_u = " + str(power) + " W but dE/dt = " + str(dEdt) + " W (relative " + str(rel) +
             ")");
  return rel;
}

/// RNEA against the Lagrangian at a random state of a tree (every coordinate free).
double lagrangian(const Model& m, Data& data, Draws& draws, Result& res) {
  VecX q = m.q_init, qd(m.nq), qdd(m.nq);
  for (int i = 0; i < m.nq; ++i) {
    q[i] += draws.symmetric(m.q_type[i] == JointType::Prismatic ? 0.3 : std::numbers::pi);
    qd[i] = draws.symmetric(1.0);
    qdd[i] = draws.symmetric(2.0);
  }
  rnea(m, data, q, qd, qdd);
  const VecX tau = data.tau;
  VecX reference = testing::lagrangianTorque(m, data, q, qd, qdd);
  if (m.armature.size() > 0) reference += m.armature * qdd;  // T gains ½ q̇ᵀAq̇, A constant
  const double rel = (tau - reference).norm() / std::max(1.0, reference.norm());
  if (!(rel <= kLagrangeTol)) res.fail("RNEA differs from the Lagrangian by " + str(rel) + " (relative)");
  return rel;
}

/// The generator's relations (gear meshes' no-slip, planar loops' turns) of the elements
/// present (a transmission's module at the low level): for the rates, |Σ c_j q̇_j| / Σ|c_j q̇_j|
/// (the worst into res.relation); for the displacements from q_init, |Σ c_j Δq_j| against
/// Σ|c_j| max(|Δq_j|, 0.1) (the worst into res.relation_position).
void relations(const GeneratedScene& gen, const Model& m, const VecX& q, const VecX& qd, Result& res) {
  for (const testing::RateRelation& r : gen.relations) {
    const int mod = m.findModule(r.module);
    if (r.low_only && (mod < 0 || m.module_level[mod] != Level::Low)) continue;
    double rate = 0, rate_scale = 0, pos = 0, pos_scale = 0;
    for (const auto& [name, c] : r.terms) {
      const int i = m.findCoordinate(name);
      if (i < 0) {
        res.fail(r.what + ": joint " + name + " is not a coordinate");
        return;
      }
      rate += c * qd[i], rate_scale += std::abs(c * qd[i]);
      pos += c * (q[i] - m.q_init[i]), pos_scale += std::abs(c) * std::max(std::abs(q[i] - m.q_init[i]), 0.1);
    }
    const double e_rate = std::abs(rate) / std::max(rate_scale, 1e-300);
    const double e_pos = std::abs(pos) / std::max(pos_scale, 1e-300);
    if (!(e_rate <= kRateTol))
      res.fail(r.what + ": its rate relation is off by " + str(e_rate) + " (relative: a mesh slips or a loop is off)");
    if (!(e_pos <= kPositionTol)) res.fail(r.what + ": its relation is off by " + str(e_pos) + " in the positions");
    res.relation = std::max(res.relation, e_rate);
    res.relation_position = std::max(res.relation_position, e_pos);
  }
}

// ----------------------------------------------------------------------------------------
// The same model after emit → load, and through URDF
// ----------------------------------------------------------------------------------------

/// Differences between a model and its reload, structure and numbers (the worst into
/// res.structure), and their FK at q (the worst returned).
double sameModel(const Model& a, const Model& b, const VecX& q, const std::string& how, Result& res) {
  auto differ = [&](const std::string& what) { res.fail(how + ": " + what); };
  if (a.nlinks != b.nlinks || a.nq != b.nq || a.ncut != b.ncut || a.ngear != b.ngear || a.dof != b.dof) {
    differ("sizes differ (links " + std::to_string(a.nlinks) + "/" + std::to_string(b.nlinks) + ", coordinates " +
           std::to_string(a.nq) + "/" + std::to_string(b.nq) + ")");
    return 1.0;
  }
  if (a.link_name != b.link_name || a.q_name != b.q_name || a.independent != b.independent) {
    differ("names or independent coordinates differ");
    return 1.0;
  }
  double worst = 0.0;
  for (int k = 0; k < a.nlinks; ++k) {
    if (a.link_mass[k] != b.link_mass[k]) differ("mass of " + a.link_name[k]);
    const double J = (a.link_inertia[k] - b.link_inertia[k]).cwiseAbs().maxCoeff() /
                     std::max(1.0, a.link_inertia[k].cwiseAbs().maxCoeff());
    const double S = (a.link_S[k] - b.link_S[k]).cwiseAbs().maxCoeff();
    const double M = poseGap(iso(a.link_M[k]), iso(b.link_M[k]));
    res.structure = std::max({res.structure, J, S, M});
    if (J > kSameTol || S > kSameTol || M > kSameTol)
      differ("inertia, joint screw or placement of " + a.link_name[k] + " (" + str(std::max({J, S, M})) + ")");
  }
  for (int i = 0; i < a.nq; ++i)
    if (a.q_lower[i] != b.q_lower[i] || a.q_upper[i] != b.q_upper[i] || a.q_velocity[i] != b.q_velocity[i] ||
        a.q_effort[i] != b.q_effort[i] || a.q_actuation[i] != b.q_actuation[i] ||
        a.q_friction[i].viscous != b.q_friction[i].viscous || a.q_friction[i].coulomb != b.q_friction[i].coulomb)
      differ("limits, actuation or friction of " + a.q_name[i]);
  if (a.nq > 0 && (a.q_init - b.q_init).cwiseAbs().maxCoeff() > 1e-12) differ("assembly configuration");
  for (int n = 0; n < a.ngear; ++n)
    for (size_t c = 0; c < a.gear_loops[n].k.size(); ++c)
      if (c >= b.gear_loops[n].k.size() || std::abs(a.gear_loops[n].k[c] - b.gear_loops[n].k[c]) > kSameTol)
        differ("gear loop " + a.gear_loops[n].name);
  if (a.armature.size() != b.armature.size() ||
      (a.armature.size() > 0 &&
       (a.armature - b.armature).cwiseAbs().maxCoeff() > kSameTol * (1 + a.armature.cwiseAbs().maxCoeff())))
    differ("armature");
  Data da(a), db(b);
  forwardKinematics(a, da, q);
  forwardKinematics(b, db, q);
  for (int k = 0; k < a.nlinks; ++k) {
    const double e = poseGap(iso(da.link_pose[k]), iso(db.link_pose[k]));
    worst = std::max(worst, e);
    if (e > kFkTol) differ("pose of " + a.link_name[k] + " at a random configuration (" + str(e) + ")");
  }
  return worst;
}

/// Emit → load twice: saveScene into a new file (merged into the generated text), and the
/// emitter's own text (the generated file gone); each reloads to the same model, and saving
/// the reload again changes no file.
double emitAndReload(const Loaded& l, const std::string& dir, const VecX& q, Result& res) {
  double worst = 0.0;
  const std::string saved = dir + "/saved.yaml", emitted = dir + "/emitted.yaml";
  fs::remove(saved);
  fs::remove(emitted);
  saveScene(l.scene, saved);
  const Loaded a = loadModel(saved);
  worst = std::max(worst, sameModel(l.model, a.model, q, "saved and reloaded", res));
  fs::remove(l.scene.path);  // no file to merge into: the emitter's own text
  const SavePlan plan = planSave(l.scene, emitted);
  if (plan.files.size() != 1 || plan.files[0].comments_kept)
    res.fail("the fresh emission is not one file written afresh");
  writeSave(plan);
  const Loaded b = loadModel(emitted);
  worst = std::max(worst, sameModel(l.model, b.model, q, "emitted and reloaded", res));
  for (const PlannedFile& f : planSave(b.scene, emitted).files)
    if (f.state != PlannedFile::State::Unchanged) res.fail("saving the reloaded scene again would change " + f.path);
  return worst;
}

/// A name as URDF import keeps it: '.' and '/' (ports and modules in scenes) become '_'.
std::string urdfName(std::string name) {
  std::replace(name.begin(), name.end(), '/', '_');
  std::replace(name.begin(), name.end(), '.', '_');
  return name;
}

/// URDF export → import: the same pose of every link (its URDF frame F_k = L_k · urdfFrameOf)
/// and the same torques at a random state, coordinates matched by name.
void throughUrdf(const Loaded& l, const std::string& dir, const VecX& q, Draws& draws, Result& res) {
  const Model& a = l.model;
  ExportOptions options;
  options.name = l.scene.top.name;
  options.output_dir = dir;
  ExportReport report;
  const std::string path = dir + "/robot.urdf";
  std::ofstream(path) << exportUrdf(a, l.graph, options, report);
  const Scene back = importUrdf(path);
  const Model b = compile(flatten(back));
  if (b.nq != a.nq) {
    res.fail("URDF: " + std::to_string(b.nq) + " coordinates come back of " + std::to_string(a.nq));
    return;
  }
  VecX qb(b.nq), qd(a.nq), qdd(a.nq), qdb(b.nq), qddb(b.nq);
  for (int i = 0; i < a.nq; ++i) qd[i] = draws.symmetric(1.0), qdd[i] = draws.symmetric(2.0);
  std::vector<int> of(b.nq, -1);
  for (int i = 0; i < b.nq; ++i) {
    for (int k = 0; k < a.nq; ++k)
      if (urdfName(a.q_name[k]) == b.q_name[i]) of[i] = k;
    if (of[i] < 0) {
      res.fail("URDF: joint " + b.q_name[i] + " is not in the model");
      return;
    }
    qb[i] = q[of[i]], qdb[i] = qd[of[i]], qddb[i] = qdd[of[i]];
  }
  Data da(a), dbb(b);
  forwardKinematics(a, da, q);
  forwardKinematics(b, dbb, qb);
  for (int k = 0; k < a.nlinks; ++k) {
    const int f = b.findFrame(urdfName(a.link_name[k]));
    if (f < 0) {
      res.fail("URDF: link " + a.link_name[k] + " is missing");
      continue;
    }
    const double e = poseGap(iso(da.link_pose[k] * urdfFrameOf(a, k)), iso(framePose(b, dbb, f)));
    res.urdf_fk = std::max(res.urdf_fk, e);
    if (e > kFkTol) res.fail("URDF: pose of " + a.link_name[k] + " differs by " + str(e));
  }
  rnea(a, da, q, qd, qdd);
  rnea(b, dbb, qb, qdb, qddb);
  double e = 0.0;
  for (int i = 0; i < b.nq; ++i) e = std::max(e, std::abs(dbb.tau[i] - da.tau[of[i]]));
  e /= std::max(1.0, a.nq > 0 ? da.tau.cwiseAbs().maxCoeff() : 0.0);
  res.urdf_tau = e;
  if (e > kTorqueTol) res.fail("URDF: torques differ by " + str(e) + " (relative)");
}

// ----------------------------------------------------------------------------------------
// One model
// ----------------------------------------------------------------------------------------

Result checkModel(const GeneratedScene& gen, const std::string& dir) {
  Result res;
  res.modules = gen.submodules > 0;
  const std::string path = dir + "/scene.yaml";
  std::ofstream(path) << gen.text;
  Loaded l;
  try {
    l = loadModel(path);
  } catch (const std::exception& e) {
    res.fail(std::string("the loader refuses the generated scene: ") + e.what());
    return res;
  }
  const Model& m = l.model;
  res.tree = m.ncut == 0 && m.ngear == 0;
  res.mixed =
      std::any_of(m.module_level.begin(), m.module_level.end(), [&](Level v) { return v != m.module_level[0]; });
  res.armature = m.armature.size() > 0 && m.armature.cwiseAbs().maxCoeff() > 0.0;
  res.loops = m.ncut > 0;
  res.gears = m.ngear > 0;
  if (m.actuated != Actuated::Exact) res.fail("the actuators do not determine the motion exactly");
  Draws draws(gen.seed ^ 0x9E3779B97F4A7C15ULL);
  Data data(m);
  try {
    VecX q;
    if (!randomState(m, data, draws, q)) res.fail("the loops do not close at a random state");
    res.fk = checkKinematics(m, l.graph, data, q, res.closure, res);
    if (res.fk > kFkTol) res.fail("forward kinematics differs from the walk by " + str(res.fk));
    if (res.closure > kClosureTol) res.fail("a loop stays open by " + str(res.closure));
    VecX qd = VecX::Zero(m.nq);
    for (int i : m.independent) qd[i] = draws.symmetric(1.0);
    if (m.nc > 0) {
      loopVelocityMap(m, data, q);
      completeVelocity(m, data, qd);
    }
    relations(gen, m, q, qd, res);
    res.power = powerBalance(m, data, q, draws, res);
    if (res.tree) {
      res.lagrange = lagrangian(m, data, draws, res);
      res.lagrangian = true;
    }
    res.emitted = emitAndReload(l, dir, q, res);
    const bool screw = std::find(m.q_type.begin(), m.q_type.end(), JointType::Screw) != m.q_type.end();
    if (res.tree && m.armature.size() == 0 && !screw) {  // URDF holds neither armature nor screws
      throughUrdf(l, dir, q, draws, res);
      res.urdf = true;
    }
  } catch (const std::exception& e) {
    res.fail(std::string("threw: ") + e.what());
  }
  return res;
}

/// Worst values and counts over a run.
struct Tally {
  int models = 0, passed = 0, trees = 0, loops = 0, gears = 0, modules = 0, urdf = 0, lagrangian = 0;
  int mixed = 0, armature = 0;
  std::map<std::string, int> kinds;  ///< features by kind (GeneratedScene::kinds)
  double fk = 0, closure = 0, relation = 0, relation_position = 0, power = 0, lagrange = 0, structure = 0, emitted = 0;
  double urdf_fk = 0, urdf_tau = 0;
  std::vector<std::uint64_t> failed;
  /// Counts every model; the worst errors over the models that passed (a failure is reported by seed).
  void add(const Result& r, const GeneratedScene& gen) {
    ++models;
    mixed += r.mixed, armature += r.armature;
    for (const std::string& k : gen.kinds) ++kinds[k];
    trees += r.tree, loops += r.loops, gears += r.gears, modules += r.modules, urdf += r.urdf,
        lagrangian += r.lagrangian;
    if (!r.problems.empty()) return;
    ++passed;
    fk = std::max(fk, r.fk), closure = std::max(closure, r.closure), relation = std::max(relation, r.relation);
    power = std::max(power, r.power), lagrange = std::max(lagrange, r.lagrange), emitted = std::max(emitted, r.emitted);
    structure = std::max(structure, r.structure), relation_position = std::max(relation_position, r.relation_position);
    urdf_fk = std::max(urdf_fk, r.urdf_fk), urdf_tau = std::max(urdf_tau, r.urdf_tau);
  }
};

TEST(RandomModels, EveryGeneratedModelLoadsKeepsItsKinematicsPowerBalanceAndLagrangianAndRoundTrips) {
  const std::uint64_t count = envNumber("RSTATION_RANDOM_MODELS", 100);
  const std::uint64_t first = envNumber("RSTATION_RANDOM_MODELS_FIRST", 1);
  rs::test::TempDir dir("rstation_random_models_");
  const fs::path keep = fs::path(RSTATION_BINARY_DIR) / "random_model_test";
  // RSTATION_RANDOM_MODELS_KEEP=1: every scene file is kept, not only the failing ones.
  const bool keep_all = envNumber("RSTATION_RANDOM_MODELS_KEEP", 0) != 0;
  std::error_code ec;
  fs::remove_all(keep, ec);  // the scenes of an earlier run
  Tally t;
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    const GeneratedScene gen = testing::generateScene(seed);
    const Result r = checkModel(gen, fs::path(dir.path("scene.yaml")).parent_path().string());
    t.add(r, gen);
    if (keep_all) {
      fs::create_directories(keep);
      std::ofstream(keep / ("seed_" + std::to_string(seed) + ".yaml")) << gen.text;
    }
    if (r.problems.empty()) continue;
    t.failed.push_back(seed);
    if (t.failed.size() > 20) continue;  // the first twenty in full, the others by seed
    fs::create_directories(keep);
    const std::string file = (keep / ("seed_" + std::to_string(seed) + ".yaml")).string();
    std::ofstream(file) << gen.text;
    std::string what;
    for (size_t i = 0; i < r.problems.size() && i < 8; ++i) what += "\n  - " + r.problems[i];
    ADD_FAILURE() << gen.summary() << "\n  scene written to " << file
                  << " (regenerate: RSTATION_RANDOM_MODELS=1 RSTATION_RANDOM_MODELS_FIRST=" << seed << ")" << what;
  }
  std::cout << "[ random models ] " << t.models << " models, seeds " << first << "–" << first + count - 1 << ": "
            << t.passed << " passed, " << t.failed.size() << " failed; trees " << t.trees << ", loops " << t.loops
            << ", gears " << t.gears << ", modules " << t.modules << " (mixed levels " << t.mixed << ", armature "
            << t.armature << "); Lagrangian on " << t.lagrangian << ", URDF round trips " << t.urdf << "\n";
  std::cout << "[ random models ] features:";
  for (const auto& [k, n] : t.kinds) std::cout << " " << k << " " << n << ",";
  std::cout << "\n"
            << "[ random models ] worst over the models that passed: FK " << str(t.fk) << ", loop closure "
            << str(t.closure) << ", relations (no slip, loop turns) " << str(t.relation) << " in the rates, "
            << str(t.relation_position) << " in the positions, power balance " << str(t.power) << ", Lagrangian "
            << str(t.lagrange) << ", emit/reload FK " << str(t.emitted) << " (placements, screws, inertias "
            << str(t.structure) << "), URDF pose " << str(t.urdf_fk) << ", URDF torque " << str(t.urdf_tau) << "\n";
  std::string seeds;
  for (size_t i = 0; i < t.failed.size() && i < 100; ++i) seeds += (i ? " " : "") + std::to_string(t.failed[i]);
  EXPECT_TRUE(t.failed.empty()) << t.failed.size() << " failing seeds: " << seeds;
  // The CI run covers every kind of model.
  if (count >= 100) {
    EXPECT_GT(t.trees, 0);
    EXPECT_GT(t.loops, 0);
    EXPECT_GT(t.gears, 0);
    EXPECT_GT(t.modules, 0);
  }
}

/// FNV-1a, 64 bits.
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 14695981039346656037ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

TEST(RandomModels, TheSceneIsAFunctionOfTheSeedAlone) {
  // std::mt19937_64's 10000th output is fixed by the standard ([rand.predef]): the raw draws,
  // and so the text, are the same on every machine.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ULL);
  EXPECT_EQ(testing::generateScene(17).text, testing::generateScene(17).text);
  EXPECT_NE(testing::generateScene(17).text, testing::generateScene(18).text);
  // The text of seeds 1–20 (96,707 bytes), hashed, as the generator writes it: the same with
  // g++ 12 at -O0, -O1 and -O3 -march=native -ffp-contract=fast, and with clang++ 14 at -O2
  // (x86-64; not under -ffast-math, which may turn a division into a product by the reciprocal).
  // An edit of the generator changes it on purpose: then write the new value here, and what
  // seed S means has changed.
  std::string all;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) all += testing::generateScene(seed).text;
  EXPECT_EQ(all.size(), 96707u);
  EXPECT_EQ(fnv1a(all), 175775900236694306ULL) << "the generator's text of seeds 1–20 changed";
  Draws d(5);
  for (int i = 0; i < 1000; ++i) {
    const std::int64_t x = d.range(-3, 3);
    EXPECT_TRUE(x >= -3 && x <= 3);
    const double u = d.unit();
    EXPECT_TRUE(u >= 0.0 && u < 1.0);
  }
}

}  // namespace
}  // namespace rs
