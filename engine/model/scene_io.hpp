// Scene files (scenes/FORMAT.md): loading a scene and the module files it includes into a
// Scene, and saving a Scene back, one file per included module. yaml-cpp stays out of here.
#pragma once

#include "engine/model/graph.hpp"

#include <string>

namespace rs {

/// How lenient loading is.
struct LoadOptions {
  bool missing_mesh_is_warning = false;  ///< a mesh file that does not exist only warns (renderer stand-ins)
};

/// Reads the scene file at `path` and every module file it includes, and checks that the
/// result flattens. Throws SceneError listing every problem, each with file:line:col and the
/// element; never returns half a scene.
Scene loadScene(const std::string& path, const LoadOptions& options = {});

/// Reads a module file (and the files it includes) on its own, to be included in a scene
/// under `name` ("" : the name it declares, else its file's stem). Throws SceneError listing
/// every problem, as loadScene; the module is checked to flatten by itself.
Module loadModuleFile(const std::string& path, const std::string& name = "", const LoadOptions& options = {});

/// Writes the top module to `path` and each module included from a file to that file,
/// relative to its including file's directory, so that loading the result gives the same
/// flattened graph. Every file is written to a temporary file in its directory and renamed
/// into place only when all were written. Throws std::runtime_error naming the file on failure.
void saveScene(const Scene& scene, const std::string& path);

}  // namespace rs
