// Forward dynamics: composite rigid body mass matrix, bias by RNEA, the reduced system of the
// closed chain, Cholesky.
#include "engine/solve/forward_dynamics.hpp"

#include "engine/solve/forces.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/losses.hpp"
#include "engine/solve/rnea.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rs {

namespace {

/// T_pk = M exp([S'] q) between the dynamics tree's bodies, as the RNEA's forward pass forms it.
void jointTransforms(Data& data, const VecX& q) {
  const std::vector<TreeBody>& bodies = data.tree.bodies;
  for (size_t n = 1; n < bodies.size(); ++n) {
    const TreeBody& b = bodies[n];
    SE3& T = data.joint_rel[b.link];
    if (b.q < 0) {
      T = b.M;
      continue;
    }
    zScrewMotion(b.M, b.w, b.v, q[b.q], T);
  }
}

/// True when every entry of v is finite: x · 0 is 0 for a finite x, NaN for ±inf and NaN (a cheaper
/// reduction than Eigen's allFinite).
bool allFinite(const VecX& v) { return (v.array() * 0.0).sum() == 0.0; }

/// Throws naming the first input that is not a finite number (NaN or ±inf): where the solve gave
/// no finite q̈, the inputs are looked at first, so that the error says what was wrong.
void refuseNonFiniteInputs(const Model& model, const VecX& q, const VecX& qd, const VecX& tau_u, const VecX* q_extra) {
  auto check = [&](const VecX& v, const char* what, bool by_actuator) {
    for (Eigen::Index i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i])) {
        const int c = by_actuator ? model.independent[i] : static_cast<int>(i);
        std::ostringstream msg;
        msg << "forward dynamics: " << what << " of '" << model.q_name[c] << "' is " << v[i] << ", not a finite number";
        throw std::runtime_error(msg.str());
      }
  };
  check(q, "the position", false);
  check(qd, "the rate", false);
  check(tau_u, "the actuator force", true);
  if (q_extra) check(*q_extra, "the generalized force", false);
}

/// Where each column of Γ̃ can be nonzero. Coordinates that share a constraint row (a joint loop,
/// a gear row) are coupled, and coupling is transitive: Φ is block diagonal over the coupled
/// groups, so a dependent rate follows only the independent ones of its group. Column a of Γ̃ is
/// the unit entry at u_a and the dependent coordinates of u_a's group (the HR120's gear trains
/// form one group an axis, the parallelogram joins L's and U's).
std::vector<std::vector<int>> structuralGammaRows(const Model& model) {
  std::vector<int> group(model.nq);
  for (int i = 0; i < model.nq; ++i) group[i] = i;
  auto root = [&](int i) {
    while (group[i] != i) i = group[i] = group[group[i]];
    return i;
  };
  auto join = [&](const std::vector<int>& coordinates) {
    for (size_t n = 1; n < coordinates.size(); ++n) group[root(coordinates[n])] = root(coordinates[0]);
  };
  for (const LoopMap& loop : model.loops) join(loop.q);
  for (const GearLoop& g : model.gear_loops) join(g.q);
  std::vector<std::vector<int>> rows(model.independent.size());
  for (size_t a = 0; a < model.independent.size(); ++a) {
    const int u = model.independent[a];
    rows[a].push_back(u);
    for (int v : model.dependent)
      if (root(v) == root(u)) rows[a].push_back(v);
  }
  return rows;
}

}  // namespace

CompositeScratch::CompositeScratch(const DynamicsTree& tree) : body(tree.bodies.size()) {
  for (size_t n = 1; n < tree.bodies.size(); ++n)
    rigidBodyOf(tree.bodies[n].inertia, body[n].body_mass, body[n].body_com, body[n].body_inertia);
}

namespace {

/// Adds a body of mass m, centre of mass c (joint frame) and rotational inertia I_c about it
/// (joint-frame axes) to a link's composite, in the ground frame through the joint frame's pose X:
///   m,   h = m c₀ (c₀ = X c),   Ī = R I_c Rᵀ + m (|c₀|² 1 − c₀ c₀ᵀ)   (about the ground origin).
void addBody(CompositeScratch::Body& l, double m, const Vec3& c, const Mat3& I_c) {
  const Vec3 c0 = l.pose.act(c);
  l.mass += m;
  l.moment += m * c0;
  l.inertia.noalias() += l.pose.R * I_c * l.pose.R.transpose();
  l.inertia.noalias() -= (m * c0) * c0.transpose();
  l.inertia.diagonal().array() += m * c0.squaredNorm();
}

}  // namespace

