// Inverse dynamics along a motion: prescribed coordinates, constraints, RNEA, main-joint torques.
#include "engine/solve/dynamics.hpp"

#include "engine/solve/forces.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/rnea.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rs {

namespace {

std::string names(const Model& m, const std::vector<int>& idx) {
  std::string s;
  for (int i : idx) s += (s.empty() ? "" : ", ") + m.q_name[i];
  return s;
}

bool contains(const std::vector<int>& v, int x) { return std::find(v.begin(), v.end(), x) != v.end(); }

}  // namespace

PeakRms peakAndRms(const std::vector<VecX>& series, size_t column) {
  PeakRms out;
  for (const VecX& v : series) {
    out.peak = std::max(out.peak, std::abs(v[column]));
    out.rms += v[column] * v[column];
  }
  out.rms = series.empty() ? 0.0 : std::sqrt(out.rms / series.size());
  return out;
}

DynamicsRun inverseDynamicsAlong(const Model& model, const Motion& motion, int samples) {
  if (samples < 2) throw std::runtime_error("a dynamics run needs at least 2 samples");
  std::vector<double> times(samples);
  for (int k = 0; k < samples; ++k) times[k] = motion.start_time() + motion.duration() * k / (samples - 1);
  return inverseDynamicsAt(model, motion, times);
}

namespace {

/// The model with `prescribed` as its independent set and every other coordinate dependent.
Model drivenCopy(const Model& model, const std::vector<int>& prescribed) {
  Model driven = model;
  driven.independent = prescribed;
  driven.dependent.clear();
  for (int i = 0; i < model.nq; ++i)
    if (!contains(prescribed, i)) driven.dependent.push_back(i);
  return driven;
}

/// The motion's joints as coordinates of the model; throws naming a joint that is not one.
std::vector<int> prescribedCoordinates(const Model& model, const Motion& motion) {
  std::vector<int> prescribed;
  for (size_t c = 0; c < motion.joints().size(); ++c) {
    const std::string& name = motion.joints()[c];
    const int i = model.findCoordinate(name);
    if (i < 0) {
      std::vector<int> all(model.nq);
      for (int k = 0; k < model.nq; ++k) all[k] = k;
      const std::string message = "the motion moves '" + name + "', which is not a joint coordinate at the levels in force (" +
                                  names(model, all) + ")";
      // Bad input, at the name in the motion's file when it came from one.
      if (!motion.jointMark(c).file.empty()) throw SceneError({Diagnostic{motion.jointMark(c), "joint '" + name + "'", message}});
      throw std::runtime_error(message);
    }
    prescribed.push_back(i);
  }
  return prescribed;
}

std::vector<int> drivenMainJoints(const Model& model) {
  std::vector<int> D;
  for (int i = 0; i < model.nq; ++i)
    if (model.q_role[i] == Role::Main &&
        (model.q_actuation[i] == Actuation::Direct || model.q_actuation[i] == Actuation::Transmission))
      D.push_back(i);
  return D;
}

}  // namespace

