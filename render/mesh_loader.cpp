// Mesh files through assimp (see mesh_loader.hpp). The only translation unit with assimp.
#include "render/mesh_loader.hpp"

#include "render/mesh_topology.hpp"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <tuple>

namespace rs::render {

namespace {

/// assimp's row-major aiMatrix4x4 as a column-major Mat4f.
Mat4f toMat4(const aiMatrix4x4& a) {
  Mat4f m;
  const float rows[4][4] = {{a.a1, a.a2, a.a3, a.a4}, {a.b1, a.b2, a.b3, a.b4}, {a.c1, a.c2, a.c3, a.c4},
                            {a.d1, a.d2, a.d3, a.d4}};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = rows[r][c];
  return m;
}

/// A vertex position as an exact key (welding compares bit patterns of equal floats).
using PositionKey = std::tuple<float, float, float>;

/// Appends every triangle of a node and its children, each mapped by its accumulated
/// node transform (parent · child, as assimp defines it).
void collect(const aiScene& scene, const aiNode& node, const Mat4f& parent, NormalMode mode, bool facet_normals,
             Mesh& out) {
  const Mat4f transform = parent * toMat4(node.mTransformation);
  const Mat4f normal_map = transpose(inverse(transform));
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    if (!(mesh.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    Mesh part;
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      part.positions.push_back(transformPoint(transform, {p.x, p.y, p.z}));
      const aiVector3D n = mesh.mNormals ? mesh.mNormals[v] : aiVector3D(0, 0, 1);
      part.normals.push_back(normalize(transformDirection(normal_map, {n.x, n.y, n.z})));
    }
    // A mirroring node transform (det < 0) turns the faces inside out: their order is reversed
    // so that they stay counter-clockwise seen from outside.
    const bool mirrored = determinant3(transform) < 0.0f;
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left after triangulation
      part.indices.push_back(face.mIndices[0]);
      part.indices.push_back(face.mIndices[mirrored ? 2 : 1]);
      part.indices.push_back(face.mIndices[mirrored ? 1 : 2]);
    }
    // A file without normals gets them here rather than from assimp, whose smoothing cannot
    // split a vertex the file already shares between faces (a glTF pyramid would come out
    // round). So does STL, whose normals are the facets' by definition (a tessellated CAD
    // cylinder would show every facet).
    if (!mesh.mNormals || facet_normals) part = withCreaseNormals(part, mode == NormalMode::Smooth ? 40.0f : 0.0f);
    const auto base = static_cast<std::uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), part.positions.begin(), part.positions.end());
    out.normals.insert(out.normals.end(), part.normals.begin(), part.normals.end());
    for (std::uint32_t i : part.indices) out.indices.push_back(base + i);
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], transform, mode, facet_normals, out);
}

}  // namespace

Mesh withCreaseNormals(const Mesh& mesh, float crease_deg) {
  const std::size_t nt = mesh.triangles();
  // Face normals, unnormalised: |(b − a) × (c − a)| is twice the area, so sums weight by area.
  std::vector<Vec3f> face(nt);
  std::vector<Vec3f> unit(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const Vec3f a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
                c = mesh.positions[mesh.indices[3 * t + 2]];
    face[t] = cross(b - a, c - a);
    unit[t] = normalize(face[t]);
  }
  // Triangles around each position (vertices at the same place are one corner of the surface).
  std::map<PositionKey, std::vector<std::size_t>> around;
  auto key = [&](std::uint32_t v) {
    const Vec3f p = mesh.positions[v];
    return PositionKey{p.x, p.y, p.z};
  };
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) around[key(mesh.indices[3 * t + k])].push_back(t);
  const float cos_crease = std::cos(crease_deg * std::numbers::pi_v<float> / 180.0f);
  Mesh out;
  std::map<std::tuple<float, float, float, float, float, float>, std::uint32_t> shared;
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = mesh.indices[3 * t + k];
      Vec3f n = face[t];
      if (crease_deg > 0)
        for (std::size_t other : around[key(v)])
          if (other != t && dot(unit[other], unit[t]) >= cos_crease) n = n + face[other];
      n = normalize(n);
      const Vec3f p = mesh.positions[v];
      const auto id = std::make_tuple(p.x, p.y, p.z, n.x, n.y, n.z);
      auto it = shared.find(id);
      if (it == shared.end()) {
        it = shared.emplace(id, static_cast<std::uint32_t>(out.positions.size())).first;
        out.positions.push_back(p);
        out.normals.push_back(n);
      }
      out.indices.push_back(it->second);
    }
  return out;
}

Mesh loadMeshFile(const std::string& path, NormalMode normals) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw MeshLoadError("mesh file '" + path + "' does not exist or is not a file");
  Assimp::Importer importer;
  // Coordinates are taken as written: COLLADA's up_axis is not turned into a rotation (robot
  // meshes are z-up); a scene orients a mesh with its offset instead.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Normals missing from the file are made by withCreaseNormals, not by assimp (see collect).
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!scene || !scene->mRootNode) {
    std::string why = importer.GetErrorString();
    while (!why.empty() && (why.back() == '.' || std::isspace(static_cast<unsigned char>(why.back())))) why.pop_back();
    throw MeshLoadError("cannot read mesh file '" + path + "': " + (why.empty() ? "unknown format or empty file" : why));
  }
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  Mesh out;
  collect(*scene, *scene->mRootNode, Mat4f::identity(), normals, ext == ".stl", out);
  if (out.indices.empty()) throw MeshLoadError("mesh file '" + path + "' holds no triangles");
  out.solid = isClosedOutward(out);
  return out;
}

std::shared_ptr<const Mesh> MeshCache::get(const std::string& path, NormalMode normals) {
  const auto key = std::make_pair(path, normals);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::filesystem::file_time_type modified = std::filesystem::last_write_time(path, ec);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = meshes_.find(key); it != meshes_.end() && it->second.size == size && it->second.modified == modified)
      return it->second.mesh;
  }
  // Read outside the lock: two threads may read the same file at once, and one copy is kept.
  auto mesh = std::make_shared<const Mesh>(loadMeshFile(path, normals));
  const std::lock_guard<std::mutex> lock(mutex_);
  meshes_[key] = Entry{mesh, size, modified};
  return mesh;
}

std::size_t MeshCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return meshes_.size();
}

MeshCache& MeshCache::shared() {
  static MeshCache cache;
  return cache;
}

}  // namespace rs::render
