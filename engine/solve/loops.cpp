// Closed loops: residual, constraint Jacobian, geometric Newton–Raphson closure, Γ and γ.
#include "engine/solve/loops.hpp"

#include "engine/solve/kinematics.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>

namespace rs {

namespace {

/// X_a = T_a · P_a · exp([S_c] q_c): the parent-side frame of a cut joint after its motion.
SE3 parentSide(const CutJoint& c, const Data& data, const VecX& q) {
  const SE3 base = data.link_pose[c.link_a] * c.port_a;
  return c.q < 0 ? base : base * expUnitScrew(c.S, q[c.q]);
}

/// X_b = T_b · P_b: the child-side frame.
SE3 childSide(const CutJoint& c, const Data& data) { return data.link_pose[c.link_b] * c.port_b; }

/// Rank-revealing least-squares, minimum-norm solver for the dependent columns.
Eigen::CompleteOrthogonalDecomposition<MatX> decompose(const MatX& A) {
  Eigen::CompleteOrthogonalDecomposition<MatX> cod;
  cod.setThreshold(1e-10);
  cod.compute(A);
  return cod;
}

MatX columns(const MatX& A, const std::vector<int>& cols) {
  MatX out(A.rows(), cols.size());
  for (size_t i = 0; i < cols.size(); ++i) out.col(i) = A.col(cols[i]);
  return out;
}

}  // namespace

double loopResidual(const Model& model, Data& data, const VecX& q) {
  forwardKinematics(model, data, q);
  double worst = 0.0;
  for (int g = 0; g < model.ngear; ++g) {
    const GearLoop& gl = model.gear_loops[g];
    // Gear row: k·q = offset; the error is what Φ Δq must add, offset − k·q. Its size is
    // judged against max(1, Σ|k_n q_n|): motors many turns from the assembly configuration
    // cannot close a linear row better than rounding allows.
    double kq = 0.0, scale = 0.0;
    for (size_t n = 0; n < gl.q.size(); ++n) {
      kq += gl.k[n] * q[gl.q[n]];
      scale += std::abs(gl.k[n] * q[gl.q[n]]);
    }
    const double e = gl.offset - kq;
    worst = std::max(worst, std::abs(e) / std::max(1.0, scale));
    data.constraint_error[6 * model.ncut + g] = e;
  }
  for (int c = 0; c < model.ncut; ++c) {
    const CutJoint& cut = model.cuts[c];
    const SE3 Xa = parentSide(cut, data, q);
    // e_body = log(X_a⁻¹ X_b); spatial e = Ad_{X_a} e_body, the twist that carries X_a onto X_b.
    const Vec6 e_body = logSE3(Xa.inverseTimes(childSide(cut, data)));
    worst = std::max(worst, e_body.norm());
    data.constraint_error.segment<6>(6 * c) = Ad(Xa, e_body);
  }
  return worst;
}

void loopJacobian(const Model& model, Data& data, const VecX& q) {
  data.constraint_jacobian.setZero();
  for (int c = 0; c < model.ncut; ++c) {
    const CutJoint& cut = model.cuts[c];
    const LoopMap& loop = model.loops[c];
    for (size_t n = 0; n < loop.q.size(); ++n) {
      const int i = loop.q[n];
      // ξ of a tree joint: Ad_{T_0k} S_k; of the cut joint: Ad_{X_a} S_c.
      const Vec6 xi = model.q_link[i] >= 0 ? Ad(data.link_pose[model.q_link[i]], model.link_S[model.q_link[i]])
                                           : Ad(parentSide(cut, data, q), cut.S);
      data.constraint_jacobian.block<6, 1>(6 * c, i) = loop.sign[n] * xi;
    }
  }
  for (int g = 0; g < model.ngear; ++g) {
    const GearLoop& gl = model.gear_loops[g];
    for (size_t n = 0; n < gl.q.size(); ++n) data.constraint_jacobian(6 * model.ncut + g, gl.q[n]) += gl.k[n];
  }
}

LoopSolveResult solveLoops(const Model& model, Data& data, VecX& q, double tol, int max_iterations) {
  LoopSolveResult result;
  if (model.nc == 0) {
    result.converged = true;
    return result;
  }
  result.residual = loopResidual(model, data, q);
  while (result.residual > tol && result.iterations < max_iterations) {
    loopJacobian(model, data, q);
    // Φ_v Δq_v = e  (least squares, minimum norm); q_u held.
    const MatX phi_v = columns(data.constraint_jacobian, model.dependent);
    VecX step = decompose(phi_v).solve(data.constraint_error);
    // Far from the solution, keep each step within a quarter turn (or 0.25 m) per coordinate of
    // a joint loop; gear rows are linear and need no such care.
    double biggest = 0.0;
    for (const LoopMap& loop : model.loops)
      for (int i : loop.q)
        for (size_t n = 0; n < model.dependent.size(); ++n)
          if (model.dependent[n] == i) biggest = std::max(biggest, std::abs(step[n]));
    if (biggest > 0.5) step *= 0.5 / biggest;
    for (size_t n = 0; n < model.dependent.size(); ++n) q[model.dependent[n]] += step[n];
    result.residual = loopResidual(model, data, q);
    ++result.iterations;
  }
  result.converged = result.residual <= tol;
  return result;
}

void loopVelocityMap(const Model& model, Data& data, const VecX& q) {
  if (model.nc == 0) return;
  forwardKinematics(model, data, q);
  loopJacobian(model, data, q);
  // Φ_u q̇_u + Φ_v q̇_v = 0  ⇒  q̇_v = −Φ_v⁺ Φ_u q̇_u.
  const MatX phi_v = columns(data.constraint_jacobian, model.dependent);
  data.dependent_pinv = decompose(phi_v).pseudoInverse();
  data.gamma = -data.dependent_pinv * columns(data.constraint_jacobian, model.independent);
}

void completeVelocity(const Model& model, const Data& data, VecX& qd) {
  if (model.nc == 0) return;
  for (size_t r = 0; r < model.dependent.size(); ++r) {
    double v = 0.0;
    for (size_t c = 0; c < model.independent.size(); ++c) v += data.gamma(r, c) * qd[model.independent[c]];
    qd[model.dependent[r]] = v;
  }
}

void loopAccelerationBias(const Model& model, Data& data, const VecX& q, const VecX& qd) {
  if (model.nc == 0) return;
  forwardVelocity(model, data, q, qd);
  for (int c = 0; c < model.ncut; ++c) {
    const CutJoint& cut = model.cuts[c];
    // Spatial acceleration of X_a minus that of X_b with q̈ = 0:
    //   b = A_a + ad_{V_a} ξ_c q̇_c − A_b.
    Vec6 b = data.link_bias[cut.link_a] - data.link_bias[cut.link_b];
    if (cut.q >= 0) b += ad(data.link_twist[cut.link_a], Ad(parentSide(cut, data, q), cut.S)) * qd[cut.q];
    data.constraint_bias.segment<6>(6 * c) = b;
  }
  // Gear rows are linear in q: d²(k·q)/dt² = k·q̈, no bias.
  for (int g = 0; g < model.ngear; ++g) data.constraint_bias[6 * model.ncut + g] = 0.0;
  // Φ_v q̈_v = −Φ_u q̈_u − b  ⇒  γ = −Φ_v⁺ b.
  data.gamma_bias = -data.dependent_pinv * data.constraint_bias;
}

MatX mainCoupling(const Model& model, Data& data, const VecX& q, std::vector<int>* rows) {
  loopVelocityMap(model, data, q);
  std::vector<int> main;
  for (int i = 0; i < model.nq; ++i)
    if (model.q_role[i] == Role::Main) main.push_back(i);
  const int nu = static_cast<int>(model.independent.size());
  MatX C = MatX::Zero(main.size(), nu);
  for (size_t r = 0; r < main.size(); ++r) {
    // q̇_i = q̇_u,c for an independent coordinate; q̇_v = Γ q̇_u for a dependent one.
    const auto u = std::find(model.independent.begin(), model.independent.end(), main[r]);
    if (u != model.independent.end()) {
      C(r, u - model.independent.begin()) = 1.0;
      continue;
    }
    const auto v = std::find(model.dependent.begin(), model.dependent.end(), main[r]);
    if (v != model.dependent.end() && model.nc > 0) C.row(r) = data.gamma.row(v - model.dependent.begin());
  }
  if (rows) *rows = main;
  return C;
}

int numericalRank(const MatX& A, double rel_tol) {
  if (A.size() == 0) return 0;
  Eigen::JacobiSVD<MatX> svd(A);
  const auto& s = svd.singularValues();
  const double cut = rel_tol * std::max(1.0, s.size() ? s[0] : 0.0);
  int r = 0;
  for (int i = 0; i < s.size(); ++i) r += s[i] > cut ? 1 : 0;
  return r;
}

}  // namespace rs
