// Modal analysis of a plant (engine/solve/plant.hpp) about a pose, its actuators held (the
// motors locked by their servos): the free coordinates y_f (the link sides of elastic joints,
// the coordinates elastic meshes free) vibrate as
//   M_f ÿ_f + C_f ẏ_f + K_f y_f = 0,
// M_f the block of the plant's mass matrix [M_r, Γ̃ᵀB; BᵀΓ̃, A] (Plant::massMatrix) on y_f; K_f = −∂F_f/∂y_f and
// C_f = −∂F_f/∂ẏ_f with F = τ − h(y, ẏ) the plant's net generalized force (central differences),
// so K_f holds the elastic elements' stiffness, the springs' and gravity's. The natural
// frequencies solve K_f φ = ω² M_f φ (generalized symmetric eigenproblem); the damping ratios are
// the modal ones, ζ = φᵀ C_f φ / (2 ω) for M_f-normalised φ (proportional damping assumed).
#pragma once

#include "engine/solve/plant.hpp"

#include <string>
#include <vector>

namespace rs {

/// One mode of vibration.
struct Mode {
  double frequency = 0.0;      ///< f = ω / 2π [Hz]; negative when ω² < 0 (the pose is unstable in it)
  double damping_ratio = 0.0;  ///< ζ
  VecX shape;                  ///< φ over the free coordinates, largest entry 1
};

/// The modes of a plant at a pose, lowest first.
struct ModalAnalysis {
  std::vector<std::string> coordinates;  ///< names of the free coordinates y_f (θ of an elastic joint: "J (motor)")
  std::vector<int> free;                 ///< their indices in y
  std::vector<Mode> modes;               ///< lowest frequency first
  MatX mass, stiffness, damping;         ///< M_f, K_f, C_f
  VecX rest;                             ///< y linearised about (held: the free coordinates at rest under the load)
};

/// Moves the free coordinates of y (those no actuator holds) to rest under the actuators'
/// torques tau, the held ones where they are: Newton on ÿ_free(y, ẏ = 0) = 0 with a
/// forward-difference Jacobian (to |ÿ| < 1e-9, at most 30 steps). The elastic elements end up
/// deflected under the load. `q`, `qd`: the plant's coordinates, warm start and scratch.
void staticEquilibrium(Plant& plant, VecX& y, const VecX& tau_actuators, VecX& q, VecX& qd);

/// Modes about the pose q of the plant's coordinates (closed; rates zero), the actuators holding
/// it with the forces tau_actuators (the rigid model's independent order: the holding torques):
/// linearised where the free coordinates come to rest (staticEquilibrium), so each elastic
/// element on the slope of its load.
/// Empty when every coordinate is held (a rigid model with every joint actuated has no modes).
/// With hold_actuators false every coordinate of y is free (a free drive train: its rigid-body
/// modes come out at 0 Hz, or as the gravity's pendulum modes).
ModalAnalysis modalAnalysis(Plant& plant, const VecX& q, const VecX& tau_actuators, bool hold_actuators = true);

}  // namespace rs
