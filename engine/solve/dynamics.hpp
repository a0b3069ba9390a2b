// Inverse dynamics along a motion, reported on the main joints at every level.
//
// The motion prescribes some coordinates (main joints, or motors at the low level). The
// others follow from the constraints (joint loops, gear loops): with the prescribed set P,
//   q̇_rest = Γ_P q̇_P,  q̈_rest = Γ_P q̈_P + γ_P.
// RNEA on the spanning tree gives τ_r; the actuators' forces are τ_u = τ_ru + Γᵀ τ_rv.
// Main-joint torques are those of equal power on the driven main joints D (actuation direct
// or transmission): with q̇_D = Γ_D q̇_u, τ_u = Γ_Dᵀ τ_D, so τ_D = (Γ_Dᵀ)⁺ τ_u. Above the low
// level D is the independent set and τ_D = τ_u; at the low level τ_D is the torque each main
// joint receives through its transmission, and τ_u are the motor torques.
// Loads and losses (engine/solve/losses.hpp): the payload the motion carries at t rides on its
// link in the RNEA; friction adds to τ_r; the gear meshes' efficiencies enter the projection at
// the low level, the trains' lumped efficiencies the actuator forces at the intermediate level.
#pragma once

#include "engine/format/model.hpp"
#include "engine/solve/losses.hpp"
#include "engine/solve/motion.hpp"
#include "engine/solve/small_lu.hpp"


#include <string>
#include <vector>

namespace rs {

/// Every sample of an inverse-dynamics run.
struct DynamicsRun {
  std::vector<std::string> main_joints;   ///< driven main joints D, reported at every level
  std::vector<std::string> actuators;     ///< independent coordinates u (motors at the low level)
  std::vector<double> t;                  ///< sample times [s]
  std::vector<VecX> q, qd, qdd;           ///< per sample, of the main joints D
  std::vector<VecX> tau;                  ///< per sample, τ_D on the main joints [N·m or N]
  std::vector<VecX> tau_actuator;         ///< per sample, τ_u on the actuators
  std::vector<VecX> qd_actuator;          ///< per sample, q̇_u of the actuators
  std::vector<VecX> q_all, qd_all;        ///< per sample, every coordinate (nq)
  std::vector<std::string> gateways;      ///< gateway ports joints pass through (Model::gateway_joints)
  std::vector<std::vector<Vec6>> gateway_wrench;  ///< per sample, per gateway: (m, f) on the outboard side, port frame
  std::vector<VecX> tau_friction;         ///< per sample, the bearing friction torque of each main joint D (part of τ)
  std::vector<PowerFlow> power;           ///< per sample, where the actuators' power goes
  std::vector<int> payload;               ///< per sample, the payload carried (index into Model::payloads), −1 none
  std::vector<std::vector<GearMeshForce>> gear_forces; ///< per sample, per Model::gear_loops (empty unless computed)
  double seconds_per_sample = 0.0;        ///< wall time of the dynamics per sample
};

/// What a dynamics run computes beyond the torques.
struct DynamicsRequest {
  bool gear_forces = false;  ///< each gear mesh's forces (tooth force, torques; always computed when meshes lose power)
};

/// Largest absolute value and root mean square of one column of a series of samples.
struct PeakRms {
  double peak = 0.0;  ///< max |x|
  double rms = 0.0;   ///< √(Σ x² / n)
};

/// Peak and RMS of column `column` over the samples.
PeakRms peakAndRms(const std::vector<VecX>& series, size_t column);

/// Inverse dynamics one sample at a time along a motion, every buffer allocated by the
/// constructor: sample() allocates nothing after the first sample (a sample that needs the
/// continuation, far from the last one, may). Per sample: Newton from a predictor that follows
/// the motion's step through Γ, posing only the links the loops and springs read; Γ and γ at
/// those poses; the actuators' forces through the driven copy's Γ (no second factorization).
class DynamicsSampler {
 public:
  /// Prepares the driven copy of the model (the motion's joints independent). Throws
  /// SceneError or std::runtime_error naming a motion joint that is not a coordinate, or a
  /// payload the model has not (at the motion file's line when it came from one).
  DynamicsSampler(const Model& model, const Motion& motion, const DynamicsRequest& request = {});

  /// Solves the sample at time t, warm-started from the previous sample. Throws
  /// std::runtime_error naming the time when the constraints do not close, or when the motion's
  /// joints do not determine the motion (checked at the first sample).
  void sample(double t);

