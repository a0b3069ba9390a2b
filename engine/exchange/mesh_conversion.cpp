// Mesh files to binary STL (see mesh_conversion.hpp).
#include "engine/exchange/mesh_conversion.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace rs {

std::string convertMeshToStl(const std::string& source, const std::string& target) {
  Assimp::Importer importer;
  // As the renderer reads it: coordinates as written (no up-axis rotation), points and lines
  // dropped, triangles only; the nodes' transforms (and COLLADA's unit) baked into the vertices.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                         aiProcess_PreTransformVertices;
  const aiScene* scene = importer.ReadFile(source, flags);
  if (!scene || !scene->mRootNode) return "cannot read mesh file '" + source + "': " + importer.GetErrorString();
  unsigned faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  if (faces == 0) return "mesh file '" + source + "' holds no triangles";
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(scene, "stlb");
  if (!blob) return "cannot write '" + source + "' as STL: " + exporter.GetErrorString();
  std::error_code ec;
  const fs::path out(target);
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path(), ec);
  if (ec) return "cannot create directory '" + out.parent_path().string() + "': " + ec.message();
  const fs::path temporary = out.string() + ".partial";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file.write(static_cast<const char*>(blob->data), static_cast<std::streamsize>(blob->size));
    if (!file.good()) {
      fs::remove(temporary, ec);
      return "cannot write '" + out.string() + "'";
    }
  }
  fs::rename(temporary, out, ec);
  if (ec) {
    fs::remove(temporary, ec);
    return "cannot write '" + out.string() + "'";
  }
  return "";
}

}  // namespace rs