DynamicsSampler::DynamicsSampler(const Model& m, const Motion& motion, const DynamicsRequest& request)
    : model(m),
      prescribed(prescribedCoordinates(m, motion)),
      main_driven(drivenMainJoints(m)),
      q(m.q_init),
      qd(VecX::Zero(m.nq)),
      qdd(VecX::Zero(m.nq)),
      tau_u(VecX::Zero(m.independent.size())),
      tau_main(VecX::Zero(main_driven.size())),
      gateway_wrench(m.gateway_joints.size(), Vec6::Zero()),
      driven_(drivenCopy(m, prescribed)),
      shares_independent_(prescribed == m.independent && driven_.dependent == m.dependent),
      ddata_(driven_),
      data_(shares_independent_ ? Model() : m),
      in_joint_loop_(m.nq, false),
      motion_(&motion),
      f_ext_(m.nlinks, Vec6::Zero()),
      q_force_(VecX::Zero(m.nq)),
      gamma_main_t_(MatX::Zero(m.independent.size(), main_driven.size())),
      main_solver_(m.independent.size(), main_driven.size()) {
  for (const LoopMap& loop : m.loops)
    for (int i : loop.q) in_joint_loop_[i] = true;
  const Eigen::Index np = static_cast<Eigen::Index>(prescribed.size());
  for (VecX* v : {&qp_, &qdp_, &qddp_, &qs_, &qds_, &qdds_}) v->setZero(np);
  q_last_.setZero(m.nq);
  step_.setZero(m.nq);
  qdd_v_.setZero(driven_.dependent.size());
  // Loads and losses: the motion's payloads by name, friction and transmission losses.
  for (const PayloadSpan& span : motion.payloads()) {
    const int p = m.findPayload(span.payload);
    if (p < 0) {
      std::vector<std::string> known;
      for (const PayloadBody& b : m.payloads) known.push_back(b.name);
      const std::string hint = didYouMean(span.payload, known);
      const std::string message = "the motion carries payload '" + span.payload + "', which the scene does not have" +
                                  (hint.empty() ? std::string() : " (did you mean '" + hint + "'?)");
      if (!span.mark.file.empty()) throw SceneError({Diagnostic{span.mark, "payload '" + span.payload + "'", message}});
      throw std::runtime_error(message);
    }
    span_payload_.push_back(p);
  }
  friction_.setZero(m.nq);
  motor_side_.setZero(m.nq);
  tau_friction.setZero(main_driven.size());
  mesh_losses_ = meshesLosePower(m) && m.actuated == Actuated::Exact;
  want_gear_forces_ = m.ngear > 0 && m.actuated == Actuated::Exact && (request.gear_forces || mesh_losses_);
  lumped_trains_ = trainsLumpedAtJoints(m);
  if (want_gear_forces_) gear_forces.assign(m.ngear, GearMeshForce{});
  // The model's Γ from the driven copy's: both solve the same constraints, so with q̇_u = U q̇_P
  // (U square: exact actuation by as many actuators as the motion has joints) q̇ = Γ̃_d U⁻¹ q̇_u.
  const Eigen::Index nu = static_cast<Eigen::Index>(m.independent.size());
  main_are_actuators_ = main_driven == m.independent;
  derive_gamma_ = !shares_independent_ && m.nc > 0 && nu == np && m.actuated == Actuated::Exact;
  if (derive_gamma_) {
    actuator_rates_.setZero(nu, np);
    actuator_rates_inverse_.setZero(np, nu);
    dependent_rates_.setZero(m.dependent.size(), np);
    actuator_lu_ = SmallLu(nu);
    lu_work_.setZero(nu);
    tau_prescribed_.setZero(np);
    main_is_prescribed_ = main_driven.size() == prescribed.size();
    for (int i : main_driven) {
      const auto it = std::find(prescribed.begin(), prescribed.end(), i);
      main_is_prescribed_ = main_is_prescribed_ && it != prescribed.end();
      main_in_prescribed_.push_back(it == prescribed.end() ? -1 : static_cast<int>(it - prescribed.begin()));
    }
  }
}

namespace {

/// Row i of Γ̃_d, the driven copy's full map: a unit row for a prescribed coordinate, its row of
/// the driven Γ otherwise.
template <typename Row>
void drivenRow(const Data& ddata, int i, Row row) {
  const int u = ddata.independent_index[i];
  if (u >= 0) {
    row.setZero();
    row[u] = 1.0;
  } else {
    row = ddata.gamma.row(ddata.dependent_index[i]);
  }
}

}  // namespace

bool DynamicsSampler::factorActuatorRates() {
  for (size_t c = 0; c < model.independent.size(); ++c) drivenRow(ddata_, model.independent[c], actuator_rates_.row(c));
  actuator_lu_.compute(actuator_rates_);
  // The motors must determine the motion's joints: U's pivots (the diagonal of its LU factor)
  // within 1e-12 of each other in size, else U⁻¹ is not trusted (rcond() would allocate).
  const auto pivots = actuator_lu_.pivots().cwiseAbs();
  if (!(pivots.minCoeff() > 1e-12 * pivots.maxCoeff())) return false;
  // The joint loops' rows of Φ at q, which the gear-force solve reads (the gear rows are constant).
  if (model.ncut > 0) data_.constraint_jacobian.topRows(6 * model.ncut) = ddata_.constraint_jacobian.topRows(6 * model.ncut);
  return true;
}

void DynamicsSampler::deriveModelGamma() {
  actuator_rates_inverse_.setIdentity();
  for (Eigen::Index c = 0; c < actuator_rates_inverse_.cols(); ++c) {
    auto column = actuator_rates_inverse_.col(c);  // U⁻¹ e_c
    actuator_lu_.solveInPlace(column, lu_work_);
  }
  for (size_t r = 0; r < model.dependent.size(); ++r) drivenRow(ddata_, model.dependent[r], dependent_rates_.row(r));
  data_.gamma.noalias() = dependent_rates_ * actuator_rates_inverse_;
}