/// M from the joint transforms already in data.joint_rel (the RNEA's forward pass leaves them),
/// over the dynamics tree: a rotor r on body b adds M_rr = Sᵀ J S and, with its momentum per unit
/// rate b_r carried to the ground, M_jr = S_jᵀ b_r at b's joint and every joint inboard.
static void massMatrixAtTransforms(const Model& model, const Data& data, MatX& M, CompositeScratch& s) {
  M.setZero(model.nq, model.nq);
  if (model.armature.size() > 0) M = model.armature;
  const std::vector<TreeBody>& bodies = data.tree.bodies;
  const int nb = static_cast<int>(bodies.size());
  CompositeScratch::Body* const L = s.body.data();
  L[0].pose = SE3();
  // Outward: each joint frame's pose X_k = X_p T_pk, its screw S_k = Ad_{X_k} (0, 0, w, 0, 0, v)
  // = (w ẑ_k, p_k × w ẑ_k + v ẑ_k), and its body about the ground origin.
  for (int n = 1; n < nb; ++n) {
    CompositeScratch::Body& l = L[n];
    const TreeBody& b = bodies[n];
    l.pose = L[b.parent].pose * data.joint_rel[b.link];
    const Vec3 z = l.pose.R.col(2);
    l.S.head<3>() = b.w * z;
    l.S.tail<3>() = l.pose.p.cross(l.S.head<3>()) + b.v * z;
    l.mass = 0.0;
    l.moment.setZero();
    l.inertia.setZero();
    addBody(l, l.body_mass, l.body_com, l.body_inertia);
  }
  if (data.payload >= 0) {
    const PayloadBody& p = model.payloads[data.payload];
    double m;
    Vec3 c;
    Mat3 I_c;
    rigidBodyOf(p.joint_inertia, m, c, I_c);
    addBody(L[data.tree.link_body[p.link]], m, c, I_c);
  }
  // M_ji += m and M_ij += m at joint i and every joint j inboard of body n (n itself included).
  auto addInboard = [&](int n, int i, const Vec6& F) {
    for (int j = n; j > 0; j = bodies[j].parent) {
      const int c = bodies[j].q;
      if (c < 0) continue;
      const double m = L[j].S.dot(F);
      M(c, i) += m;
      M(i, c) += m;
    }
  };
  // Inward: children come after their parents, so each composite is whole when reached.
  for (int n = nb - 1; n > 0; --n) {
    CompositeScratch::Body& l = L[n];
    const TreeBody& b = bodies[n];
    for (int r = b.first_rotor; r < b.end_rotor; ++r) {
      const TreeRotor& rotor = data.tree.rotors[r];
      M(rotor.q, rotor.q) += rotor.inertia;
      addInboard(n, rotor.q, dAdInv(l.pose, rotor.momentum));  // b_r in the ground frame
    }
    const int i = b.q;
    if (i >= 0) {
      // F = I_k^c S_k = (Ī ω + h × v, m v − h × ω), the wrench of a unit rate of joint i on
      // everything outboard of it; M_ji = S_jᵀ F at joint i and each joint j inboard.
      const Vec3 w = l.S.head<3>(), v = l.S.tail<3>();
      Vec6 F;
      F.head<3>().noalias() = l.inertia * w;
      F.head<3>() += l.moment.cross(v);
      F.tail<3>() = l.mass * v - l.moment.cross(w);
      M(i, i) += l.S.dot(F);
      addInboard(b.parent, i, F);
    }
    // I_p^c += I_k^c: in one frame, the sums of masses, first moments and inertias.
    if (b.parent > 0) {
      L[b.parent].mass += l.mass;
      L[b.parent].moment += l.moment;
      L[b.parent].inertia += l.inertia;
    }
  }
  // Rotors on the ground: their own inertia only.
  for (int r = bodies[0].first_rotor; r < bodies[0].end_rotor; ++r)
    M(data.tree.rotors[r].q, data.tree.rotors[r].q) += data.tree.rotors[r].inertia;
}

void massMatrix(const Model& model, Data& data, const VecX& q, MatX& M, CompositeScratch& composite) {
  jointTransforms(data, q);
  massMatrixAtTransforms(model, data, M, composite);
}

