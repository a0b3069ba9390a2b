// Modal analysis about a pose: finite-difference stiffness and damping, generalized eigenproblem.
#include "engine/solve/modes.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace rs {

void staticEquilibrium(Plant& plant, VecX& y, const VecX& tau, VecX& q, VecX& qd) {
  const int ny = plant.ny();
  std::vector<bool> held(ny, false);
  for (int a : plant.actuator) held[a] = true;
  std::vector<int> free;
  for (int i = 0; i < ny; ++i)
    if (!held[i]) free.push_back(i);
  if (free.empty()) return;
  const int nf = static_cast<int>(free.size());
  const VecX zero = VecX::Zero(ny);
  VecX a(ny), a2(ny), f(nf);
  MatX J(nf, nf);
  // Newton on ÿ_free(y) = 0, the Jacobian by forward differences.
  for (int iteration = 0; iteration < 30; ++iteration) {
    plant.accelerations(y, zero, tau, q, qd, a);
    for (int r = 0; r < nf; ++r) f[r] = a[free[r]];
    if (f.cwiseAbs().maxCoeff() < 1e-9) return;
    for (int c = 0; c < nf; ++c) {
      const double h = 1e-7 * std::max(1.0, std::abs(y[free[c]]));
      VecX yp = y;
      yp[free[c]] += h;
      plant.accelerations(yp, zero, tau, q, qd, a2);
      for (int r = 0; r < nf; ++r) J(r, c) = (a2[free[r]] - a[free[r]]) / h;
    }
    const VecX step = J.fullPivLu().solve(-f);
    for (int r = 0; r < nf; ++r) y[free[r]] += step[r];
  }
}

ModalAnalysis modalAnalysis(Plant& plant, const VecX& q0, const VecX& tau, bool hold_actuators) {
  ModalAnalysis out;
  const int ny = plant.ny();
  std::vector<bool> held(ny, false);
  if (hold_actuators)
    for (int a : plant.actuator) held[a] = true;
  for (int i = 0; i < ny; ++i) {
    if (held[i]) continue;
    out.free.push_back(i);
    out.coordinates.push_back(i < plant.nu ? plant.model.q_name[plant.model.independent[i]]
                                           : plant.joints[i - plant.nu].name + " (motor)");
  }
  const int nf = static_cast<int>(out.free.size());
  if (nf == 0) return out;
  VecX q = q0, qd = VecX::Zero(plant.model.nq);
  VecX y0 = plant.stateOf(q0);
  const VecX yd0 = VecX::Zero(ny);
  // Held: about where the free coordinates come to rest under the load, the elastic elements
  // deflected (a reducer loaded past T1 vibrates on its K2 slope).
  if (hold_actuators) staticEquilibrium(plant, y0, tau, q, qd);
  out.rest = y0;
  // F = M_y ÿ = τ − h at (y, ẏ), M_y the inertia of links and motor sides (Plant::massMatrix).
  VecX a(ny);
  auto force = [&](const VecX& y, const VecX& yd) {
    plant.accelerations(y, yd, tau, q, qd, a);
    const VecX F = plant.massMatrix() * a;
    return F;
  };
  force(y0, yd0);
  const MatX Mfull = plant.massMatrix();
  out.mass.resize(nf, nf);
  out.stiffness.resize(nf, nf);
  out.damping.resize(nf, nf);
  for (int r = 0; r < nf; ++r)
    for (int c = 0; c < nf; ++c) out.mass(r, c) = Mfull(out.free[r], out.free[c]);
  for (int c = 0; c < nf; ++c) {
    const int j = out.free[c];
    // central differences, K_f = −∂F_f/∂y_f and C_f = −∂F_f/∂ẏ_f
    const double h = 1e-6 * std::max(1.0, std::abs(y0[j])), hv = 1e-4;
    VecX yp = y0, ym = y0, vp = yd0, vm = yd0;
    yp[j] += h;
    ym[j] -= h;
    vp[j] += hv;
    vm[j] -= hv;
    const VecX Fyp = force(yp, yd0), Fym = force(ym, yd0), Fvp = force(y0, vp), Fvm = force(y0, vm);
    for (int r = 0; r < nf; ++r) {
      out.stiffness(r, c) = -(Fyp[out.free[r]] - Fym[out.free[r]]) / (2.0 * h);
      out.damping(r, c) = -(Fvp[out.free[r]] - Fvm[out.free[r]]) / (2.0 * hv);
    }
  }
  const MatX K = 0.5 * (out.stiffness + out.stiffness.transpose());
  const MatX C = 0.5 * (out.damping + out.damping.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<MatX> eig(K, out.mass);
  for (int n = 0; n < nf; ++n) {
    const double w2 = eig.eigenvalues()[n];
    const VecX phi = eig.eigenvectors().col(n);  // M-normalised: φᵀ M φ = 1
    Mode m;
    const double w = std::sqrt(std::abs(w2));
    m.frequency = (w2 < 0 ? -1.0 : 1.0) * w / (2.0 * M_PI);
    m.damping_ratio = w > 0 ? phi.dot(C * phi) / (2.0 * w) : 0.0;
    Eigen::Index at;
    phi.cwiseAbs().maxCoeff(&at);
    m.shape = phi / phi[at];
    out.modes.push_back(m);
  }
  return out;
}

}  // namespace rs
