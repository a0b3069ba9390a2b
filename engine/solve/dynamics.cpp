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

DynamicsRun inverseDynamicsAt(const Model& model, const Motion& motion, const std::vector<double>& times) {
  const int samples = static_cast<int>(times.size());
  // The motion's joints become the independent set of a copy of the model; the rest follow.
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
  Model driven = model;
  driven.independent = prescribed;
  driven.dependent.clear();
  for (int i = 0; i < model.nq; ++i)
    if (!contains(prescribed, i)) driven.dependent.push_back(i);
  Data ddata(driven), data(model);

  DynamicsRun run;
  std::vector<int> D;  // driven main joints, reported at every level
  for (int i = 0; i < model.nq; ++i)
    if (model.q_role[i] == Role::Main &&
        (model.q_actuation[i] == Actuation::Direct || model.q_actuation[i] == Actuation::Transmission))
      D.push_back(i);
  for (int i : D) run.main_joints.push_back(model.q_name[i]);
  for (int i : model.independent) run.actuators.push_back(model.q_name[i]);
  for (const GatewayJoint& gj : model.gateway_joints) run.gateways.push_back(gj.name);

  const int nu = static_cast<int>(model.independent.size());
  const int np = static_cast<int>(prescribed.size());
  VecX q = model.q_init, qd = VecX::Zero(model.nq), qdd = VecX::Zero(model.nq);
  VecX qp, qdp, qddp, tau_u(nu);
  MatX GammaD(D.size(), nu);
  std::vector<Vec6> f_ext(model.nlinks, Vec6::Zero());
  VecX q_force = VecX::Zero(model.nq);
  double seconds = 0.0;
  std::vector<bool> in_joint_loop(model.nq, false);
  for (const LoopMap& loop : model.loops)
    for (int i : loop.q) in_joint_loop[i] = true;
  for (int k = 0; k < samples; ++k) {
    const double t = times[k];
    const double t_last = k > 0 ? times[k - 1] : t;
    motion.sample(t, qp, qdp, qddp);
    const auto start = std::chrono::steady_clock::now();
    // Positions, rates and accelerations of every coordinate from the prescribed ones.
    const VecX q_last = q;
    // Predictor for the dependent coordinates: q(t) ≈ q + q̇ Δt + ½ q̈ Δt² from the last sample,
    // so that Newton starts next to the solution (on the HR120's pick motion at the low level: 1.0
    // step per sample instead of 1.44).
    // Coordinates of joint loops only over short steps (≤ 0.05 rad or m): a long extrapolation
    // could lead Newton to another assembly branch; gear rows are linear, so no such risk.
    if (k > 0 && driven.nc > 0) {
      const double dt = t - t_last;
      const VecX step = dt * qd + (0.5 * dt * dt) * qdd;
      bool short_in_loops = true;
      for (int i = 0; i < model.nq; ++i) short_in_loops &= !in_joint_loop[i] || std::abs(step[i]) <= 0.05;
      if (short_in_loops) q += step;
    }
    for (int c = 0; c < np; ++c) q[prescribed[c]] = qp[c];
    if (driven.nc > 0) {
      LoopSolveResult closed = solveLoops(driven, ddata, q, 1e-12, 50);
      if (!closed.converged && k > 0) {
        // Far from the last sample: follow the motion there in small steps (continuation).
        q = q_last;
        VecX qs, qds, qdds;
        const int steps = 32;
        for (int n = 1; n <= steps; ++n) {
          motion.sample(t_last + (t - t_last) * n / steps, qs, qds, qdds);
          for (int c = 0; c < np; ++c) q[prescribed[c]] = qs[c];
          closed = solveLoops(driven, ddata, q, 1e-12, 50);
          if (!closed.converged) break;
        }
      }
      if (!closed.converged) {
        std::ostringstream msg;
        msg << "at t = " << t << " s the constraints do not close for the motion's joints (residual " << closed.residual
            << "); the motion leaves the mechanism's reach or the joints do not determine it";
        throw std::runtime_error(msg.str());
      }
      if (k == 0) {
        loopJacobian(driven, ddata, q);
        MatX phi_v(driven.nc, driven.dependent.size());
        for (size_t c = 0; c < driven.dependent.size(); ++c) phi_v.col(c) = ddata.constraint_jacobian.col(driven.dependent[c]);
        if (numericalRank(phi_v) < static_cast<int>(driven.dependent.size()))
          throw std::runtime_error("the motion's joints (" + names(model, prescribed) +
                                   ") do not determine the motion: some of " + names(model, driven.dependent) +
                                   " are free");
      }
    }
    for (int c = 0; c < np; ++c) {
      qd[prescribed[c]] = qdp[c];
      qdd[prescribed[c]] = qddp[c];
    }
    if (driven.nc > 0) {
      loopVelocityMap(driven, ddata, q);
      completeVelocity(driven, ddata, qd);
      loopAccelerationBias(driven, ddata, q, qd);
      const VecX qdd_v = ddata.gamma * qddp + ddata.gamma_bias;
      for (size_t r = 0; r < driven.dependent.size(); ++r) qdd[driven.dependent[r]] = qdd_v[r];
    } else if (!driven.dependent.empty()) {
      throw std::runtime_error("the motion does not move " + names(model, driven.dependent) +
                               ", and no constraint determines them");
    }
    // Actuator forces by RNEA and d'Alembert, then the main-joint torques of equal power.
    // Springs and dampers: link wrenches enter RNEA; torsional ones act on their coordinates.
    std::fill(f_ext.begin(), f_ext.end(), Vec6::Zero());
    q_force.setZero();
    springDamperForces(model, data, q, qd, f_ext, q_force);
    if (model.nc > 0) loopVelocityMap(model, data, q);
    rnea(model, data, q, qd, qdd, &f_ext);
    data.tau -= q_force;  // the actuators must overcome the torsional elements
    projectTreeForces(model, data, tau_u);
    // Bearing loads between modules: the wrench each gateway joint passes on, in its port frame.
    std::vector<Vec6> through;
    for (const GatewayJoint& gj : model.gateway_joints) through.push_back(dAd(model.link_joint_frame[gj.link].X.inverseTimes(gj.port), data.body_wrench[gj.link]));
    run.gateway_wrench.push_back(through);
    for (size_t r = 0; r < D.size(); ++r) {
      for (int c = 0; c < nu; ++c) {
        if (D[r] == model.independent[c]) {
          GammaD(r, c) = 1.0;
          continue;
        }
        const auto it = std::find(model.dependent.begin(), model.dependent.end(), D[r]);
        GammaD(r, c) = it == model.dependent.end() ? 0.0 : data.gamma(it - model.dependent.begin(), c);
      }
    }
    const VecX tau_D = GammaD.transpose().completeOrthogonalDecomposition().solve(tau_u);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    run.t.push_back(t);
    VecX qD(D.size()), qdD(D.size()), qddD(D.size());
    for (size_t r = 0; r < D.size(); ++r) {
      qD[r] = q[D[r]];
      qdD[r] = qd[D[r]];
      qddD[r] = qdd[D[r]];
    }
    run.q.push_back(qD);
    run.qd.push_back(qdD);
    run.qdd.push_back(qddD);
    run.tau.push_back(tau_D);
    run.tau_actuator.push_back(tau_u);
    VecX qd_u(nu);
    for (int c = 0; c < nu; ++c) qd_u[c] = qd[model.independent[c]];
    run.qd_actuator.push_back(qd_u);
    run.q_all.push_back(q);
    run.qd_all.push_back(qd);
  }
  run.seconds_per_sample = samples > 0 ? seconds / samples : 0.0;
  return run;
}

}  // namespace rs
