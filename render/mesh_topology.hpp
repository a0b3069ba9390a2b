// Whether a mesh is the closed, outward-wound surface of a solid, so that its back faces can be
// culled: they are never seen (every one lies behind a front face of the same mesh).
#pragma once

#include "render/scene.hpp"

#include <cstddef>

namespace rs::render {

/// How a mesh's triangles join: its directed edges between positions (vertices at one place are
/// one corner, whatever their normals), those used twice the same way, those whose reverse no
/// triangle uses, and the enclosed volume V = Σ a·(b × c) / 6.
struct MeshTopology {
  std::size_t edges = 0;      ///< directed edges of the triangles with area
  std::size_t repeated = 0;   ///< directed edges used by more than one triangle (a fold or a flipped face)
  std::size_t unmatched = 0;  ///< directed edges whose reverse is used by no triangle (a hole or a crack)
  std::size_t flipped = 0;    ///< directed edges both repeated and unmatched: a face turned round
  double volume = 0.0;        ///< enclosed volume [mesh units³], positive when wound outward
};

/// The topology of `mesh` (sorting its 3 × triangles edges).
MeshTopology topologyOf(const Mesh& mesh);

/// True when `mesh` is the closed surface of a solid, wound outward: its volume is positive, no
/// face is turned round (culled, it would be a hole), and at most one directed edge in two hundred
/// is repeated or unmatched (the few folds and cracks a CAD tessellation leaves where faces
/// meet: 0.12 % on the HR120's forearm; a missing face of a small mesh, or any open sheet, is far
/// more). Its back faces can be culled.
bool isClosedOutward(const Mesh& mesh);

}  // namespace rs::render
