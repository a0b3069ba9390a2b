// Geometric Newton–Raphson inverse kinematics with vanishing damping, limits and restarts.
#include "engine/solve/ik.hpp"

#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace rs {

namespace {

/// splitmix64: a small, repeatable generator; returns a uniform double in [0, 1).
double uniform(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

/// Sampling range of one coordinate: its limits, or ±π (revolute) / ±1 m (prismatic).
void samplingRange(const Model& model, int i, double& lo, double& hi) {
  const double span = model.q_type[i] == JointType::Prismatic ? 1.0 : M_PI;
  lo = std::isfinite(model.q_lower[i]) ? model.q_lower[i] : -span;
  hi = std::isfinite(model.q_upper[i]) ? model.q_upper[i] : span;
}

/// Position and rotation errors between the frame's pose and the target.
void poseErrors(const SE3& T, const SE3& target, IkResult& r) {
  r.error_position = (target.p - T.p).norm();
  r.error_rotation = logSO3(T.R.transpose() * target.R).norm();
}

/// Whether the errors are within the tolerances asked for.
bool withinTolerance(const IkResult& r, const IkOptions& o) {
  return r.error_position <= o.tolerance_position && (o.position_only || r.error_rotation <= o.tolerance_rotation);
}

/// Brings a coordinate within its limits: a revolute angle first by whole turns (the same
/// pose), then by clamping.
double intoLimits(const Model& model, int i, double value) {
  const double lo = model.q_lower[i], hi = model.q_upper[i];
  if (model.q_type[i] == JointType::Revolute) {
    constexpr double turn = 2.0 * M_PI;
    if (value > hi && value - turn >= lo) value -= turn * std::ceil((value - hi) / turn);
    if (value < lo && value + turn <= hi) value += turn * std::ceil((lo - value) / turn);
  }
  return std::clamp(value, lo, hi);
}

}  // namespace

int chainDegreesOfFreedom(const Model& model, Data& data, int frame, int samples) {
  const int nu = static_cast<int>(model.independent.size());
  std::uint64_t rng = 1;
  VecX q = model.q_init;
  int best = 0;
  for (int s = 0; s <= samples && best < 6; ++s) {
    if (s > 0) {
      VecX fresh = q;
      randomConfiguration(model, rng, fresh);
      for (int i : model.independent) q[i] = fresh[i];
      if (model.nc > 0 && !solveLoops(model, data, q).converged) continue;
    }
    forwardKinematics(model, data, q);
    frameJacobianBody(model, data, frame, data.jacobian);
    MatX Ju(6, nu);
    if (model.nc > 0) loopVelocityMap(model, data, q);
    for (int c = 0; c < nu; ++c) {
      Ju.col(c) = data.jacobian.col(model.independent[c]);
      if (model.nc > 0)
        for (size_t r = 0; r < model.dependent.size(); ++r)
          Ju.col(c) += data.jacobian.col(model.dependent[r]) * data.gamma(r, c);
    }
    best = std::max(best, numericalRank(Ju));
  }
  return best;
}

void randomConfiguration(const Model& model, std::uint64_t& state, VecX& q) {
  for (int i = 0; i < model.nq; ++i) {
    double lo, hi;
    samplingRange(model, i, lo, hi);
    q[i] = lo + (hi - lo) * uniform(state);
  }
}

IkResult solveIk(const Model& model, Data& data, int frame, const SE3& target, VecX& q, const IkOptions& options) {
  IkResult result;
  std::uint64_t rng = options.seed;
  const bool open = model.ncut == 0 && static_cast<int>(model.independent.size()) == model.nq;
  const int nu = static_cast<int>(model.independent.size());
  Mat6X Ju(6, open ? 0 : nu);
  VecX& step = data.q_work;

  for (int attempt = 0; attempt <= options.restarts; ++attempt) {
    if (attempt > 0) {
      VecX fresh = q;
      randomConfiguration(model, rng, fresh);
      for (int i : model.independent) q[i] = fresh[i];
      solveLoops(model, data, q);
    }
    ++result.attempts;
    if (options.record_history) result.history.clear();
    double recent[4] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL};  // |e| of the last four steps
    for (int it = 0; it < options.max_iterations; ++it) {
      forwardKinematics(model, data, q);
      const SE3 T = framePose(model, data, frame);
      poseErrors(T, target, result);
      if (withinTolerance(result, options)) {
        result.converged = true;
        return result;
      }
      // e = log(T⁻¹ T_target), body twist of the remaining motion; position only, its
      // translational part e_p = Rᵀ (p_target − p) in the same body axes.
      const Vec6 e = logSE3(T.inverseTimes(target));
      const Vec3 e_p = T.R.transpose() * (target.p - T.p);
      const double e_norm = options.position_only ? e_p.norm() : e.norm();
      if (options.record_history) result.history.push_back(e_norm);
      // Stalled (against a limit, or circling a singularity): less than 10% gained in four
      // steps; a fresh start is cheaper than waiting.
      if (attempt < options.restarts && e_norm > 0.9 * recent[it % 4]) break;
      recent[it % 4] = e_norm;
      frameJacobianBody(model, data, frame, data.jacobian);
      const Mat6X& J = open ? data.jacobian : Ju;
      if (!open) {
        // With loops, the independent coordinates drive the dependent ones: J_u + J_v Γ.
        loopVelocityMap(model, data, q);
        for (int c = 0; c < nu; ++c) {
          Ju.col(c) = data.jacobian.col(model.independent[c]);
          for (size_t r = 0; r < model.dependent.size(); ++r)
            Ju.col(c) += data.jacobian.col(model.dependent[r]) * data.gamma(r, c);
        }
      }
      // Δq_u = Jᵀ (J Jᵀ + λ² 1)⁻¹ e with λ² = μ |e|²: damped far away, pure Newton at the solution.
      // Position only: the same with the linear rows J_p (the body twist's last three) and e_p.
      Vec6 y = Vec6::Zero();
      if (options.position_only) {
        Mat3 A = J.bottomRows<3>() * J.bottomRows<3>().transpose();
        A.diagonal().array() += options.damping * e_p.squaredNorm() + 1e-14;
        y.tail<3>() = A.llt().solve(e_p);
      } else {
        Mat6 A = J * J.transpose();
        A.diagonal().array() += options.damping * e.squaredNorm() + 1e-14;
        y = A.llt().solve(e);
      }
      double biggest = 0.0;
      if (open) {
        step.noalias() = J.transpose() * y;
        biggest = step.cwiseAbs().maxCoeff();
      } else {
        VecX du = J.transpose() * y;
        step.setZero();
        for (int c = 0; c < nu; ++c) step[model.independent[c]] = du[c];
        biggest = du.cwiseAbs().maxCoeff();
      }
      const double scale = biggest > options.max_step ? options.max_step / biggest : 1.0;
      for (int i : model.independent) q[i] = intoLimits(model, i, q[i] + scale * step[i]);
      if (!open) solveLoops(model, data, q);
      ++result.iterations;
    }
    forwardKinematics(model, data, q);
    poseErrors(framePose(model, data, frame), target, result);
    if (withinTolerance(result, options)) {
      result.converged = true;
      return result;
    }
  }
  return result;
}

}  // namespace rs
