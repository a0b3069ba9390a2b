// Dragging an end-effector target (see ik_drag.hpp).
#include "app/editor/ik_drag.hpp"

#include "engine/solve/ik.hpp"
#include "engine/solve/kinematics.hpp"
#include "engine/solve/loops.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace rs::app::editor {

int defaultToolFrame(const Model& m) {
  // As computeWorkspace's default: the main link with the most joints between it and the
  // ground, its frame farthest from the link origin (a tool port), else the link origin.
  int best = 0, best_depth = -1;
  for (int k = 1; k < m.nlinks; ++k) {
    if (m.link_role[k] != Role::Main) continue;
    int depth = 0;
    for (int j = k; j > 0; j = m.link_parent[j]) depth += m.link_q[j] >= 0 ? 1 : 0;
    if (depth >= best_depth) best = k, best_depth = depth;
  }
  if (best_depth <= 0) return -1;
  return selectedToolFrame(m, m.link_name[best], "");
}

int selectedToolFrame(const Model& m, const std::string& link, const std::string& port) {
  if (!port.empty()) return m.findFrame(link + "." + port);
  const int origin = m.findFrame(link);
  if (origin < 0) return -1;
  const int k = m.frame_link[origin];
  int frame = origin;
  double farthest = 0.0;
  for (std::size_t f = 0; f < m.frame_name.size(); ++f)
    if (m.frame_link[f] == k && m.frame_pose[f].p.norm() > farthest + 1e-12)
      farthest = m.frame_pose[f].p.norm(), frame = int(f);
  return frame;
}

void IkDrag::start(const Model& model, Data& data, const VecX& q, int frame) {
  frame_ = frame;
  pending_ = stalled_ = target_moved_ = false;
  solved_q_ = q;
  last_ = {};
  if (frame < 0) return;
  forwardKinematics(model, data, q);
  target_ = framePose(model, data, frame);
  last_.converged = true;
  last_.position_only = model.independent.size() < 6;
  // A planar arm: every coordinate that moves the frame a revolute about one ground direction.
  plane_normal_ = Vec3::Zero();
  if (!last_.position_only) return;
  Mat6X J(6, model.nq);
  frameJacobianSpace(model, data, frame, J);
  Vec3 n = Vec3::Zero();
  for (int u : model.independent) {
    const Vec3 w = J.col(u).head<3>(), v = J.col(u).tail<3>();
    if (w.norm() < 1e-12 && v.norm() < 1e-12) continue;  // not on the path to the frame
    if (model.q_type[u] != JointType::Revolute || w.norm() < 1e-12) return;
    if (n.isZero()) n = w.normalized();
    else if (n.cross(w.normalized()).norm() > 1e-9) return;
  }
  plane_normal_ = n;
}

namespace {
/// The angle of R⁻¹ R_target [rad], from trace = 1 + 2 cos θ.
double rotationAngle(const Mat3& R, const Mat3& target) {
  return std::acos(std::clamp(0.5 * ((R.transpose() * target).trace() - 1.0), -1.0, 1.0));
}
}  // namespace

IkDragStatus IkDrag::solve(const Model& model, Data& data, VecX& q, int max_iterations, double budget_seconds) {
  if (frame_ < 0 || !pending_) return last_;
  if (!target_moved_ && !atSolvedPose(q)) {  // a slider or playback took the pose over
    pending_ = false;
    return last_;
  }
  target_moved_ = false;
  IkDragStatus s;
  const auto begin = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(); };
  constexpr double kTolerance = 1e-9;
  s.position_only = model.independent.size() < 6;
  // The residual the stall test compares: |Δp| for the position only, else the norm of the
  // error twist's parts √(|Δp|² + θ²) (m and rad, as solveIk's |e|).
  auto residual = [&](double ep, double er) { return s.position_only ? ep : std::hypot(ep, er); };
  forwardKinematics(model, data, q);
  const SE3 T0 = framePose(model, data, frame_);
  const double seed_p = (target_.p - T0.p).norm(), seed_r = s.position_only ? 0.0 : rotationAngle(T0.R, target_.R);
  const double before = residual(seed_p, seed_r);
  // The best pose reached (the seed to begin with): what a stalled solve leaves.
  VecX best_q = q;
  double best = before;
  s.error_position = seed_p;
  s.error_rotation = seed_r;
  auto keep = [&](const VecX& at, double ep, double er) {
    if (residual(ep, er) >= best) return;
    best = residual(ep, er);
    best_q = at;
    s.error_position = ep;
    s.error_rotation = er;
  };
  if (!s.position_only) {
    // Full pose: solveIk in short bursts, so the time budget is checked between them.
    IkOptions o;
    o.tolerance_position = o.tolerance_rotation = 1e-12;
    o.max_step = 0.3;
    VecX trial = q;
    while (s.iterations < max_iterations) {
      o.max_iterations = std::min(8, max_iterations - s.iterations);
      const IkResult r = solveIk(model, data, frame_, target_, trial, o);
      s.iterations += std::max(1, r.iterations);
      keep(trial, r.error_position, r.error_rotation);
      if (r.error_position < kTolerance && r.error_rotation < kTolerance) break;
      if (elapsed() > budget_seconds) break;
    }
    s.converged = s.error_position < kTolerance && s.error_rotation < kTolerance;
  } else {
    // Position only, damped least squares in ground axes.
    const int nu = int(model.independent.size());
    Mat6X J(6, model.nq);
    Eigen::Matrix<double, 3, Eigen::Dynamic> Ju(3, nu);
    for (;;) {
      forwardKinematics(model, data, q);
      const SE3 T = framePose(model, data, frame_);
      const Vec3 e = target_.p - T.p;
      keep(q, e.norm(), 0.0);
      if (e.norm() < kTolerance || s.iterations >= max_iterations || elapsed() > budget_seconds) break;
      frameJacobianBody(model, data, frame_, J);
      for (int c = 0; c < nu; ++c) Ju.col(c) = T.R * J.col(model.independent[std::size_t(c)]).tail<3>();
      const double lambda2 = 1e-2 * e.squaredNorm() + 1e-12;
      const Mat3 A = Ju * Ju.transpose() + lambda2 * Mat3::Identity();
      const VecX dq = Ju.transpose() * A.ldlt().solve(e);
      const double biggest = dq.cwiseAbs().maxCoeff();
      const double scale = biggest > 0.3 ? 0.3 / biggest : 1.0;
      for (int c = 0; c < nu; ++c) {
        const int u = model.independent[std::size_t(c)];
        q[u] = std::clamp(q[u] + scale * dq[c], model.q_lower[u], model.q_upper[u]);
      }
      if (model.nc > 0) solveLoops(model, data, q);
      ++s.iterations;
    }
    s.converged = s.error_position < kTolerance;
  }
  q = best_q;
  // Stalled: short of the target and this frame gained (almost) nothing over its seed.
  s.stalled = !s.converged && before - best <= std::max(kTolerance, kStallFraction * before);
  if (s.converged || s.stalled) pending_ = false;
  stalled_ = s.stalled;
  solved_q_ = q;
  s.seconds = elapsed();
  worst_ = std::max(worst_, s.seconds);
  total_ += s.seconds;
  ++solves_;
  last_ = s;
  return s;
}

}  // namespace rs::app::editor
