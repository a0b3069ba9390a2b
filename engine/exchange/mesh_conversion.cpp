// Mesh files to binary STL (see mesh_conversion.hpp).
#include "engine/exchange/mesh_conversion.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace rs {
namespace {

/// Binary STL of every triangle of `scene` (its node transforms already applied), each with
/// its unit normal n = (b − a) × (c − a) / |…|.
std::string binaryStl(const aiScene& scene) {
  std::string out(80, '\0');
  std::uint32_t faces = 0;
  for (unsigned m = 0; m < scene.mNumMeshes; ++m)
    for (unsigned f = 0; f < scene.mMeshes[m]->mNumFaces; ++f) faces += scene.mMeshes[m]->mFaces[f].mNumIndices == 3;
  auto put = [&](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
  put(&faces, 4);  // little-endian on the machines RStation builds on (x86-64, aarch64)
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      const aiVector3D a = mesh.mVertices[face.mIndices[0]], b = mesh.mVertices[face.mIndices[1]],
                       c = mesh.mVertices[face.mIndices[2]];
      aiVector3D n = (b - a) ^ (c - a);
      n.NormalizeSafe();
      for (const aiVector3D& v : {n, a, b, c}) {
        const float xyz[3] = {v.x, v.y, v.z};
        put(xyz, sizeof xyz);
      }
      const std::uint16_t spare = 0;
      put(&spare, 2);
    }
  }
  return out;
}

}  // namespace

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
  // assimp 5.2's exporter refuses (null, no message) a scene its own STL importer made (an
  // ASCII STL, which MuJoCo cannot read): then the same triangles are written by hand in the
  // same layout, 80-byte header, face count, per face normal, three vertices, 2 spare bytes.
  const std::string written = blob ? std::string(static_cast<const char*>(blob->data), blob->size) : binaryStl(*scene);
  std::error_code ec;
  const fs::path out(target);
  if (!out.parent_path().empty()) fs::create_directories(out.parent_path(), ec);
  if (ec) return "cannot create directory '" + out.parent_path().string() + "': " + ec.message();
  const fs::path temporary = out.string() + ".partial";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file.write(written.data(), static_cast<std::streamsize>(written.size()));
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
