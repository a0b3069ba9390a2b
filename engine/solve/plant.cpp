// The virtual plant: elastic joints and meshes on a compiled model.
#include "engine/solve/plant.hpp"

#include "engine/solve/loops.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rs {

double TorsionalCompliance::torque(double d) const {
  const double a = std::abs(d), s = d < 0 ? -1.0 : 1.0;
  if (k2 <= 0.0 || t1 <= 0.0) return k1 * d;
  // δ1 = T1/K1, δ2 = δ1 + (T2 − T1)/K2: τ = K1 δ, T1 + K2 (δ − δ1), T2 + K3 (δ − δ2)
  const double d1 = t1 / k1;
  if (a <= d1) return k1 * d;
  const bool third = k3 > 0.0 && t2 > t1;
  const double d2 = third ? d1 + (t2 - t1) / k2 : 1e300;
  if (a <= d2) return s * (t1 + k2 * (a - d1));
  return s * (t2 + k3 * (a - d2));
}

double TorsionalCompliance::stiffness(double d) const {
  const double a = std::abs(d);
  if (k2 <= 0.0 || t1 <= 0.0) return k1;
  const double d1 = t1 / k1;
  if (a <= d1) return k1;
  const bool third = k3 > 0.0 && t2 > t1;
  const double d2 = third ? d1 + (t2 - t1) / k2 : 1e300;
  return a <= d2 ? k2 : k3;
}

namespace {

/// V(δ) = ∫₀^δ τ_e(s) ds, by the pieces of the compliance.
double complianceEnergy(const TorsionalCompliance& c, double d) {
  const double a = std::abs(d);
  if (c.k2 <= 0.0 || c.t1 <= 0.0) return 0.5 * c.k1 * d * d;
  const double d1 = c.t1 / c.k1;
  if (a <= d1) return 0.5 * c.k1 * a * a;
  const bool third = c.k3 > 0.0 && c.t2 > c.t1;
  const double d2 = third ? d1 + (c.t2 - c.t1) / c.k2 : 1e300;
  const double v1 = 0.5 * c.t1 * d1;
  if (a <= d2) return v1 + c.t1 * (a - d1) + 0.5 * c.k2 * (a - d1) * (a - d1);
  const double v2 = v1 + 0.5 * (c.t1 + c.t2) * (d2 - d1);
  return v2 + c.t2 * (a - d2) + 0.5 * c.k3 * (a - d2) * (a - d2);
}

}  // namespace

/// The reflected rotor inertia of `rigid` split between the link coordinates q and the motor
/// sides θ of the elastic joints. Rotor r spins at ω_r = Σ_n h_n q̇_n (Model::reflected_rotors);
/// where its own drive's joint j is elastic, the reducer's term moves to the motor side,
///   ω_r = a_rᵀ q̇ + b_rᵀ θ̇     (b_r = h_j at θ_j, a_r the other terms),
/// so ½ Σ I_r ω_r² = ½ q̇ᵀ L q̇ + q̇ᵀ B θ̇ + ½ θ̇ᵀ A θ̇ with L = Σ I a aᵀ, B = Σ I a bᵀ, A = Σ I b bᵀ.
/// (The HR120's U rotor follows q_L + q_U: with U elastic, ω = h (q̇_L + θ̇_U), so B couples q_L
/// to θ_U.) An armature without its rotors (a model built by hand) moves whole: the elastic
/// joints' rows and columns to the motor side.
RotorSplit splitRotorInertia(const Model& rigid, const std::vector<ElasticJoint>& joints) {
  const int ne = static_cast<int>(joints.size());
  RotorSplit s;
  s.link = rigid.armature;
  s.cross = MatX::Zero(rigid.nq, ne);
  s.motor = MatX::Zero(ne, ne);
  if (rigid.armature.size() == 0) return s;
  auto elasticIndex = [&](int q) {
    for (int e = 0; e < ne; ++e)
      if (joints[e].q == q) return e;
    return -1;
  };
  if (rigid.reflected_rotors.empty()) {
    for (int a = 0; a < ne; ++a) {
      for (int b = 0; b < ne; ++b) s.motor(a, b) = rigid.armature(joints[a].q, joints[b].q);
      s.link.row(joints[a].q).setZero();
      s.link.col(joints[a].q).setZero();
    }
    return s;
  }
  s.link.setZero();
  VecX a(rigid.nq), b(ne);
  for (const ReflectedRotor& r : rigid.reflected_rotors) {
    a.setZero();
    b.setZero();
    for (size_t n = 0; n < r.q.size(); ++n) {
      const int e = r.q[n] == r.joint ? elasticIndex(r.q[n]) : -1;
      if (e >= 0) b[e] += r.h[n];
      else a[r.q[n]] += r.h[n];
    }
    s.link.noalias() += r.inertia * a * a.transpose();
    s.cross.noalias() += r.inertia * a * b.transpose();
    s.motor.noalias() += r.inertia * b * b.transpose();
  }
  return s;
}