void massMatrix(const Model& model, Data& data, const VecX& q, MatX& M) {
  CompositeScratch composite(data.tree);
  massMatrix(model, data, q, M, composite);
}

Model withDeterminingCoordinates(const Model& model) {
  if (model.actuated == Actuated::Exact) return model;
  if (model.actuated == Actuated::Redundant)
    throw std::runtime_error("forward dynamics: the model has more actuators than degrees of freedom");
  Data data(model);
  VecX q = model.q_init;
  loopResidual(model, data, q);
  loopJacobian(model, data, q);
  const MatX& phi = data.constraint_jacobian;
  const int rank = numericalRank(phi);
  std::vector<bool> actuated(model.nq, false);
  for (int i : model.independent) actuated[i] = true;
  // Dependent coordinates: in order, each that raises the rank of Φ_v, until rank(Φ) of them.
  std::vector<int> dependent;
  MatX phi_v(phi.rows(), 0);
  for (int i = 0; i < model.nq && static_cast<int>(dependent.size()) < rank; ++i) {
    if (actuated[i]) continue;
    MatX trial(phi.rows(), phi_v.cols() + 1);
    trial << phi_v, phi.col(i);
    if (numericalRank(trial) == trial.cols()) {
      phi_v = trial;
      dependent.push_back(i);
    }
  }
  if (static_cast<int>(dependent.size()) < rank)
    throw std::runtime_error("forward dynamics: the unactuated coordinates cannot satisfy the constraints");
  Model out = model;
  out.dependent = dependent;
  for (int i = 0; i < model.nq; ++i)
    if (!actuated[i] && std::find(dependent.begin(), dependent.end(), i) == dependent.end()) out.independent.push_back(i);
  out.actuated = Actuated::Exact;
  return out;
}

ForwardDynamics::ForwardDynamics(const Model& m)
    : model(m),
      data(m),
      gamma_full(MatX::Zero(m.nq, m.independent.size())),
      gamma_bias_full(VecX::Zero(m.nq)),
      q_force(VecX::Zero(m.nq)),
      M_(MatX::Zero(m.nq, m.nq)),
      M_r_(MatX::Zero(m.independent.size(), m.independent.size())),
      h_r_(VecX::Zero(m.independent.size())),
      f_ext_(m.nlinks, Vec6::Zero()),
      zero_(VecX::Zero(m.nq)),
      h_(VecX::Zero(m.nq)),
      work_(VecX::Zero(m.nq)),
      qdd_u_(VecX::Zero(m.independent.size())),
      rhs_(VecX::Zero(m.independent.size())),
      llt_(m.independent.size()) {
  if (m.actuated != Actuated::Exact || static_cast<int>(m.independent.size()) != m.dof)
    throw std::runtime_error("forward dynamics: the model's independent coordinates do not determine its motion (" +
                             std::to_string(m.independent.size()) + " for " + std::to_string(m.dof) +
                             " degrees of freedom)");
  last_u_.setZero(m.independent.size());
  step_u_.setZero(m.independent.size());
  step_v_.setZero(m.dependent.size());
  mg_.setZero(m.nq, m.independent.size());
  composite_ = CompositeScratch(data.tree);
  gamma_rows_ = structuralGammaRows(m);
  // Independent rows of Γ̃ are unit rows, constant.
  for (size_t c = 0; c < m.independent.size(); ++c) gamma_full(m.independent[c], c) = 1.0;
  // A tree whose coordinates are its independent ones in order: Γ̃ = 1, no products with it.
  identity_ = m.nc == 0 && static_cast<int>(m.independent.size()) == m.nq;
  for (int c = 0; identity_ && c < m.nq; ++c) identity_ = m.independent[c] == c;
  articulated_ = identity_ && articulatedBodyApplies(m);
  for (const SpringDamper& s : m.springs) link_wrenches_ = link_wrenches_ || !s.torsional;
  has_springs_ = !m.springs.empty();
  for (const Friction& f : m.q_friction) has_friction_ = has_friction_ || f.any();
  for (const MotorRotor& r : m.motors) has_friction_ = has_friction_ || r.friction.any();
  for (const ReflectedFriction& r : m.reflected_friction) has_friction_ = has_friction_ || r.friction.any();
  if (articulated_) {
    aba_ = ArticulatedBodyScratch(m);
    last_q_.setZero(m.nq);
    last_qd_.setZero(m.nq);
    tau_full_.setZero(m.nq);
  }
}