  const Model& model;                   ///< the model, its independent set the actuators
  std::vector<int> prescribed;          ///< coordinates the motion moves, in its column order
  std::vector<int> main_driven;         ///< D: driven main joints, reported at every level
  VecX q, qd, qdd;                      ///< every coordinate at the last sample (nq)
  VecX tau_u;                           ///< actuator forces τ_u (model.independent)
  VecX tau_main;                        ///< τ_D on the driven main joints
  std::vector<Vec6> gateway_wrench;     ///< per model.gateway_joints: (m, f) on the outboard side, port frame
  VecX tau_friction;                    ///< bearing friction torque of each driven main joint D
  PowerFlow power;                      ///< where the actuators' power goes
  int payload = -1;                     ///< the payload carried (index into model.payloads), −1 none
  std::vector<GearMeshForce> gear_forces; ///< per model.gear_loops, when computed (has_gear_forces)
  bool has_gear_forces = false;         ///< gear_forces holds this sample's forces
  double seconds = 0.0;                 ///< wall time of the dynamics so far (motion evaluation excluded)
  int samples = 0;                      ///< samples solved so far

 private:
  Model driven_;                        // the model with the motion's joints independent
  bool shares_independent_;             // driven_.independent == model.independent: one Γ serves both
  Data ddata_, data_;                   // for driven_ and for model
  std::vector<bool> in_joint_loop_;     // coordinate on a joint loop
  const Motion* motion_;
  double t_last_ = 0.0;
  VecX qp_, qdp_, qddp_, qs_, qds_, qdds_, q_last_, step_, qdd_v_;
  std::vector<Vec6> f_ext_;
  VecX q_force_;
  VecX friction_, motor_side_;          // per coordinate: bearing friction, motor side of a lumped train
  std::vector<int> span_payload_;       // per motion payload span: index into model.payloads
  bool mesh_losses_ = false;            // some gear loop loses power (and actuation is exact)
  bool want_gear_forces_ = false;       // compute gear_forces every sample
  bool lumped_trains_ = false;          // some coordinate has a lumped train efficiency
  MatX gamma_main_t_;                   // Γ_Dᵀ (nu × nD)
  MinNormLeastSquares main_solver_;     // τ_D = (Γ_Dᵀ)⁺ τ_u
  // The model's Γ from the driven copy's (deriveModelGamma), when the actuators are as many as
  // the motion's joints: U = Γ̃_d rows u, Γ_m = Γ̃_d rows v · U⁻¹.
  bool main_are_actuators_ = false;     // D = model.independent in order: τ_D = τ_u
  bool derive_gamma_ = false;           // the model's Γ is derived, not factored again
  bool main_is_prescribed_ = false;     // D is a reordering of the prescribed set: τ_D = Uᵀ τ_u
  std::vector<int> main_in_prescribed_; // per D: its column in the prescribed set
  MatX actuator_rates_;                 // U (nu × np): q̇_u = U q̇_P
  MatX actuator_rates_inverse_, dependent_rates_;  // U⁻¹; Γ̃_d rows v (nv × np)
  SmallLu actuator_lu_;                 // of U
  VecX lu_work_;                        // its solves' scratch
  VecX tau_prescribed_;                 // Uᵀ τ_u: forces of equal power on the prescribed joints

  /// Gathers and factors U = Γ̃_d rows u. False when U is singular to working precision (the
  /// caller factors the model's own Φ instead).
  bool factorActuatorRates();
  /// Γ of the model from the driven copy's (same constraints, other independent set): Γ_m = Γ̃_d,v U⁻¹.
  void deriveModelGamma();
  /// τ_u = U⁻ᵀ Γ̃_dᵀ τ, the actuator forces of the tree forces τ, without Γ_m.
  void projectThroughDrivenCopy(const VecX& tau);
};

/// Runs inverse dynamics at `samples` evenly spaced times over the motion (at least 2).
/// The motion's joints must be coordinates of the model and must determine its motion.
/// Throws std::runtime_error naming the joint or time when they do not.
DynamicsRun inverseDynamicsAlong(const Model& model, const Motion& motion, int samples);

/// The same at given times (in order; the constraint solve warm-starts from the previous one).
DynamicsRun inverseDynamicsAt(const Model& model, const Motion& motion, const std::vector<double>& times,
                              const DynamicsRequest& request = {});

/// inverseDynamicsAlong with a request (gear forces).
DynamicsRun inverseDynamicsAlong(const Model& model, const Motion& motion, int samples, const DynamicsRequest& request);

}  // namespace rs
