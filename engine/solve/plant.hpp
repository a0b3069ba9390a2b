// The virtual plant: a compiled model made elastic where its transmissions are, as a state
// forward dynamics can integrate.
//
// Elastic joint (a reducer lumped at its joint, intermediate level; Spong's two-inertia model):
// the share of the reflected rotor inertia its reducer carries leaves the link side for a
// motor-side coordinate θ (joint units) joined to q through the reducer's torsional compliance
// τ_e(θ − q) + c (θ̇ − q̇):
//   A θ̈ + Bᵀ q̈ = τ_motor − τ_e − c (θ̇ − q̇),     the link side feels +τ_e + c (θ̇ − q̇) at q,
// B the inertia of rotors that also follow other joints (a rotor on a moving link, or turning
// with q_L + q_U through the HR120's parallelogram; splitRotorInertia).
// τ_e is a reducer's piecewise stiffness (K1 to T1, K2 to T2, K3 beyond, odd in the deflection).
// Elastic mesh (low level): the gear loop's rigid row k·q = offset is removed, which frees one
// coordinate, and the mesh becomes a spring on its deflection δ = k·q − offset (radians of gear a):
//   Q = −kᵀ (K δ + c k·q̇).
// The plant's state is y = (q_u, θ) and ẏ; q_u are the coordinates that determine the
// remaining constraints (withDeterminingCoordinates: the actuators, then the freed ones).
#pragma once

#include "engine/solve/forward_dynamics.hpp"

#include <string>
#include <vector>

namespace rs {

/// A torsional compliance, linear or piecewise linear in its torque.
struct TorsionalCompliance {
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;  ///< slopes [N·m/rad]: K1 up to T1, K2 to T2, K3 beyond (k2, k3 0: k1 throughout)
  double t1 = 0.0, t2 = 0.0;            ///< torque breakpoints [N·m] (0: linear)
  double damping = 0.0;                 ///< c [N·m·s/rad]
  /// τ_e(δ): the elastic torque at deflection δ [rad] (odd in δ).
  double torque(double deflection) const;
  /// dτ_e/dδ at deflection δ.
  double stiffness(double deflection) const;
};

/// A joint whose drive is elastic: a motor side θ joined to the joint through a compliance.
struct ElasticJoint {
  std::string name;                ///< the joint's full name
  int q = -1;                      ///< its coordinate (an actuator of the rigid model)
  TorsionalCompliance compliance;  ///< between θ and q
  double motor_inertia = -1.0;     ///< A [kg·m², joint units]; < 0: the model's armature diagonal at q
};

/// A gear mesh made elastic: its rigid row becomes a spring on its deflection.
struct ElasticMesh {
  int gear_loop = -1;      ///< index into Model::gear_loops of the rigid model
  double stiffness = 0.0;  ///< K on the deflection k·q − offset [N·m/rad of gear a]
  double damping = 0.0;    ///< c [N·m·s/rad of gear a]
};

/// The reflected rotor inertia split between link coordinates and elastic joints' motor sides.
struct RotorSplit {
  MatX link;   ///< nq × nq: L, what stays on the link coordinates (the plant model's armature; empty without one)
  MatX cross;  ///< nq × ne: B, coupling of link rates and motor-side rates
  MatX motor;  ///< ne × ne: A, the motor sides' own inertia
};

/// Splits rigid.armature for the elastic joints (see plant.cpp): ½ q̇ᵀ L q̇ + q̇ᵀ B θ̇ + ½ θ̇ᵀ A θ̇.
RotorSplit splitRotorInertia(const Model& rigid, const std::vector<ElasticJoint>& joints);

/// Where a rigid model is elastic.
struct PlantSpec {
  std::vector<ElasticJoint> joints;  ///< two-inertia joints
  std::vector<ElasticMesh> meshes;   ///< compliant meshes
};

/// A rigid model made elastic, and its equations of motion in the state (y, ẏ), y = (q_u, θ).
class Plant {
 public:
  /// Builds the plant of `rigid` (copied). Throws std::runtime_error naming an elastic joint that
  /// is not an actuator or a mesh index out of range.
  Plant(const Model& rigid, const PlantSpec& spec);

  Model model;                           ///< the rigid model less the elastic meshes' rows, its independent set q_u
  std::vector<ElasticJoint> joints;      ///< the elastic joints
  std::vector<GearLoop> meshes;          ///< the elastic meshes' rows (k, q, offset), from the rigid model
  std::vector<ElasticMesh> mesh_springs; ///< their stiffness and damping
  MatX motor_inertia;                    ///< ne × ne: A of the elastic joints' motor sides (from the armature)
  MatX cross_inertia;                    ///< nq × ne: B, rotors coupling link rates to motor sides (RotorSplit)
  std::vector<int> actuator;             ///< per actuator of the rigid model: its index in y (θ for an elastic joint)
  int nu = 0;                            ///< size of q_u
  int ne = 0;                            ///< elastic joints (size of θ)

  /// Size of y.
  int ny() const { return nu + ne; }

  /// The state of the rigid model's coordinates q (closed) at rest: y = (q_u, θ = q at the elastic joints).
  VecX stateOf(const VecX& q) const;

  /// Full coordinates (q, q̇) of the plant's model for y, ẏ: the loops closed from the warm start
  /// in `q` (the plant's last coordinates). Returns the loop residual; throws when they do not close.
  double coordinates(const VecX& y, const VecX& yd, VecX& q, VecX& qd);

  /// ÿ for (y, ẏ) and the actuators' forces (rigid model's independent order): motor torques
  /// on θ at elastic joints, on q_u elsewhere. Fills `q`, `qd` as coordinates() does.
  void accelerations(const VecX& y, const VecX& yd, const VecX& tau_actuators, VecX& q, VecX& qd, VecX& ydd);

  /// The elastic torques (elasticTorques()) at (y, ẏ) alone, its coordinates q, q̇ from
  /// coordinates(): no dynamics. accelerations() runs it too.
  void elasticTorquesAt(const VecX& y, const VecX& yd, const VecX& q, const VecX& qd);

  /// The inertia of (q_u, θ) at the last accelerations(): [M_r, Γ̃ᵀB; BᵀΓ̃, A].
  MatX massMatrix();

  /// Elastic torques of every elastic joint (τ_e + c δ̇) and mesh (K δ + c δ̇) at the last call.
  const VecX& elasticTorques() const { return elastic_; }

  /// Potential energy of the elastic elements at (q, θ) [J] (the piecewise spring integrated).
  double elasticEnergy(const VecX& q, const VecX& y) const;

  ForwardDynamics dynamics;              ///< of model

 private:

  VecX tau_u_, q_extra_, qdd_, elastic_, motor_rhs_, full_rhs_;
  Eigen::LDLT<MatX> motor_factor_;  // of motor_inertia
  bool coupled_ = false;            // B ≠ 0: the full system is solved
  MatX coupling_, full_mass_;       // C = Γ̃ᵀ B; the inertia of (q_u, θ)
  Eigen::LLT<MatX> full_factor_;
};

}  // namespace rs
