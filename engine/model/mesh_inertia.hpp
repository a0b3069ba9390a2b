// Mass properties of a closed triangle mesh of uniform density, by the divergence theorem:
// the solid is the signed sum of the tetrahedra (origin, a, b, c) over its outward-facing
// triangles (Mirtich 1996; Eberly, "Polyhedral mass properties"). Used by the editor's
// "Inertia from mesh"; knows nothing of mesh files or render types.
#pragma once

#include "engine/lie/se3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace rs {

/// Volume, centroid and second moments of a closed mesh at unit density.
struct MeshVolumeProperties {
  double volume = 0.0;             ///< V [m³], > 0
  Vec3 centroid = Vec3::Zero();    ///< centre of volume, in the mesh's coordinates [m]
  Mat3 I_unit = Mat3::Zero();      ///< inertia about the centroid at density 1 [m⁵] (× ρ gives kg·m²)
  /// The rigid inertia of the solid with mass m (density m / V).
  RigidInertia withMass(double mass) const;
  /// The rigid inertia of the solid with density ρ [kg/m³].
  RigidInertia withDensity(double density) const { return withMass(density * volume); }
};

/// Mass properties of the solid bounded by a closed triangle mesh: `triangles` index
/// `vertices`, three per triangle, consistently oriented (either way: an inward-facing mesh is
/// turned outward). Vertices at the same position are joined first (mesh files repeat them per
/// face). Throws std::invalid_argument naming the reason when the mesh is not closed (an edge
/// not shared by exactly two triangles of opposite sense, with the count of such edges), has
/// no triangles, indexes outside `vertices`, or encloses no volume.
MeshVolumeProperties meshVolumeProperties(const std::vector<Vec3>& vertices,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles);

}  // namespace rs