namespace {

/// The rigid model less the elastic meshes' rows, with the link side's share of the reflected
/// rotor inertia as its armature, and an independent set that determines the rest.
Model plantModel(const Model& rigid, const PlantSpec& spec) {
  Model m = rigid;
  std::vector<int> rows;
  for (const ElasticMesh& e : spec.meshes) {
    if (e.gear_loop < 0 || e.gear_loop >= rigid.ngear)
      throw std::runtime_error("elastic mesh: no gear loop " + std::to_string(e.gear_loop) + " in the model (" +
                               std::to_string(rigid.ngear) + " present)");
    rows.push_back(e.gear_loop);
  }
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  for (auto it = rows.rbegin(); it != rows.rend(); ++it) m.gear_loops.erase(m.gear_loops.begin() + *it);
  m.ngear = static_cast<int>(m.gear_loops.size());
  m.nc = 6 * m.ncut + m.ngear;
  for (const ElasticJoint& j : spec.joints) {
    if (j.q < 0 || j.q >= rigid.nq || std::find(rigid.independent.begin(), rigid.independent.end(), j.q) == rigid.independent.end())
      throw std::runtime_error("elastic joint '" + j.name + "' is not an actuated coordinate of the model");
  }
  if (m.armature.size() > 0) m.armature = splitRotorInertia(rigid, spec.joints).link;
  if (!rows.empty()) {
    // One degree of freedom more for each row removed that was independent of the others.
    Data data(m);
    VecX q = m.q_init;
    loopResidual(m, data, q);
    loopJacobian(m, data, q);
    m.rank = numericalRank(data.constraint_jacobian);
    m.dof = m.nq - m.rank;
    m.actuated = static_cast<int>(m.independent.size()) == m.dof ? Actuated::Exact : Actuated::Under;
    // The remaining dependent set as compile() chose it cannot be assumed: choose again.
    if (m.actuated == Actuated::Under) {
      m.dependent.clear();
      for (int i = 0; i < m.nq; ++i)
        if (std::find(m.independent.begin(), m.independent.end(), i) == m.independent.end()) m.dependent.push_back(i);
    }
  }
  return withDeterminingCoordinates(m);
}

}  // namespace

Plant::Plant(const Model& rigid, const PlantSpec& spec)
    : model(plantModel(rigid, spec)), joints(spec.joints), mesh_springs(spec.meshes), dynamics(model) {
  for (const ElasticMesh& e : spec.meshes) meshes.push_back(rigid.gear_loops[e.gear_loop]);
  nu = static_cast<int>(model.independent.size());
  ne = static_cast<int>(joints.size());
  const RotorSplit split = splitRotorInertia(rigid, joints);
  motor_inertia = split.motor;
  cross_inertia = split.cross;
  for (int a = 0; a < ne; ++a) {
    if (joints[a].motor_inertia >= 0.0) {
      motor_inertia.row(a).setZero();
      motor_inertia.col(a).setZero();
      cross_inertia.col(a).setZero();
      motor_inertia(a, a) = joints[a].motor_inertia;
    }
    if (!(motor_inertia(a, a) > 0.0))
      throw std::runtime_error("elastic joint '" + joints[a].name +
                               "' has no motor-side inertia (no rotor inertia reflected onto it at this level)");
  }
  // y index of each rigid actuator: θ for an elastic joint, its position in q_u otherwise.
  for (int i : rigid.independent) {
    int index = -1;
    for (int a = 0; a < ne; ++a)
      if (joints[a].q == i) index = nu + a;
    if (index < 0) {
      const auto it = std::find(model.independent.begin(), model.independent.end(), i);
      index = static_cast<int>(it - model.independent.begin());
    }
    actuator.push_back(index);
  }
  tau_u_.setZero(nu);
  q_extra_.setZero(model.nq);
  qdd_.setZero(model.nq);
  elastic_.setZero(ne + static_cast<int>(meshes.size()));
  motor_rhs_.setZero(ne);
  if (ne > 0) motor_factor_.compute(motor_inertia);
  coupled_ = ne > 0 && cross_inertia.cwiseAbs().maxCoeff() > 0.0;
  coupling_.setZero(nu, ne);
  full_mass_.setZero(ny(), ny());
  full_rhs_.setZero(ny());
  full_factor_ = Eigen::LLT<MatX>(ny());
}

VecX Plant::stateOf(const VecX& q) const {
  VecX y(ny());
  for (int c = 0; c < nu; ++c) y[c] = q[model.independent[c]];
  for (int a = 0; a < ne; ++a) y[nu + a] = q[joints[a].q];
  return y;
}

double Plant::coordinates(const VecX& y, const VecX& yd, VecX& q, VecX& qd) {
  for (int c = 0; c < nu; ++c) {
    q[model.independent[c]] = y[c];
    qd[model.independent[c]] = yd[c];
  }
  return dynamics.closeLoops(q, qd);
}

