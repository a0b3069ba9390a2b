// The elastic transmissions of a scene's drives: reducer stiffness from the catalogue, at the
// joint (intermediate level) or spread over the gear train's output meshes (low level).
#include "engine/design/elastic_drives.hpp"

#include "engine/design/sizing.hpp"
#include "engine/solve/forward_dynamics.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace rs {

namespace {

/// Level of the module holding coordinate q's joint.
Level coordinateLevel(const Model& m, int q) {
  const int k = m.q_link[q];
  if (k < 0 || k >= static_cast<int>(m.link_module.size())) return Level::High;
  const int module = m.link_module[k];
  return module >= 0 && module < static_cast<int>(m.module_level.size()) ? m.module_level[module] : Level::High;
}

/// The gear loops of the train a motor coordinate drives: loops reached from the motor through
/// shared transmission coordinates (a main coordinate ends the train there), each with its depth
/// (1: a loop holding the motor coordinate).
std::vector<std::pair<int, int>> trainLoops(const Model& m, int motor_q) {
  std::vector<std::pair<int, int>> out;
  std::vector<int> loop_depth(m.gear_loops.size(), 0);
  std::set<int> seen_q{motor_q};
  std::vector<int> frontier{motor_q};
  for (int depth = 1; !frontier.empty(); ++depth) {
    std::vector<int> next;
    for (size_t g = 0; g < m.gear_loops.size(); ++g) {
      if (loop_depth[g] > 0) continue;
      const std::vector<int>& qs = m.gear_loops[g].q;
      const bool touches = std::any_of(frontier.begin(), frontier.end(),
                                       [&](int f) { return std::find(qs.begin(), qs.end(), f) != qs.end(); });
      if (!touches) continue;
      loop_depth[g] = depth;
      out.emplace_back(static_cast<int>(g), depth);
      for (int c : qs)
        if (m.q_role[c] != Role::Main && seen_q.insert(c).second) next.push_back(c);
    }
    frontier = next;
  }
  return out;
}

/// Inertia about coordinate q with every other coordinate locked, rotor armature left out, at q_init.
double lockedInertia(const Model& m, int q) {
  Data data(m);
  MatX M;
  massMatrix(m, data, m.q_init, M);
  double J = M(q, q);
  if (m.armature.size() > 0) J -= m.armature(q, q);
  return J;
}

}  // namespace

double heldStiffness(Plant& plant, int q) {
  const Model& m = plant.model;
  const int ny = plant.ny(), nu = plant.nu;
  VecX qq = m.q_init, qd = VecX::Zero(m.nq), ydd(ny);
  const VecX y = plant.stateOf(qq), yd = VecX::Zero(ny);
  VecX tau = VecX::Zero(plant.actuator.size());
  plant.accelerations(y, yd, tau, qq, qd, ydd);  // closes the loops and fills Γ̃ at q_init
  const MatX& G = plant.dynamics.gamma_full;    // nq × nu, q̇ = Γ̃ q̇_u
  // K_y = Σ_g K_g (Γ̃ᵀk_g)(Γ̃ᵀk_g)ᵀ over the meshes (δ_g = k_g·q − offset), and for each elastic
  // joint K1 (e_θ − Γ̃ᵀe_q)(…)ᵀ on its deflection θ − q.
  MatX K = MatX::Zero(ny, ny);
  for (size_t n = 0; n < plant.meshes.size(); ++n) {
    const GearLoop& g = plant.meshes[n];
    VecX a = VecX::Zero(ny);
    for (size_t i = 0; i < g.q.size(); ++i) a.head(nu) += g.k[i] * G.row(g.q[i]).transpose();
    K += plant.mesh_springs[n].stiffness * a * a.transpose();
  }
  for (int e = 0; e < plant.ne; ++e) {
    VecX a = VecX::Zero(ny);
    a[nu + e] = 1.0;
    a.head(nu) -= G.row(plant.joints[e].q).transpose();
    K += plant.joints[e].compliance.stiffness(0.0) * a * a.transpose();
  }
  std::vector<bool> held(ny, false);
  for (int a : plant.actuator) held[a] = true;
  std::vector<int> free;
  for (int i = 0; i < ny; ++i)
    if (!held[i]) free.push_back(i);
  const int nf = static_cast<int>(free.size());
  if (nf == 0) return std::numeric_limits<double>::infinity();
  MatX Kff(nf, nf);
  VecX g(nf);
  for (int r = 0; r < nf; ++r) {
    for (int c = 0; c < nf; ++c) Kff(r, c) = K(free[r], free[c]);
    g[r] = free[r] < nu ? G(q, free[r]) : 0.0;  // θ does not move q directly
  }
  if (g.cwiseAbs().maxCoeff() < 1e-14) return std::numeric_limits<double>::infinity();
  // A torque T on q is the force gᵀT on y_f; K_ff Δy_f = gᵀT; Δq = g Δy_f = (g K_ff⁻¹ gᵀ) T.
  const Eigen::FullPivLU<MatX> lu(Kff);
  if (lu.rank() < nf) return 0.0;  // a free coordinate no elastic element holds: no static stiffness
  const double compliance = g.dot(lu.solve(g));
  return compliance > 0.0 ? 1.0 / compliance : std::numeric_limits<double>::infinity();
}

