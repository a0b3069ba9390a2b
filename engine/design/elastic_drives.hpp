// The elastic transmissions of a scene's drives (issue 14): a PlantSpec (engine/solve/plant.hpp)
// from a compiled model, the scene's `drives:` and the catalogue reducers they name.
//
// Per drive whose reducer states a stiffness, by the level of the joint's module in the model:
//   high          rigid (the paper's high level), unless ElasticDriveOptions::elastic_high;
//   intermediate  an ElasticJoint on the joint: the reducer's piecewise K1/K2/K3 (T1, T2) between
//                 the motor side θ (the reflected rotor inertia) and the joint (Spong's two-inertia axis);
//   low           the mesh where the drive's gear train first reaches the joint (its output stage;
//                 a joint driven on through a linkage: the train's last mesh) becomes an
//                 ElasticMesh, its stiffness such that the joint, its motor held, is as stiff as
//                 the reducer's K1 (heldStiffness: static condensation). Meshes are linear: K1 only.
// Damping (not published by Nabtesco or Harmonic Drive): a damping ratio, 0.05 by default, of the
// axis's mode on its reducer with its motor held and the other joints locked.
#pragma once

#include "engine/design/catalog.hpp"
#include "engine/solve/plant.hpp"

#include <string>
#include <vector>

namespace rs {

/// How the drives are made elastic.
struct ElasticDriveOptions {
  bool elastic_high = false;    ///< make the drives of high-level modules elastic too (default: rigid)
  double damping_ratio = 0.05;  ///< ζ of each axis's motor-held mode on its reducer (assumed: datasheets give none)
};

/// One drive made elastic, for the record.
struct ElasticAxis {
  std::string joint;                  ///< the main joint (full name)
  std::string reducer;                ///< the catalogue reducer it takes its stiffness from
  Level level = Level::High;          ///< the level of the joint's module
  PiecewiseStiffness stiffness;       ///< the reducer's [N·m/rad, N·m]
  double link_inertia = 0.0;          ///< J_l: inertia about the joint, other joints locked, at q_init [kg·m²]
  double damping = 0.0;               ///< c at the joint [N·m·s/rad]: 2 ζ √(K1 J_l)
  std::vector<std::string> meshes;    ///< low level: the meshes made elastic (full names)
  double mesh_scale = 0.0;            ///< low level: their common stiffness K_g [N·m/rad of gear a]
};

/// The elastic transmissions found, and why drives were left rigid.
struct ElasticDrives {
  PlantSpec spec;                     ///< for Plant(model, spec)
  std::vector<ElasticAxis> axes;      ///< one per drive made elastic
  std::vector<std::string> notes;     ///< drives left rigid, with the reason
};

/// The elastic plant specification of `model` (compiled from `scene` at its levels) from the
/// scene's drives and `catalog`. Throws SceneError at a drive naming an unknown joint
/// (sizingAxes); a drive whose reducer is not in the catalogue or states no stiffness is a note.
ElasticDrives elasticDrives(const Scene& scene, const Model& model, const Catalog& catalog,
                            const ElasticDriveOptions& options = {});

/// The static stiffness of the plant at coordinate `q` (of plant.model) with every actuator held,
/// at the plant's model's q_init, elastic elements at their first slope (static condensation):
///   K_y = Σ_g K_g (Γ̃ᵀk_g)(Γ̃ᵀk_g)ᵀ + Σ_e K1_e (e_θ − Γ̃ᵀe_q)(e_θ − Γ̃ᵀe_q)ᵀ,
///   K_q = 1 / (g K_ff⁻¹ gᵀ),   g = ∂q/∂y_f (the row of Γ̃ on the free coordinates).
/// Gravity is not part of it. Returns ∞ when q does not move with the held actuators.
double heldStiffness(Plant& plant, int q);

}  // namespace rs