void DynamicsSampler::projectThroughDrivenCopy(const VecX& tau) {
  // τ_u = Γ̃_mᵀ τ = U⁻ᵀ Γ̃_dᵀ τ: the driven copy's forces of equal power on the prescribed
  // joints, τ_P = Γ̃_dᵀ τ, then Uᵀ τ_u = τ_P.
  projectThroughGamma(driven_, ddata_.gamma, tau, tau_prescribed_);
  // With P U = L R: Uᵀ x = b is Rᵀ Lᵀ (P x) = b, two triangular solves in place.
  actuator_lu_.solveTransposeInPlace(tau_prescribed_, lu_work_);
  tau_u = tau_prescribed_;
}

void DynamicsSampler::sample(double t) {
  const Motion& motion = *motion_;
  const int np = static_cast<int>(prescribed.size());
  const bool first = samples == 0;
  motion.sample(t, qp_, qdp_, qddp_);
  for (int c = 0; c < np; ++c)
    if (!std::isfinite(qp_[c]) || !std::isfinite(qdp_[c]) || !std::isfinite(qddp_[c])) {
      std::ostringstream msg;
      msg << "at t = " << t << " s the motion gives joint '" << model.q_name[prescribed[c]] << "' q = " << qp_[c]
          << ", q̇ = " << qdp_[c] << ", q̈ = " << qddp_[c] << ": not a finite number";
      throw std::runtime_error(msg.str());
    }
  const auto start = std::chrono::steady_clock::now();
  // Positions, rates and accelerations of every coordinate from the prescribed ones.
  q_last_ = q;
  // Predictor for the dependent coordinates: q(t) ≈ q + q̇ Δt + ½ q̈ Δt² from the last sample,
  // so that Newton starts next to the solution (on the HR120's pick motion at the low level: 1.0
  // step per sample instead of 1.44).
  // Coordinates of joint loops only over short steps (≤ 0.05 rad or m): a long extrapolation
  // could lead Newton to another assembly branch; gear rows are linear, so no such risk.
  if (!first && driven_.nc > 0) {
    const double dt = t - t_last_;
    step_ = dt * qd + (0.5 * dt * dt) * qdd;
    bool short_in_loops = true;
    for (int i = 0; i < model.nq; ++i) short_in_loops &= !in_joint_loop_[i] || std::abs(step_[i]) <= 0.05;
    if (short_in_loops) {
      q += step_;
      // The motion puts its joints at q_P(t), not where the Taylor step did: the dependent
      // coordinates follow that difference through the last sample's Γ (δq_v = Γ δq_P), which
      // leaves Newton the error of the expansion alone, not the motion's jerk over Δt.
      for (int c = 0; c < np; ++c) qs_[c] = qp_[c] - q[prescribed[c]];
      followIndependentStep(driven_, ddata_, qs_, q, qdd_v_);  // qs_, qdd_v_ as scratch
    }
  }
  for (int c = 0; c < np; ++c) q[prescribed[c]] = qp_[c];
  if (driven_.nc > 0) {
    LoopSolveResult closed = solveLoops(driven_, ddata_, q, 1e-12, 50, LinkPoses::SolverLinks);
    if (!closed.converged && !first) {
      // Far from the last sample: follow the motion there in small steps (continuation).
      q = q_last_;
      const int steps = 32;
      for (int n = 1; n <= steps; ++n) {
        motion.sample(t_last_ + (t - t_last_) * n / steps, qs_, qds_, qdds_);
        for (int c = 0; c < np; ++c) q[prescribed[c]] = qs_[c];
        closed = solveLoops(driven_, ddata_, q, 1e-12, 50, LinkPoses::SolverLinks);
        if (!closed.converged) break;
      }
    }
    if (!closed.converged) {
      std::ostringstream msg;
      msg << "at t = " << t << " s the constraints do not close for the motion's joints: "
          << describeLoopGap(driven_, largestLoopGap(driven_, ddata_, q))
          << "; the motion leaves the mechanism's reach or the joints do not determine it";
      throw std::runtime_error(msg.str());
    }
    if (first) {
      // Once: the motion's joints must fix every other coordinate (Φ_v of full column rank).
      MatX phi_v(driven_.nc, driven_.dependent.size());
      const MatX& phi = ddata_.constraint_jacobian;
      loopJacobian(driven_, ddata_, q);
      for (size_t c = 0; c < driven_.dependent.size(); ++c) phi_v.col(c) = phi.col(driven_.dependent[c]);
      if (numericalRank(phi_v) < static_cast<int>(driven_.dependent.size()))
        throw std::runtime_error("the motion's joints (" + names(model, prescribed) +
                                 ") do not determine the motion: some of " + names(model, driven_.dependent) +
                                 " are free");
    }
  }
  for (int c = 0; c < np; ++c) {
    qd[prescribed[c]] = qdp_[c];
    qdd[prescribed[c]] = qddp_[c];
  }
  if (driven_.nc > 0) {
    // The poses at q are those of the last residual: no forward kinematics from here on.
    loopVelocityMapAtPoses(driven_, ddata_, q);
    completeVelocity(driven_, ddata_, qd);
    loopAccelerationBiasAtPoses(driven_, ddata_, q, qd);
    qdd_v_ = ddata_.gamma_bias;
    qdd_v_.noalias() += ddata_.gamma * qddp_;
    for (size_t r = 0; r < driven_.dependent.size(); ++r) qdd[driven_.dependent[r]] = qdd_v_[r];
  } else if (!driven_.dependent.empty()) {
    throw std::runtime_error("the motion does not move " + names(model, driven_.dependent) +
                             ", and no constraint determines them");
  }
  // Actuator forces by RNEA and d'Alembert, then the main-joint torques of equal power.
  // Springs and dampers: link wrenches enter RNEA; torsional ones act on their coordinates.
  // The model's Γ (actuators u) is the driven copy's when both have the same independent set;
  // otherwise the actuator forces follow from the driven copy's through U (factorActuatorRates),
  // or, where U is singular, from the model's own Γ factored at the same poses.
  Data& data = shares_independent_ ? ddata_ : data_;
  const bool derived = derive_gamma_ && factorActuatorRates();
  if (derived && !main_is_prescribed_) deriveModelGamma();  // Γ_D's rows for τ_D below
  if (!shares_independent_ && model.nc > 0 && !derived) {
    data.link_pose = ddata_.link_pose;
    loopVelocityMapAtPoses(model, data, q);
  }
  std::fill(f_ext_.begin(), f_ext_.end(), Vec6::Zero());
  q_force_.setZero();
  power = PowerFlow{};
  // With loops, ddata_ holds the poses and twists at (q, q̇) of the solver links, the springs' among
  // them (solveLoops and the bias's velocity pass).
  if (driven_.nc > 0) springDamperForcesAtVelocities(model, ddata_, q, qd, f_ext_, q_force_, &power.damper);
  else springDamperForces(model, data, q, qd, f_ext_, q_force_, &power.damper);
  // Friction at joints and motors: generalized forces −τ_f(q̇), like the torsional springs'.
  power.friction = addFrictionForces(model, qd, q_force_, &friction_);
  // The payload the motion carries at t (a span runs from its begin to before its end; the one
  // ending with the motion includes its end).
  payload = -1;
  const double motion_end = motion.start_time() + motion.duration();
  for (size_t s = 0; s < span_payload_.size(); ++s) {
    const PayloadSpan& span = motion.payloads()[s];
    if (t >= span.begin && (t < span.end || (t <= span.end && span.end >= motion_end))) payload = span_payload_[s];
  }
  data.payload = payload;
  rnea(model, data, q, qd, qdd, &f_ext_);
  data.tau -= q_force_;  // the actuators must overcome the torsional elements and friction
  if (mesh_losses_) {
    // Low level: the meshes' efficiencies by the direction of power (engine/solve/losses.hpp).
    power.transmission = gearLoopForces(model, data, qd, true, gear_forces, &tau_u);
  } else {
    if (derived) projectThroughDrivenCopy(data.tau);
    else projectTreeForces(model, data, tau_u);
    if (want_gear_forces_) gearLoopForces(model, data, qd, false, gear_forces);
  }
  has_gear_forces = want_gear_forces_;
  if (lumped_trains_) {
    // Intermediate level: each train's efficiency on the load it drives, after the motor side.
    motorSideForces(model, qd, qdd, motor_side_);
    power.transmission += applyLumpedTrains(model, qd, motor_side_, tau_u);
  }
  for (size_t c = 0; c < model.independent.size(); ++c) power.input += tau_u[c] * qd[model.independent[c]];
  for (size_t r = 0; r < main_driven.size(); ++r) tau_friction[r] = friction_[main_driven[r]];
  // Bearing loads between modules: the wrench each gateway joint passes on, in its port frame.
  for (size_t g = 0; g < model.gateway_joints.size(); ++g) {
    const GatewayJoint& gj = model.gateway_joints[g];
    gateway_wrench[g] = dAd(model.link_joint_frame[gj.link].X.inverseTimes(gj.port), data.body_wrench[gj.link]);
  }
  const int nu = static_cast<int>(model.independent.size());
  if (main_are_actuators_) {
    tau_main = tau_u;  // D = u in order: Γ_D = 1
  } else if (derived && main_is_prescribed_) {
    // D is the prescribed set reordered: Γ_D = Π U⁻¹, so τ_D = (Γ_Dᵀ)⁻¹ τ_u = Π Uᵀ τ_u.
    tau_prescribed_.noalias() = actuator_rates_.transpose() * tau_u;
    for (size_t r = 0; r < main_driven.size(); ++r) tau_main[r] = tau_prescribed_[main_in_prescribed_[r]];
  } else {
    // Γ_D: rows of the driven main joints in q̇ = [q̇_u; Γ q̇_u]; τ_D = (Γ_Dᵀ)⁺ τ_u, least norm.
    for (size_t r = 0; r < main_driven.size(); ++r) {
      const int i = main_driven[r];
      for (int c = 0; c < nu; ++c) {
        const int v = data.dependent_index[i];
        gamma_main_t_(c, r) = data.independent_index[i] == c ? 1.0 : v >= 0 && model.nc > 0 ? data.gamma(v, c) : 0.0;
      }
    }
    main_solver_.factor(gamma_main_t_);
    main_solver_.solve(tau_u, tau_main);
  }
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t_last_ = t;
  ++samples;
}

