// Test support: the Lagrangian dynamics of a tree, built from energy only, as an independent
// reference for the recursive Newton–Euler algorithm.
//   T = ½ q̇ᵀ M(q) q̇,   M = Σ_k J_kᵀ G_k J_k   (J_k body Jacobian of link k, G_k its inertia)
//   U = −Σ_k m_k gᵀ c_k(q)                     (c_k centre of mass in the ground frame)
//   τ = M q̈ + C(q, q̇) q̇ + ∂U/∂q,   C q̇ = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q   (Christoffel form)
// Derivatives of M and U by fourth-order central differences (error ~h⁴ + ε/h ≈ 1e-12).
#pragma once

#include "engine/format/model.hpp"
#include "engine/solve/kinematics.hpp"

namespace rs::testing {

/// Joint-space mass matrix from the link Jacobians and inertias.
inline MatX massMatrix(const Model& m, Data& data, const VecX& q) {
  forwardKinematics(m, data, q);
  MatX M = MatX::Zero(m.nq, m.nq);
  Mat6X J(6, m.nq);
  for (int k = 1; k < m.nlinks; ++k) {
    const int frame = m.findFrame(m.link_name[k]);
    frameJacobianBody(m, data, frame, J);
    M += J.transpose() * m.link_inertia[k] * J;
  }
  return M;
}

/// Gravitational potential energy U = −Σ m_k gᵀ c_k, centres of mass from the inertias.
inline double potentialEnergy(const Model& m, Data& data, const VecX& q) {
  forwardKinematics(m, data, q);
  double U = 0.0;
  for (int k = 1; k < m.nlinks; ++k) {
    const double mass = m.link_inertia[k](5, 5);
    if (mass <= 0.0) continue;
    // The first moment m·[c] sits in the upper-right block of the generalized inertia.
    const Mat3 mc = m.link_inertia[k].topRightCorner<3, 3>();
    const Vec3 c_local = vee(mc) / mass;
    U -= mass * m.gravity.dot(data.link_pose[k].act(c_local));
  }
  return U;
}

/// d/dt f(t) at 0 by the five-point stencil (−f(2h) + 8f(h) − 8f(−h) + f(−2h)) / 12h.
template <typename F>
auto derivative(const F& f, double h) {
  using R = decltype(f(0.0));
  return R((-f(2 * h) + 8.0 * f(h) - 8.0 * f(-h) + f(-2 * h)) / (12.0 * h));
}

/// τ = M q̈ + C q̇ + ∂U/∂q, every derivative by the five-point stencil of step h.
inline VecX lagrangianTorque(const Model& m, Data& data, const VecX& q, const VecX& qd, const VecX& qdd,
                             double h = 1e-3) {
  const MatX M = massMatrix(m, data, q);
  // Ṁ q̇: the derivative of M along the motion direction q̇.
  const MatX Mdot = derivative([&](double t) { return massMatrix(m, data, q + t * qd); }, h);
  VecX dKinetic(m.nq), dU(m.nq);
  for (int i = 0; i < m.nq; ++i) {
    const VecX e = VecX::Unit(m.nq, i);
    // ∂(q̇ᵀ M q̇)/∂q_i and ∂U/∂q_i
    dKinetic[i] = derivative([&](double t) { return qd.dot(massMatrix(m, data, q + t * e) * qd); }, h);
    dU[i] = derivative([&](double t) { return potentialEnergy(m, data, q + t * e); }, h);
  }
  return M * qdd + Mdot * qd - 0.5 * dKinetic + dU;
}

}  // namespace rs::testing
