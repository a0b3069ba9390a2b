// Compiled force elements: linear spring-dampers between two ports (with rest length,
// preload, or a force–stroke table as for a gas-spring balancer), and torsional ones on joints.
//
// A linear element between points A (on link a) and B (on link b), length L = |B − A|,
// u = (B − A)/L, pulls the ends together with the tension
//   T = k (L − L₀) + T₀ + c L̇          (table: T = −F(L) + c L̇, F the push force at length L)
// so link a feels +T u at A and link b −T u at B. Its potential energy is
//   V = ½ k (L − L₀)² + T₀ L           (table: V = −∫_{L₁}^{L} F(s) ds)
// and the damper dissipates c L̇². A torsional element on coordinate q applies the generalized
// force −(k (q − q₀) + τ₀ + c q̇), stores ½ k (q − q₀)² + τ₀ q, dissipates c q̇².
#pragma once

#include "engine/lie/se3.hpp"

#include <string>
#include <vector>

namespace rs {

/// A spring-damper present in the compiled model.
struct SpringDamper {
  std::string name;                 ///< full name
  bool torsional = false;           ///< on a joint coordinate rather than between two ports
  int link_a = 0, link_b = 0;       ///< linear: compiled links of the two ends
  Vec3 point_a = Vec3::Zero();      ///< linear: end A in link a's frame [m]
  Vec3 point_b = Vec3::Zero();      ///< linear: end B in link b's frame [m]
  int q = -1;                       ///< torsional: the coordinate
  double stiffness = 0.0;           ///< k [N/m] or [N·m/rad]
  double damping = 0.0;             ///< c [N·s/m] or [N·m·s/rad]
  double rest = 0.0;                ///< L₀ [m] or q₀ [rad]
  double preload = 0.0;             ///< T₀ [N] or τ₀ [N·m]
  std::vector<double> table_length; ///< gas spring: lengths [m], increasing (empty: linear)
  std::vector<double> table_force;  ///< gas spring: push force at each length [N]
};

}  // namespace rs