DynamicsRun inverseDynamicsAlong(const Model& model, const Motion& motion, int samples, const DynamicsRequest& request) {
  if (samples < 2) throw std::runtime_error("a dynamics run needs at least 2 samples");
  std::vector<double> times(samples);
  for (int k = 0; k < samples; ++k) times[k] = motion.start_time() + motion.duration() * k / (samples - 1);
  return inverseDynamicsAt(model, motion, times, request);
}

DynamicsRun inverseDynamicsAt(const Model& model, const Motion& motion, const std::vector<double>& times,
                              const DynamicsRequest& request) {
  DynamicsSampler sampler(model, motion, request);
  DynamicsRun run;
  const std::vector<int>& D = sampler.main_driven;
  for (int i : D) run.main_joints.push_back(model.q_name[i]);
  for (int i : model.independent) run.actuators.push_back(model.q_name[i]);
  for (const GatewayJoint& gj : model.gateway_joints) run.gateways.push_back(gj.name);
  const int nu = static_cast<int>(model.independent.size());
  // Sized once: no series is copied as it grows.
  const size_t n = times.size();
  for (auto* series : {&run.q, &run.qd, &run.qdd, &run.tau, &run.tau_actuator, &run.qd_actuator, &run.q_all, &run.qd_all,
                       &run.tau_friction})
    series->reserve(n);
  run.t.reserve(n);
  run.gateway_wrench.reserve(n);
  run.power.reserve(n);
  run.payload.reserve(n);
  if (sampler.has_gear_forces) run.gear_forces.reserve(n);
  for (double t : times) {
    sampler.sample(t);
    run.t.push_back(t);
    VecX qD(D.size()), qdD(D.size()), qddD(D.size());
    for (size_t r = 0; r < D.size(); ++r) {
      qD[r] = sampler.q[D[r]];
      qdD[r] = sampler.qd[D[r]];
      qddD[r] = sampler.qdd[D[r]];
    }
    run.q.push_back(qD);
    run.qd.push_back(qdD);
    run.qdd.push_back(qddD);
    run.tau.push_back(sampler.tau_main);
    run.tau_actuator.push_back(sampler.tau_u);
    VecX qd_u(nu);
    for (int c = 0; c < nu; ++c) qd_u[c] = sampler.qd[model.independent[c]];
    run.qd_actuator.push_back(qd_u);
    run.q_all.push_back(sampler.q);
    run.qd_all.push_back(sampler.qd);
    run.gateway_wrench.push_back(sampler.gateway_wrench);
    run.tau_friction.push_back(sampler.tau_friction);
    run.power.push_back(sampler.power);
    run.payload.push_back(sampler.payload);
    if (sampler.has_gear_forces) run.gear_forces.push_back(sampler.gear_forces);
  }
  run.seconds_per_sample = sampler.samples > 0 ? sampler.seconds / sampler.samples : 0.0;
  return run;
}

}  // namespace rs
