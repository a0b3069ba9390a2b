// Simulation forward in time of a plant (engine/solve/plant.hpp) under joint-space control.
//
// Controller, every 1/rate s with a zero-order hold (the torques stay constant in between):
//   τ = sat(τ_ff + K_p (y_ref − y) + K_d (ẏ_ref − ẏ))      on each actuator,
// y the actuator's position (the motor side θ of an elastic joint: a motor encoder), y_ref
// from the motion through the rigid model at the plant's level, τ_ff the inverse dynamics at the
// feed-forward level (computed torque; none for plain PD), carried to the plant's actuators by
// equal power, τ_u = Cᵀ τ_D (C: the rigid model's main-joint coupling, q̇_D = C q̇_u). Gains per
// actuator from the rigid reduced mass matrix at the start, m_i = M_r,ii:
//   K_p = m_i ω_c²,  K_d = 2 ζ m_i ω_c,   ω_c = 2π · bandwidth.
// sat clips to the actuator's torque limit. Integration of the state x = (y, ẏ), ẋ = (ẏ, ÿ(y, ẏ, τ)):
// classical Runge–Kutta (RK4) at a fixed step, or CVODE's BDF (stiff_integrator.hpp) restarted at
// each period's start, where the held torque jumps, and stopped at its end. Either way every
// evaluation of ÿ closes the loops for the dependent coordinates (coordinate partitioning: the
// state holds only y), so the loops and gear rows hold to the loop solver's tolerance throughout.
#pragma once

#include "engine/solve/motion.hpp"
#include "engine/solve/plant.hpp"

#include <string>
#include <vector>

namespace rs {

/// Feed-forward of the controller.
enum class Controller { PD, ComputedTorque };

/// How the state advances over a control period.
enum class Integrator {
  RK4,  ///< classical Runge–Kutta, fixed step: SimulationOptions::substeps a period
  BDF   ///< CVODE's variable-order, variable-step BDF to rtol and atol (stiff_integrator.hpp)
};

/// How a simulation runs.
struct SimulationOptions {
  Controller controller = Controller::ComputedTorque;  ///< PD alone, or PD with inverse-dynamics feed-forward
  double rate = 1000.0;          ///< controller rate [Hz]
  Integrator integrator = Integrator::RK4;  ///< RK4 at a fixed step, or BDF for a stiff plant
  int substeps = 0;              ///< RK4 steps per control period; 0: from the plant's fastest mode (h ≤ 1/ω_max)
  double rtol = 1e-8;            ///< BDF: relative tolerance of the local error (see simulate.cpp)
  double atol = 1e-9;            ///< BDF: absolute tolerance of the positions y [rad, m]; of the rates ẏ, atol · rate
  double settle = 0.5;           ///< simulated time after the motion ends [s]
  double bandwidth = 10.0;       ///< ω_c / 2π of the PD gains [Hz]
  double damping_ratio = 1.0;    ///< ζ of the PD gains
  VecX torque_limit;             ///< per actuator of the rigid model (its independent order); empty or ∞: none
  int tool_frame = -1;           ///< frame whose tracking error is reported (Model::frame_*), −1 none
  double settle_tolerance = 1e-4; ///< |p − p_final| that counts as settled [m]
};

/// The record of a simulation, one sample per control period (and the start).
struct SimulationRun {
  std::vector<std::string> joints;     ///< main joints D
  std::vector<std::string> actuators;  ///< the rigid model's actuators
  std::vector<double> t;               ///< [s]
  std::vector<VecX> q, q_ref;          ///< per sample, main joints D: actual and reference
  std::vector<VecX> motor;             ///< per sample, actuator positions y (θ at elastic joints)
  std::vector<VecX> tau;               ///< per sample, actuator torques applied (after saturation)
  std::vector<VecX> elastic;           ///< per sample, the elastic elements' torques
  std::vector<double> tool_error;      ///< per sample, |p − p_ref| of the tool frame [m]
  std::vector<double> tool_angle_error;///< per sample, |log(R_refᵀ R)| [rad]
  std::vector<Vec3> tool_position;     ///< per sample, p of the tool frame [m]
  double motion_end = 0.0;             ///< when the motion ends [s]
  double peak_tool_error = 0.0;        ///< max tool_error while the motion runs [m]
  double peak_tool_angle_error = 0.0;  ///< max tool_angle_error while the motion runs [rad]
  double residual_vibration = 0.0;     ///< max |p − p_final| after the motion ends [m]
  double settling_time = 0.0;          ///< after the end, when |p − p_final| stays under the tolerance [s] (−1: never)
  double final_tool_error = 0.0;       ///< tool_error at the last sample (static deflection) [m]
  std::vector<double> peak_joint_error;///< per main joint, max |q − q_ref| [rad or m]
  int saturated = 0;                   ///< control periods with some torque clipped
  double max_loop_residual = 0.0;      ///< largest loop residual over every step
  Integrator integrator = Integrator::RK4; ///< the integrator that ran
  int steps = 0;                       ///< integration steps: RK4's, or BDF's (accepted, over every period)
  int substeps = 0;                    ///< RK4 steps a control period used (0 under BDF: its step varies)
  long rhs_evaluations = 0;            ///< evaluations of ÿ(y, ẏ, τ) by the integrator (BDF: its Jacobians' included)
  long jacobians = 0;                  ///< BDF: difference-quotient Jacobians (2 ny evaluations each)
  double seconds = 0.0;                ///< wall time of the integration (references excluded)
};

/// Simulates `plant` (built on `rigid`) following `motion` for its duration and options.settle
/// more. `feedforward` is the model whose inverse dynamics gives τ_ff (the same object as `rigid`
/// for the plant's own level). Throws std::runtime_error when the loops fail to close or the
/// motion cannot be followed; a motion joint unknown to a model throws as inverse dynamics does.
SimulationRun simulate(const Model& rigid, Plant& plant, const Model& feedforward, const Motion& motion,
                       const SimulationOptions& options);

}  // namespace rs
