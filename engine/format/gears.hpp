// Gear loops (the paper's BuildGM, §3.1.2; Tsai 1988): every gear mesh present closes a loop
// through the graph, and the joint coordinates on that loop obey one exact linear constraint.
//
//   gear a ──mesh── gear b            carrier c: the link in which both gear axes are fixed
//      │               │
//   joints collinear   joints collinear           (Assumption 1: between the carrier and a gear
//   with a's axis      with b's axis                every joint turns about that gear's axis)
//      └──── carrier ──┘
//
// With θ_a = Σ s_n σ_n q_n the turn of a relative to the carrier along the path c → a (and θ_b
// likewise), the pitch points of a and b have equal velocities relative to the carrier:
//   r_a θ̇_a t_a = r_b θ̇_b t_b    ⇒    θ_a − ε (r_b/r_a) θ_b = const,   ε = t_a·t_b = ±1,
// so the coefficients are k_n = s_n σ_n on a's side and k_n = −ε r s_n σ_n on b's, r = r_b/r_a.
// The signs are the paper's three checkpoints:
//   1. s_n = +1 when the walk from the carrier to the gear passes joint n from its parent to
//      its child (the joint's direction agrees with the walk), −1 otherwise;
//   2. σ_n = +1 when joint n's axis points the way of the gear's axis, −1 when opposite;
//   3. ε = t_a·t_b, where t = u × (P − c)/|P − c| is the sense in which a positive turn about
//      the gear's axis u moves its pitch point P (Assumption 2: the same sense gives −r).
// Worked examples, both gears on bearings in one frame with axes along +z:
//   spur, a 20 teeth, b 40 teeth: ε = −1, k = (+1, +2): θ_a + 2 θ_b = 0, b turns at −0.5 × a;
//   internal, ring a 60 teeth, pinion b 20 teeth: ε = +1, k = (+1, −1/3): the pinion turns
//   3 times as fast as the ring, the same way;
//   rack (a, travel along +x) on a pinion b of radius 0.02 m about +z lying on the rack's −y side
//   (pitch point above the pinion's centre): ε = −1, k = (+1, +0.02): x = −0.02 θ_b.
// Belts and chains: the same rule with the two tangent points of the span (open: ε = t_a·t_b =
// +1 for axes the same way, crossed: −1); racks have a pitch line, and their side's joints are
// prismatic joints along it.
#pragma once

#include "engine/format/model.hpp"

#include <vector>

namespace rs {

/// The transmission of a compiled model: gear bodies, gear loops and motor rotors present.
struct TransmissionExtraction {
  std::vector<GearBody> gears;       ///< gear bodies on present links
  std::vector<GearLoop> loops;       ///< one per present mesh, offsets at model.q_init
  std::vector<MotorRotor> motors;    ///< motor rotors present
};

/// BuildGM: finds, for every mesh present (its module at the low level), the gear loop, its
/// carrier and the joints on each side, checks Assumption 1 and the mesh geometry, and derives
/// the coefficient vector with the signs above. Needs a model whose links, coordinates, cut
/// joints and q_init are compiled (gear_loops may be empty). Throws SceneError naming the mesh,
/// the gears, the carrier and the offending joint when a model violates Assumption 1, when two
/// gears share no carrier, when axes are neither parallel nor intersecting, or when the geometry
/// does not mesh (centre distance, cone apex, rack distance).
TransmissionExtraction extractTransmission(const FlatGraph& graph, const Model& model);

/// Eliminates the gear rows once for the model's independent set u and dependent set v: the
/// rows G q = offset (one per gear loop, G_n = k_n) are linear with constant coefficients, so
///   G_v q_v = offset − G_u q_u   ⇔   q_v = G_v⁺ (offset − G_u q_u) + N z,   G_v N = 0,
/// with N (nv × nz) an orthonormal basis of G_v's null space (SVD, rank 1e-10 relative).
/// Writes data.gear_null, data.gear_particular = G_v⁺, data.gear_gamma = −G_v⁺ G_u, the
/// coordinate index maps and the gear rows of data.constraint_jacobian, and sizes the reduced
/// joint-loop system (6·ncut × nz). Data(model) calls it.
void eliminateGearRows(const Model& model, Data& data);

}  // namespace rs