double ForwardDynamics::closeLoops(VecX& q, VecX& qd) {
  if (model.nc == 0) return 0.0;
  // Predictor: from the last closed configuration (q's dependent part, its Γ in data.gamma), a
  // short step δq_u of the independent coordinates moves the dependent ones by Γ δq_u, so that
  // Newton starts next to the solution (an RK4 stage is such a step).
  const Eigen::Index nu = static_cast<Eigen::Index>(model.independent.size());
  if (has_last_u_) {
    double biggest = 0.0;
    for (Eigen::Index c = 0; c < nu; ++c) {
      step_u_[c] = q[model.independent[c]] - last_u_[c];
      biggest = std::max(biggest, std::abs(step_u_[c]));
    }
    if (biggest > 0.0 && biggest <= 0.05) followIndependentStep(model, data, step_u_, q, step_v_);
  }
  const LoopSolveResult r = solveLoops(model, data, q, 1e-12, 50, LinkPoses::SolverLinks);
  if (!r.converged) {
    std::ostringstream msg;
    msg << "the loops do not close after " << r.iterations << " Newton steps: "
        << describeLoopGap(model, largestLoopGap(model, data, q));
    throw std::runtime_error(msg.str());
  }
  // The poses at q are those of solveLoops' last residual: Γ without another forward kinematics,
  // kept for the accelerations() call at this q that follows.
  loopVelocityMapAtPoses(model, data, q);
  completeVelocity(model, data, qd);
  gamma_current_ = true;
  for (Eigen::Index c = 0; c < nu; ++c) last_u_[c] = q[model.independent[c]];
  has_last_u_ = true;
  return r.residual;
}