ElasticDrives elasticDrives(const Scene& scene, const Model& model, const Catalog& catalog,
                            const ElasticDriveOptions& options) {
  ElasticDrives out;
  struct LowAxis {
    size_t axis;            // into out.axes
    int q;                  // the joint's coordinate
    std::vector<int> rows;  // into out.spec.meshes
  };
  std::vector<LowAxis> low;
  const double zeta = options.damping_ratio;
  for (const SizingAxis& a : sizingAxes(scene)) {
    if (a.reducer.empty()) continue;
    const Reducer* reducer = catalog.findReducer(a.reducer);
    if (!reducer) {
      out.notes.push_back(a.joint + ": rigid, its reducer '" + a.reducer + "' is not in the catalogue");
      continue;
    }
    if (!(reducer->stiffness.k1 > 0.0)) {
      out.notes.push_back(a.joint + ": rigid, the catalogue states no stiffness for " + a.reducer);
      continue;
    }
    const int q = model.findCoordinate(a.joint);
    if (q < 0) {
      out.notes.push_back(a.joint + ": not a coordinate at the levels in force");
      continue;
    }
    ElasticAxis axis;
    axis.joint = a.joint;
    axis.reducer = a.reducer;
    axis.level = coordinateLevel(model, q);
    axis.stiffness = reducer->stiffness;
    if (axis.level == Level::Kinematic || (axis.level == Level::High && !options.elastic_high)) continue;
    axis.link_inertia = lockedInertia(model, q);
    // c = 2 ζ √(K1 J_l): ζ of the joint's inertia on the reducer, its motor held, the others locked.
    axis.damping = 2.0 * zeta * std::sqrt(axis.stiffness.k1 * std::max(axis.link_inertia, 0.0));
    if (axis.level == Level::High || axis.level == Level::Intermediate) {
      const bool actuated = std::find(model.independent.begin(), model.independent.end(), q) != model.independent.end();
      if (!actuated) {
        out.notes.push_back(a.joint + ": rigid, not an actuated coordinate at the levels in force");
        continue;
      }
      ElasticJoint j;
      j.name = a.joint;
      j.q = q;
      const PiecewiseStiffness& k = reducer->stiffness;
      j.compliance = TorsionalCompliance{k.k1, k.k2, k.k3, k.t1, k.t2, axis.damping};
      // The motor side: the model's reflected rotor inertia (intermediate level); without one (the
      // high level) the catalogue's, A = N² (J_motor + J_reducer input).
      const bool armature = model.armature.size() > 0 && model.armature(q, q) > 0.0;
      if (!armature) {
        const ServoMotor* motor = a.motor.empty() ? nullptr : catalog.findMotor(a.motor);
        const double N = a.ratio > 0.0 ? a.ratio : reducer->ratio;
        const double A = N * N * ((motor ? motor->rotor_inertia : 0.0) + reducer->input_inertia);
        if (!(A > 0.0)) {
          out.notes.push_back(a.joint + ": rigid, no motor-side inertia (no rotor in the scene or the catalogue)");
          continue;
        }
        j.motor_inertia = A;
      }
      out.spec.joints.push_back(j);
      out.axes.push_back(axis);
      continue;
    }
    // Low level: the train from the drive's motor; its meshes holding the joint's coordinate (the
    // output stage), else the train's last meshes (a joint driven on through a linkage).
    int motor_q = -1;
    for (const MotorRotor& r : model.motors)
      if (!a.rotor_link.empty() && model.link_name[r.link] == a.rotor_link) motor_q = r.q;
    if (motor_q < 0) {
      out.notes.push_back(a.joint + ": rigid, no motor rotor drives it at the levels in force");
      continue;
    }
    const std::vector<std::pair<int, int>> train = trainLoops(model, motor_q);
    // One mesh per train: where the train first reaches the joint (a planetary stage's sun–planet
    // mesh, not its ring too: a planet between two springs would vibrate at kHz, beyond what the
    // fixed-step integration and the reducer's catalogue stiffness resolve).
    std::vector<int> chosen;
    int deepest = 0, reach = 0;
    for (const auto& [g, depth] : train) {
      const std::vector<int>& qs = model.gear_loops[g].q;
      if (std::find(qs.begin(), qs.end(), q) != qs.end() && (reach == 0 || depth < reach)) reach = depth, chosen = {g};
      deepest = std::max(deepest, depth);
    }
    if (chosen.empty())
      for (const auto& [g, depth] : train)
        if (depth == deepest && chosen.empty()) chosen.push_back(g);
    LowAxis la{out.axes.size(), q, {}};
    for (int g : chosen) {
      const bool taken = std::any_of(out.spec.meshes.begin(), out.spec.meshes.end(),
                                     [&](const ElasticMesh& e) { return e.gear_loop == g; });
      if (taken) continue;  // shared with an earlier drive's train: that drive's
      la.rows.push_back(static_cast<int>(out.spec.meshes.size()));
      out.spec.meshes.push_back(ElasticMesh{g, 1.0, 0.0});
      axis.meshes.push_back(model.gear_loops[g].name);
    }
    if (la.rows.empty()) {
      out.notes.push_back(a.joint + ": rigid, no gear mesh of its train is free to be made elastic");
      continue;
    }
    out.axes.push_back(axis);
    low.push_back(la);
  }
  if (low.empty()) return out;

  // Scale each low-level axis's meshes by one factor s: with the others fixed, the joint's
  // compliance 1/K_q is g K_ff⁻¹ gᵀ and K_ff is linear in s, so K_q = s K_q(1) and
  // s = K1 / K_q(1). Axes coupled through the train (a wrist's differential) make K_q depend a
  // little on the other axes' factors: s ← s K1 / K_q repeated until every axis is within 1e-9.
  Plant plant(model, out.spec);
  for (int iteration = 0; iteration < 30; ++iteration) {
    double worst = 0.0;
    for (const LowAxis& la : low) {
      const double target = out.axes[la.axis].stiffness.k1;
      const double k = heldStiffness(plant, la.q);
      if (!(k > 0.0) || !std::isfinite(k))
        throw std::runtime_error("elastic drives: the meshes of " + out.axes[la.axis].joint +
                                 " do not hold it with its motor held (static stiffness " + std::to_string(k) + ")");
      const double s = target / k;
      worst = std::max(worst, std::abs(s - 1.0));
      for (int r : la.rows) plant.mesh_springs[r].stiffness *= s;
    }
    if (worst < 1e-9) break;
  }
  // Stiffness-proportional damping c_g = (c / K1) K_g: the joint sees c with its motor held.
  for (const LowAxis& la : low) {
    ElasticAxis& axis = out.axes[la.axis];
    axis.mesh_scale = plant.mesh_springs[la.rows.front()].stiffness;
    for (int r : la.rows) {
      out.spec.meshes[r].stiffness = plant.mesh_springs[r].stiffness;
      out.spec.meshes[r].damping = axis.damping / axis.stiffness.k1 * plant.mesh_springs[r].stiffness;
    }
  }
  return out;
}

}  // namespace rs
