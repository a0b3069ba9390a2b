// Simulation of a plant under joint-space control: references, feed-forward, RK4 or BDF.
#include "engine/solve/simulate.hpp"

#include "engine/solve/dynamics.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"
#include "engine/solve/modes.hpp"
#include "engine/solve/stiff_integrator.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace rs {

namespace {

/// Angle of the rotation between two frames, |log(R_aᵀ R_b)| [rad].
double angleBetween(const Mat3& Ra, const Mat3& Rb) {
  const double c = std::clamp(0.5 * ((Ra.transpose() * Rb).trace() - 1.0), -1.0, 1.0);
  return std::acos(c);
}

}  // namespace

SimulationRun simulate(const Model& rigid, Plant& plant, const Model& feedforward, const Motion& motion,
                       const SimulationOptions& o) {
  if (!(o.rate > 0.0) || o.substeps < 0) throw std::runtime_error("simulate: the control rate must be positive and the steps a period not negative");
  DynamicsSampler reference(rigid, motion);
  std::unique_ptr<DynamicsSampler> ff;
  const bool own_level = &feedforward == &rigid;
  if (o.controller == Controller::ComputedTorque && !own_level) ff = std::make_unique<DynamicsSampler>(feedforward, motion);
  const int na = static_cast<int>(rigid.independent.size());
  const std::vector<int>& D = reference.main_driven;
  SimulationRun run;
  for (int i : D) run.joints.push_back(rigid.q_name[i]);
  for (int i : rigid.independent) run.actuators.push_back(rigid.q_name[i]);
  const double t0 = motion.start_time(), t_end = t0 + motion.duration();
  run.motion_end = t_end;
  const double period = 1.0 / o.rate;
  const long periods = static_cast<long>(std::ceil((t_end + o.settle - t0) / period - 1e-9));

  // Feed-forward on the actuators: τ_u directly at the plant's own level; from another level's
  // main-joint torques by equal power, τ_u = Cᵀ τ_D.
  Data coupling_data(rigid);
  std::vector<int> main_rows;
  VecX tau_ff = VecX::Zero(na);
  auto feedForward = [&](double t) {
    tau_ff.setZero();
    if (o.controller != Controller::ComputedTorque) return;
    if (own_level) {
      tau_ff = reference.tau_u;
      return;
    }
    ff->sample(t);
    const MatX C = mainCoupling(rigid, coupling_data, reference.q, &main_rows);
    const std::vector<int>& Dff = ff->main_driven;
    for (size_t r = 0; r < Dff.size(); ++r) {
      const int row = static_cast<int>(std::find(main_rows.begin(), main_rows.end(), Dff[r]) - main_rows.begin());
      if (row < static_cast<int>(main_rows.size())) tau_ff += C.row(row).transpose() * ff->tau_main[r];
    }
  };

  // Start on the reference at rest under its holding torques, the elastic elements deflected.
  reference.sample(t0);
  feedForward(t0);
  VecX q = reference.q, qd = VecX::Zero(rigid.nq);
  VecX y = plant.stateOf(q), yd = VecX::Zero(plant.ny());
  plant.dynamics.payload = reference.payload;  // the payload the motion carries, if any, from the start
  {
    VecX holding = reference.tau_u;
    staticEquilibrium(plant, y, holding, q, qd);
  }
  // Steps a period: RK4 is stable for |λ h| < 2.8 on an oscillator; h ≤ 1/ω_max, ω_max the plant's
  // fastest mode with every coordinate free, keeps every mode well inside (and resolves it).
  const bool bdf = o.integrator == Integrator::BDF;
  int substeps = bdf ? 0 : o.substeps;
  if (substeps == 0 && !bdf) {
    double w_max = 0.0;
    for (const Mode& m : modalAnalysis(plant, q, reference.tau_u, false).modes)
      w_max = std::max(w_max, 2.0 * M_PI * std::abs(m.frequency));
    substeps = std::max(1, static_cast<int>(std::ceil(period * w_max)));
  }
  run.substeps = substeps;
  run.integrator = o.integrator;
  const double h = bdf ? period : period / substeps;
  // Gains from the rigid reduced mass matrix at the start.
  VecX kp(na), kd(na);
  {
    const Model determined = withDeterminingCoordinates(rigid);
    ForwardDynamics rigid_fd(determined);
    VecX qdd(rigid.nq), zero_tau = VecX::Zero(rigid_fd.model.independent.size());
    rigid_fd.accelerations(reference.q, VecX::Zero(rigid.nq), zero_tau, nullptr, qdd);
    const double wc = 2.0 * M_PI * o.bandwidth;
    for (int r = 0; r < na; ++r) {
      double m = rigid_fd.reducedMassMatrix()(r, r);
      // A motor side the rigid model does not carry (an elastic joint given its own rotor inertia,
      // the high level's catalogue motor): the servo moves it too.
      if (plant.actuator[r] >= plant.nu) {
        const int e = plant.actuator[r] - plant.nu, qe = plant.joints[e].q;
        if (rigid.armature.size() == 0 || !(rigid.armature(qe, qe) > 0.0)) m += plant.motor_inertia(e, e);
      }
      kp[r] = m * wc * wc;
      kd[r] = 2.0 * o.damping_ratio * m * wc;
    }
  }
  Data tool_data(plant.model), ref_data(rigid);
  const bool tool = o.tool_frame >= 0;
  run.peak_joint_error.assign(D.size(), 0.0);
  VecX tau = VecX::Zero(na);
  // The reference at a time, solved once per time (the record at the end of a period and the
  // controller at the start of the next share it).
  double sampled_at = std::numeric_limits<double>::quiet_NaN();
  auto referenceAt = [&](double t) {
    const double tr = std::min(t, t_end);
    if (tr != sampled_at) reference.sample(tr);
    sampled_at = tr;
  };
  auto record = [&](double t) {
    referenceAt(t);  // the errors compare the state and the reference at the same time
    run.max_loop_residual = std::max(run.max_loop_residual, plant.coordinates(y, yd, q, qd));
    plant.elasticTorquesAt(y, yd, q, qd);
    VecX qD(D.size()), qrD(D.size()), motor(na);
    for (size_t r = 0; r < D.size(); ++r) {
      qD[r] = q[D[r]];
      qrD[r] = reference.q[D[r]];
      if (t <= t_end + 1e-12) run.peak_joint_error[r] = std::max(run.peak_joint_error[r], std::abs(qD[r] - qrD[r]));
    }
    for (int r = 0; r < na; ++r) motor[r] = y[plant.actuator[r]];
    run.t.push_back(t);
    run.q.push_back(qD);
    run.q_ref.push_back(qrD);
    run.motor.push_back(motor);
    run.tau.push_back(tau);
    run.elastic.push_back(plant.elasticTorques());
    if (tool) {
      forwardKinematics(plant.model, tool_data, q);
      forwardKinematics(rigid, ref_data, reference.q);
      const SE3 T = framePose(plant.model, tool_data, o.tool_frame), R = framePose(rigid, ref_data, o.tool_frame);
      run.tool_position.push_back(T.p);
      run.tool_error.push_back((T.p - R.p).norm());
      run.tool_angle_error.push_back(angleBetween(R.R, T.R));
      if (t <= t_end + 1e-12) {
        run.peak_tool_error = std::max(run.peak_tool_error, run.tool_error.back());
        run.peak_tool_angle_error = std::max(run.peak_tool_angle_error, run.tool_angle_error.back());
      }
    }
  };
  record(t0);

  // BDF on x = (y, ẏ): ẋ = (ẏ, ÿ(y, ẏ, τ)), τ the period's held torques. A trial state whose
  // loops do not close leaves q as the last good evaluation had it (the next one's warm start).
  const int ny = plant.ny();
  std::unique_ptr<BdfIntegrator> stiff;
  VecX x(2 * ny), ye(ny), ve(ny), ae(ny), q_good = q, qd_good = qd;
  // Absolute tolerances: atol on the positions; on the rates atol per control period (a rate
  // error e held over a period moves the position by e / rate). The defaults, rtol 1e-8 and atol
  // 1e-9: restarted every period, BDF runs mostly at orders 1 and 2 (a few steps a period), so its global
  // error is about its local errors summed; on the intermediate HR120's 4.5 s pick the tool ends
  // up within 1.5 µm of RK4 at 32 steps a period (8 µm at rtol 1e-7, 0.2 µm at 1e-9), beside a
  // 1.3 mm peak tracking error.
  VecX atol(2 * ny);
  atol.head(ny).setConstant(o.atol);
  atol.tail(ny).setConstant(o.atol * o.rate);
  if (bdf)
    stiff = std::make_unique<BdfIntegrator>(2 * ny, [&](double, const VecX& xs, VecX& xdot) {
      ye = xs.head(ny);
      ve = xs.tail(ny);
      try {
        plant.accelerations(ye, ve, tau, q, qd, ae);
      } catch (...) {
        q = q_good;
        qd = qd_good;
        throw;
      }
      q_good = q;
      qd_good = qd;
      xdot.resize(2 * ny);
      xdot.head(ny) = ve;
      xdot.tail(ny) = ae;
    }, o.rtol, atol);

  double seconds = 0.0;
  VecX k1y, k1v, k2y, k2v, k3y, k3v, k4y, k4v, ys, vs;
  for (long k = 0; k < periods; ++k) {
    const double t = t0 + k * period, tr = std::min(t, t_end);
    referenceAt(tr);
    plant.dynamics.payload = reference.payload;
    feedForward(tr);
    // τ = sat(τ_ff + K_p (y_ref − y) + K_d (ẏ_ref − ẏ)), held for the period.
    bool clipped = false;
    for (int r = 0; r < na; ++r) {
      const int i = rigid.independent[r];
      const double vref = t <= t_end ? reference.qd[i] : 0.0;
      double u = tau_ff[r] + kp[r] * (reference.q[i] - y[plant.actuator[r]]) + kd[r] * (vref - yd[plant.actuator[r]]);
      if (o.torque_limit.size() == na && std::isfinite(o.torque_limit[r]) && std::abs(u) > o.torque_limit[r]) {
        u = std::copysign(o.torque_limit[r], u);
        clipped = true;
      }
      tau[r] = u;
    }
    run.saturated += clipped ? 1 : 0;
    const auto start = std::chrono::steady_clock::now();
    if (bdf) {
      // The torque jumps at t: restart there (order 1, the Jacobian kept), stop at the period's end.
      x.head(ny) = y;
      x.tail(ny) = yd;
      try {
        stiff->restart(t, x);
        stiff->advance(t + period, x);
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(std::string("simulate: the BDF integration failed in the control period from t = ") +
                                 std::to_string(t) + " s: " + e.what() + "; ask for looser tolerances or RK4");
      }
      y = x.head(ny);
      yd = x.tail(ny);
    }
    for (int s = 0; s < substeps; ++s) {
      // RK4 on (y, ẏ): k1 = f(y, ẏ), k2 = f(y + h/2 k1), k3 = f(y + h/2 k2), k4 = f(y + h k3)
      k1y = yd;
      plant.accelerations(y, yd, tau, q, qd, k1v);
      ys = y + 0.5 * h * k1y;
      vs = yd + 0.5 * h * k1v;
      k2y = vs;
      plant.accelerations(ys, vs, tau, q, qd, k2v);
      ys = y + 0.5 * h * k2y;
      vs = yd + 0.5 * h * k2v;
      k3y = vs;
      plant.accelerations(ys, vs, tau, q, qd, k3v);
      ys = y + h * k3y;
      vs = yd + h * k3v;
      k4y = vs;
      plant.accelerations(ys, vs, tau, q, qd, k4v);
      y += (h / 6.0) * (k1y + 2.0 * k2y + 2.0 * k3y + k4y);
      yd += (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
      ++run.steps;
      run.rhs_evaluations += 4;
      if (!y.allFinite() || !yd.allFinite())
        throw std::runtime_error("simulate: the integration diverged at t = " + std::to_string(t + (s + 1) * h) + " s (" +
                                 std::to_string(substeps) + " RK4 steps a control period): ask for more steps a period");
    }
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    record(t + period);
  }
  run.seconds = seconds;
  if (stiff) {
    run.steps = static_cast<int>(stiff->steps());
    run.rhs_evaluations = stiff->evaluations();
    run.jacobians = stiff->jacobians();
  }

  // Residual vibration: the tool's excursion about where it comes to rest after the motion.
  if (tool && !run.t.empty()) {
    const Vec3 p_final = run.tool_position.back();
    run.final_tool_error = run.tool_error.back();
    double last_out = -1.0;
    for (size_t n = 0; n < run.t.size(); ++n) {
      if (run.t[n] < t_end - 1e-12) continue;
      const double d = (run.tool_position[n] - p_final).norm();
      run.residual_vibration = std::max(run.residual_vibration, d);
      if (d > o.settle_tolerance) last_out = run.t[n];
    }
    // Still outside the tolerance in the window's last tenth: not settled within it.
    run.settling_time = last_out < 0.0 ? 0.0 : last_out > t_end + 0.9 * o.settle ? -1.0 : last_out - t_end;
  }
  return run;
}

}  // namespace rs
