// The collision shapes of a compiled model's links: every collision shape of a link, or its
// visuals where it has none, each at its offset — mesh files (through the renderer's mesh
// cache, so each file is read once, and one triangle mesh per file and scale, shared) and
// box, cylinder, sphere primitives as FCL primitives — or, without any, primitives sized as the renderer's
// procedural stand-ins (render_scene.hpp): a capsule of radius r from the link origin to each
// port, a cylinder over each gear's tip circle and face width, a sphere of 1.3 r on a link
// with all ports at its origin, the base plate on a ground with nothing else.
#pragma once

#include "engine/collide/interference.hpp"
#include "engine/model/graph.hpp"
#include "render/mesh_loader.hpp"

#include <vector>

namespace rs::app {

/// Shapes per compiled link (nlinks entries). A mesh that cannot be loaded throws SceneError
/// naming the link and the file; warnings get one entry per mesh that is open or not a
/// 2-manifold (it is still checked).
std::vector<std::vector<CollisionShape>> collisionShapes(const FlatGraph& graph, const Model& model,
                                                         render::MeshCache& meshes, std::vector<Diagnostic>& warnings);

}  // namespace rs::app
