// Mesh files rewritten for an exporter's target: a file assimp reads (COLLADA .dae, ASCII STL
// and the others) written as binary STL through Assimp::Exporter ("stlb"; for a scene that
// exporter refuses, as assimp 5.2 does those of its STL importer, the same triangles in the
// same layout, written here), with its nodes' transforms
// applied and COLLADA's up axis taken as written (as render/mesh_loader.cpp draws it). Built
// as its own library (rstation_mesh_conversion, linked with assimp) so that the engine proper
// reads no mesh files.
#pragma once

#include <string>

namespace rs {

/// Writes the mesh file `source` as binary STL at `target`, creating its directory; the file
/// appears whole or not at all (written beside it, then renamed). Returns "" when done, else
/// why not ("cannot read mesh file 'x.dae': ...").
std::string convertMeshToStl(const std::string& source, const std::string& target);

}  // namespace rs