void Plant::elasticTorquesAt(const VecX& y, const VecX& yd, const VecX& q, const VecX& qd) {
  // The torques (elastic_) and their generalized forces on the links (q_extra_).
  q_extra_.setZero();
  // Elastic joints: τ = τ_e(θ − q) + c (θ̇ − q̇) on q, −τ on θ.
  for (int a = 0; a < ne; ++a) {
    const ElasticJoint& j = joints[a];
    const double d = y[nu + a] - q[j.q], dd = yd[nu + a] - qd[j.q];
    const double tau = j.compliance.torque(d) + j.compliance.damping * dd;
    elastic_[a] = tau;
    q_extra_[j.q] += tau;
  }
  // Elastic meshes: Q = −kᵀ (K δ + c k·q̇), δ = k·q − offset.
  for (size_t n = 0; n < meshes.size(); ++n) {
    const GearLoop& g = meshes[n];
    double d = -g.offset, dd = 0.0;
    for (size_t i = 0; i < g.q.size(); ++i) {
      d += g.k[i] * q[g.q[i]];
      dd += g.k[i] * qd[g.q[i]];
    }
    const double force = mesh_springs[n].stiffness * d + mesh_springs[n].damping * dd;
    elastic_[ne + n] = force;
    for (size_t i = 0; i < g.q.size(); ++i) q_extra_[g.q[i]] -= g.k[i] * force;
  }
}

void Plant::accelerations(const VecX& y, const VecX& yd, const VecX& tau_actuators, VecX& q, VecX& qd, VecX& ydd) {
  coordinates(y, yd, q, qd);
  // Actuator forces on q_u; the elastic joints' motors act on θ instead.
  tau_u_.setZero();
  for (size_t r = 0; r < actuator.size(); ++r)
    if (actuator[r] < nu) tau_u_[actuator[r]] += tau_actuators[r];
  elasticTorquesAt(y, yd, q, qd);
  ydd.resize(ny());
  dynamics.accelerations(q, qd, tau_u_, &q_extra_, qdd_);
  for (int c = 0; c < nu; ++c) ydd[c] = qdd_[model.independent[c]];
  if (ne == 0) return;
  // Motor sides: A θ̈ = τ_motor − τ_e (− Bᵀ q̈ when rotors couple them to the links).
  for (int a = 0; a < ne; ++a) motor_rhs_[a] = -elastic_[a];
  for (size_t r = 0; r < actuator.size(); ++r)
    if (actuator[r] >= nu) motor_rhs_[actuator[r] - nu] += tau_actuators[r];
  if (!coupled_) {
    ydd.tail(ne) = motor_factor_.solve(motor_rhs_);  // A factored once: constant
    return;
  }
  // With q̈ = Γ̃ q̈_u + γ̃ and C = Γ̃ᵀ B:
  //   [M_r  C; Cᵀ  A] [q̈_u; θ̈] = [τ_u − h_r; τ_motor − τ_e − Bᵀ γ̃].
  coupling_.noalias() = dynamics.gamma_full.transpose() * cross_inertia;
  full_mass_.topLeftCorner(nu, nu) = dynamics.reducedMassMatrix();
  full_mass_.topRightCorner(nu, ne) = coupling_;
  full_mass_.bottomLeftCorner(ne, nu) = coupling_.transpose();
  full_mass_.bottomRightCorner(ne, ne) = motor_inertia;
  full_rhs_.head(nu) = tau_u_ - dynamics.reducedBias();
  full_rhs_.tail(ne) = motor_rhs_;
  full_rhs_.tail(ne).noalias() -= cross_inertia.transpose() * dynamics.gamma_bias_full;
  full_factor_.compute(full_mass_);
  if (full_factor_.info() != Eigen::Success)
    throw std::runtime_error("plant: the mass matrix of links and motor sides is not positive definite");
  ydd = full_factor_.solve(full_rhs_);
}

MatX Plant::massMatrix() {
  MatX m = MatX::Zero(ny(), ny());
  m.topLeftCorner(nu, nu) = dynamics.reducedMassMatrix();
  if (ne == 0) return m;
  m.bottomRightCorner(ne, ne) = motor_inertia;
  const MatX c = dynamics.gamma_full.transpose() * cross_inertia;
  m.topRightCorner(nu, ne) = c;
  m.bottomLeftCorner(ne, nu) = c.transpose();
  return m;
}

double Plant::elasticEnergy(const VecX& q, const VecX& y) const {
  double v = 0.0;
  for (int a = 0; a < ne; ++a) v += complianceEnergy(joints[a].compliance, y[nu + a] - q[joints[a].q]);
  for (size_t n = 0; n < meshes.size(); ++n) {
    double d = -meshes[n].offset;
    for (size_t i = 0; i < meshes[n].q.size(); ++i) d += meshes[n].k[i] * q[meshes[n].q[i]];
    v += 0.5 * mesh_springs[n].stiffness * d * d;
  }
  return v;
}

}  // namespace rs