void ForwardDynamics::accelerations(const VecX& q, const VecX& qd, const VecX& tau_u, const VecX* q_extra, VecX& qdd) {
  // Γ̃ and γ̃: q̇ = Γ̃ q̇_u, q̈ = Γ̃ q̈_u + γ̃.
  if (model.nc > 0) {
    if (!gamma_current_) loopVelocityMap(model, data, q);
    gamma_current_ = false;
    loopAccelerationBiasAtPoses(model, data, q, qd);
    const Eigen::Index nv = static_cast<Eigen::Index>(model.dependent.size()), nu = data.gamma.cols();
    for (Eigen::Index r = 0; r < nv; ++r) {
      const int i = model.dependent[r];
      for (Eigen::Index c = 0; c < nu; ++c) gamma_full(i, c) = data.gamma(r, c);
      gamma_bias_full[i] = data.gamma_bias[r];
    }
  }
  // Q: springs, dampers and friction, as the inverse dynamics applies them (a model with none
  // and no q_extra leaves Q = 0 and skips them).
  const bool forces = has_springs_ || has_friction_ || q_extra;
  if (forces || !q_force_zero_) {
    if (link_wrenches_) std::fill(f_ext_.begin(), f_ext_.end(), Vec6::Zero());
    q_force.setZero();
    // With loops, the bias's velocity pass left the poses and twists at (q, q̇) in data.
    if (model.nc > 0) springDamperForcesAtVelocities(model, data, q, qd, f_ext_, q_force);
    else springDamperForces(model, data, q, qd, f_ext_, q_force);
    if (has_friction_) addFrictionForces(model, qd, q_force);
    if (q_extra) q_force += *q_extra;
    q_force_zero_ = !forces;
  }
  data.payload = payload;
  if (articulated_) {
    // A tree in its own coordinates: the articulated-body algorithm under τ + Q, the springs'
    // wrenches on the links; M and h only when asked for (formMatrices).
    if (forces) tau_full_ = tau_u + q_force;
    articulatedBodyAccelerations(model, data, q, qd, forces ? tau_full_ : tau_u, link_wrenches_ ? &f_ext_ : nullptr, qdd,
                                 aba_);
    if (!allFinite(qdd)) {
      refuseNonFiniteInputs(model, q, qd, tau_u, q_extra);
      throw std::runtime_error("forward dynamics: the mass matrix is not positive definite (a coordinate moves no mass)");
    }
    std::copy_n(q.data(), model.nq, last_q_.data());  // sized by the constructor
    std::copy_n(qd.data(), model.nq, last_qd_.data());
    matrices_current_ = false;
    return;
  }
  // h = RNEA(q, q̇, 0), springs' wrenches on the links included; then M. With loops the RNEA
  // runs at q̈ = γ̃ instead and gives h + M γ̃ at once, the bias the reduced system needs.
  rnea(model, data, q, qd, model.nc > 0 ? gamma_bias_full : zero_, &f_ext_);
  h_ = data.tau;
  massMatrixAtTransforms(model, data, M_, composite_);  // at the RNEA's joint transforms
  matrices_current_ = true;
  if (identity_) {
    // A tree in its own coordinates: M q̈ = τ − (h − Q).
    M_r_ = M_;
    h_r_ = h_ - q_force;
    llt_.compute(M_r_);
    rhs_ = tau_u - h_r_;
    if (llt_.info() == Eigen::Success) qdd = llt_.solve(rhs_);
    if (llt_.info() != Eigen::Success || !qdd.allFinite()) {
      refuseNonFiniteInputs(model, q, qd, tau_u, q_extra);
      throw std::runtime_error("forward dynamics: the mass matrix is not positive definite (a coordinate moves no mass)");
    }
    return;
  }
  // M_r = Γ̃ᵀ M Γ̃, h_r = Γ̃ᵀ (h − Q + M γ̃), over the entries of Γ̃ that can be nonzero (gamma_rows_:
  // with its five elastic meshes, the HR120's low level has 59 such entries of 11 × 26).
  // Plain loops on the column-major storage: at these sizes Eigen's per-column block expressions
  // cost more than their arithmetic.
  const Eigen::Index nu = static_cast<Eigen::Index>(model.independent.size());
  const Eigen::Index n = model.nq;
  const double* const M = M_.data();
  const double* const G = gamma_full.data();
  for (Eigen::Index a = 0; a < nu; ++a) {
    double* const column = mg_.data() + a * n;  // (M Γ̃)_a = Σ_i M_i Γ̃_ia
    std::fill(column, column + n, 0.0);
    for (int i : gamma_rows_[a]) {
      const double g = G[i + a * n];
      const double* const Mi = M + i * n;
      for (Eigen::Index r = 0; r < n; ++r) column[r] += g * Mi[r];
    }
  }
  work_ = h_ - q_force;  // h − Q + M γ̃
  const double* const MG = mg_.data();
  for (Eigen::Index a = 0; a < nu; ++a) {
    double h = 0.0;
    for (int i : gamma_rows_[a]) h += G[i + a * n] * work_[i];
    h_r_[a] = h;
    for (Eigen::Index b = a; b < nu; ++b) {
      double m = 0.0;
      for (int i : gamma_rows_[a]) m += G[i + a * n] * MG[i + b * n];
      M_r_(a, b) = m;
      M_r_(b, a) = m;
    }
  }
  // M_r q̈_u = τ_u − h_r
  llt_.compute(M_r_);
  rhs_ = tau_u - h_r_;
  if (llt_.info() == Eigen::Success) qdd_u_ = llt_.solve(rhs_);
  if (llt_.info() != Eigen::Success || !qdd_u_.allFinite()) {
    refuseNonFiniteInputs(model, q, qd, tau_u, q_extra);
    throw std::runtime_error("forward dynamics: the reduced mass matrix is not positive definite (a coordinate moves no mass)");
  }
  qdd.noalias() = gamma_full * qdd_u_;
  qdd += gamma_bias_full;
}

void ForwardDynamics::formMatrices() {
  if (matrices_current_) return;
  // The articulated-body path's last call: h = RNEA(q, q̇, 0) with its link wrenches, M by CRBA.
  data.payload = payload;
  rnea(model, data, last_q_, last_qd_, zero_, &f_ext_);
  massMatrixAtTransforms(model, data, M_, composite_);
  M_r_ = M_;
  h_r_ = data.tau - q_force;
  matrices_current_ = true;
}

const MatX& ForwardDynamics::massMatrix() {
  formMatrices();
  return M_;
}

const MatX& ForwardDynamics::reducedMassMatrix() {
  formMatrices();
  return M_r_;
}

const VecX& ForwardDynamics::reducedBias() {
  formMatrices();
  return h_r_;
}

double ForwardDynamics::kineticEnergy(const VecX& qd) { return 0.5 * qd.dot(massMatrix() * qd); }

}  // namespace rs
