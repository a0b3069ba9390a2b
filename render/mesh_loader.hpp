// Mesh files through assimp (OBJ, STL, glTF 2, COLLADA and whatever else assimp reads),
// loaded once and cached by path. The only translation unit that includes assimp.
#pragma once

#include "render/scene.hpp"

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

namespace rs::render {

/// A mesh file that could not be read or holds no triangles; what() names the file.
class MeshLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How vertex normals are made when a file has none.
enum class NormalMode {
  Smooth,  ///< averaged over faces meeting at less than 40° (CAD edges stay sharp)
  Flat,    ///< one normal per face
};

/// The mesh with normals recomputed: each triangle corner takes the area-weighted mean of
/// the normals of the triangles around its position whose normals lie within `crease_deg`
/// of its own triangle's (0: flat shading); corners with equal position and normal are then
/// shared again.
Mesh withCreaseNormals(const Mesh& mesh, float crease_deg);

/// Reads every mesh of a file into one Mesh in the file's coordinates (node transforms
/// applied, triangulated, identical vertices joined). Normals a file does not have, and an STL
/// file's facet normals, are made by withCreaseNormals (40° for Smooth, 0 for Flat); other
/// files' own normals are kept. Throws MeshLoadError.
Mesh loadMeshFile(const std::string& path, NormalMode normals = NormalMode::Smooth);

/// Loaded meshes by (path, normal mode): each file is read once while it stays as it was on
/// disk (its size and modification time; a file rewritten is read again). Safe to share
/// between threads.
class MeshCache {
 public:
  /// The mesh of a file, read on first use. Throws MeshLoadError (and caches nothing then).
  std::shared_ptr<const Mesh> get(const std::string& path, NormalMode normals = NormalMode::Smooth);
  /// Number of files read so far.
  std::size_t size() const;

  /// One cache for the whole process, for commands that draw the same robot several times
  /// (`rstation report`: its pictures, workspace, frequency map and interference shapes).
  static MeshCache& shared();

 private:
  struct Entry {
    std::shared_ptr<const Mesh> mesh;
    std::uintmax_t size = 0;                       // the file's size when read
    std::filesystem::file_time_type modified{};    // and its modification time
  };
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, NormalMode>, Entry> meshes_;
};

}  // namespace rs::render
