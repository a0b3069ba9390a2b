// Closed loops: residual, constraint Jacobian, geometric Newton–Raphson closure, Γ and γ.
#include "engine/solve/loops.hpp"

#include "engine/solve/kinematics.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace rs {

namespace {

/// X_a = T_a · P_a · exp([S_c] q_c): the parent-side frame of a cut joint after its motion.
SE3 parentSide(const CutJoint& c, const Data& data, const VecX& q) {
  return c.q < 0 ? data.link_pose[c.link_a] * c.port_a : data.link_pose[c.link_a] * c.motion.at(q[c.q]);
}

/// X_b = T_b · P_b: the child-side frame.
SE3 childSide(const CutJoint& c, const Data& data) { return data.link_pose[c.link_b] * c.port_b; }

/// The joint-loop blocks of Φ_q at the poses in data.link_pose: column i of loop c's six rows
/// is ±ξ_i. Every other entry of those rows is zero and stays so (Data, loopJacobian), and the
/// gear rows are constant (eliminateGearRows), so Φ_q is complete afterwards.
void writeJointLoopColumns(const Model& model, Data& data, const VecX& q) {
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
}

/// Φ_J,v N, the joint rows' Jacobian on the reduced coordinates z (q̇_v = N ż), factored.
void factorReducedJacobian(const Model& model, Data& data) {
  data.reduced_jacobian.setZero();
  for (int c = 0; c < model.ncut; ++c)
    for (int i : model.loops[c].q) {
      const int r = data.dependent_index[i];
      if (r < 0) continue;
      data.reduced_jacobian.middleRows<6>(6 * c).noalias() +=
          data.constraint_jacobian.block<6, 1>(6 * c, i) * data.gear_null.row(r);
    }
  data.reduced_solver.factor(data.reduced_jacobian);
}

/// Σ over joint-loop coordinates of v: Φ_J,v w, for w indexed like model.dependent; into out (6·ncut).
void jointRowsTimesDependent(const Model& model, const Data& data, const VecX& w, VecX& out) {
  out.setZero();
  for (int c = 0; c < model.ncut; ++c)
    for (int i : model.loops[c].q) {
      const int r = data.dependent_index[i];
      if (r >= 0) out.segment<6>(6 * c) += data.constraint_jacobian.block<6, 1>(6 * c, i) * w[r];
    }
}

/// Loop-closure errors and the largest one at the poses already in data.link_pose (of the
/// loops' links, Data::solver_links, at least).
double residualAtPoses(const Model& model, Data& data, const VecX& q) {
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

}  // namespace

double loopResidual(const Model& model, Data& data, const VecX& q) {
  forwardKinematics(model, data, q);
  return residualAtPoses(model, data, q);
}

void loopJacobian(const Model& model, Data& data, const VecX& q) {
  data.constraint_jacobian.setZero();
  writeJointLoopColumns(model, data, q);
  for (int g = 0; g < model.ngear; ++g) {
    const GearLoop& gl = model.gear_loops[g];
    for (size_t n = 0; n < gl.q.size(); ++n) data.constraint_jacobian(6 * model.ncut + g, gl.q[n]) += gl.k[n];
  }
}

LoopSolveResult solveLoops(const Model& model, Data& data, VecX& q, double tol, int max_iterations, LinkPoses poses) {
  LoopSolveResult result;
  if (model.nc == 0) {
    result.converged = true;
    return result;
  }
  const int nj = 6 * model.ncut;
  // Newton moves only what the loops read: the poses of Data::solver_links (none for gear rows
  // alone); the other links are posed once at the end, when asked for.
  forwardKinematicsOf(model, data, q, data.solver_links);
  result.residual = residualAtPoses(model, data, q);
  while (result.residual > tol && result.iterations < max_iterations) {
    // Newton on Φ_v Δq_v = e with the gear rows eliminated (Data::gear_null):
    //   Δq_v = G_v⁺ e_g + N Δz,   (Φ_J,v N) Δz = e_J − Φ_J,v G_v⁺ e_g   (least squares, least norm),
    // so the gear rows close exactly in one step and only the joint loops iterate, on z.
    if (model.ngear > 0) data.gear_step.noalias() = data.gear_particular * data.constraint_error.tail(model.ngear);
    else data.gear_step.setZero();
    if (nj > 0) {
      writeJointLoopColumns(model, data, q);
      factorReducedJacobian(model, data);
      jointRowsTimesDependent(model, data, data.gear_step, data.joint_error);
      data.joint_error = data.constraint_error.head(nj) - data.joint_error;
      data.reduced_solver.solve(data.joint_error, data.reduced_step);
      data.dependent_step = data.gear_step;
      data.dependent_step.noalias() += data.gear_null * data.reduced_step;
    } else {
      data.dependent_step = data.gear_step;
    }
    // Far from the solution, keep each step within a quarter turn (or 0.25 m) per coordinate of
    // a joint loop; gear rows are linear and need no such care.
    double biggest = 0.0;
    for (const LoopMap& loop : model.loops)
      for (int i : loop.q)
        if (data.dependent_index[i] >= 0) biggest = std::max(biggest, std::abs(data.dependent_step[data.dependent_index[i]]));
    if (biggest > 0.5) data.dependent_step *= 0.5 / biggest;
    for (size_t n = 0; n < model.dependent.size(); ++n) q[model.dependent[n]] += data.dependent_step[n];
    forwardKinematicsOf(model, data, q, data.solver_links);
    result.residual = residualAtPoses(model, data, q);
    ++result.iterations;
  }
  if (poses == LinkPoses::Every) forwardKinematicsOf(model, data, q, data.other_links);
  result.converged = result.residual <= tol;
  return result;
}

void loopVelocityMap(const Model& model, Data& data, const VecX& q) {
  if (model.nc == 0) return;
  forwardKinematics(model, data, q);
  loopVelocityMapAtPoses(model, data, q);
}

void loopVelocityMapAtPoses(const Model& model, Data& data, const VecX& q) {
  if (model.nc == 0) return;
  // Φ_u q̇_u + Φ_v q̇_v = 0. The gear rows give q̇_v = Γ_g q̇_u + N ż (Γ_g = −G_v⁺ G_u); the joint rows
  //   (Φ_J,v N) ż = −(Φ_J,u + Φ_J,v Γ_g) q̇_u,   so   Γ = Γ_g − N (Φ_J,v N)⁺ (Φ_J,u + Φ_J,v Γ_g),
  // one factorization and nu solves, no pseudo-inverse formed.
  writeJointLoopColumns(model, data, q);
  factorReducedJacobian(model, data);
  data.gamma = data.gear_gamma;
  if (model.ncut == 0) return;
  data.reduced_independent.setZero();
  for (int c = 0; c < model.ncut; ++c)
    for (int i : model.loops[c].q) {
      const auto xi = data.constraint_jacobian.block<6, 1>(6 * c, i);
      if (data.independent_index[i] >= 0)
        data.reduced_independent.block<6, 1>(6 * c, data.independent_index[i]) += xi;
      else
        data.reduced_independent.middleRows<6>(6 * c).noalias() += xi * data.gear_gamma.row(data.dependent_index[i]);
    }
  for (Eigen::Index c = 0; c < data.gamma.cols(); ++c) {
    // An actuator the joint loops do not see (a zero column: its gear train off the loops) keeps Γ_g's column.
    if ((data.reduced_independent.col(c).array() == 0.0).all()) continue;
    data.reduced_solver.solve(data.reduced_independent.col(c), data.reduced_step);
    data.gamma.col(c).noalias() -= data.gear_null * data.reduced_step;
  }
}

void followIndependentStep(const Model& model, const Data& data, const VecX& step_u, VecX& q, VecX& step_v) {
  if (model.nc == 0) return;
  step_v.noalias() = data.gamma * step_u;
  for (size_t r = 0; r < model.dependent.size(); ++r) q[model.dependent[r]] += step_v[r];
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
  forwardKinematics(model, data, q);
  loopAccelerationBiasAtPoses(model, data, q, qd);
}

void loopAccelerationBiasAtPoses(const Model& model, Data& data, const VecX& q, const VecX& qd) {
  if (model.nc == 0) return;
  linkVelocitiesOf(model, data, qd, data.solver_links);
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
  // Φ_v q̈_v = −Φ_u q̈_u − b: the gear rows have no bias, so γ = −N (Φ_J,v N)⁺ b_J, with the
  // factorization loopVelocityMap left.
  if (model.ncut == 0) {
    data.gamma_bias.setZero();
    return;
  }
  data.reduced_solver.solve(data.constraint_bias.head(6 * model.ncut), data.reduced_step);
  data.gamma_bias.noalias() = -data.gear_null * data.reduced_step;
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

LoopGap largestLoopGap(const Model& model, const Data& data, const VecX& q) {
  LoopGap gap;
  double worst = 0.0;
  for (int c = 0; c < model.ncut; ++c) {
    const CutJoint& cut = model.cuts[c];
    const Vec6 e = logSE3(parentSide(cut, data, q).inverseTimes(childSide(cut, data)));  // (ω, v) in X_a
    if (e.norm() > worst) {
      worst = e.norm();
      gap = LoopGap{c, e.head<3>().norm(), e.tail<3>().norm()};
    }
  }
  for (int g = 0; g < model.ngear; ++g) {
    const GearLoop& gl = model.gear_loops[g];
    double e = gl.offset;
    for (size_t n = 0; n < gl.q.size(); ++n) e -= gl.k[n] * q[gl.q[n]];
    if (std::abs(e) > worst) {
      worst = std::abs(e);
      gap = LoopGap{model.ncut + g, std::abs(e), 0.0};
    }
  }
  return gap;
}

std::string describeLoopGap(const Model& model, const LoopGap& gap) {
  if (gap.loop < 0) return "every loop closed";
  std::ostringstream s;
  s.precision(3);
  if (gap.loop >= model.ncut) {
    s << "gear mesh '" << model.gear_loops[gap.loop - model.ncut].name << "' stays " << gap.angle << " rad from meshing";
    return s.str();
  }
  const CutJoint& cut = model.cuts[gap.loop];
  const std::string between = model.link_name[cut.link_a] + " and " + model.link_name[cut.link_b];
  s << "the loop closed by " << (cut.q >= 0 ? "joint '" + model.q_name[cut.q] + "' (between " + between + ")"
                                            : "the fixed joint between " + between)
    << " stays " << 1e3 * gap.distance << " mm and " << gap.angle * 180.0 / M_PI << "° from closing";
  return s.str();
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
