// Closed, outward-wound meshes (mesh_topology.hpp).
#include "render/mesh_topology.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace rs::render {

namespace {

/// A position by its exact bits (vertices split for their normals share them).
struct PositionBits {
  std::uint32_t x, y, z;
  bool operator==(const PositionBits&) const = default;
};

struct PositionBitsHash {
  std::size_t operator()(const PositionBits& p) const {
    std::uint64_t h = p.x;
    h = h * 0x9E3779B97F4A7C15ull ^ p.y;
    h = h * 0x9E3779B97F4A7C15ull ^ p.z;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

PositionBits bitsOf(const Vec3f& p) {
  // + 0.0f makes −0 the same place as +0 (a lathe's axis points are 0·cos θ of either sign).
  const float x = p.x + 0.0f, y = p.y + 0.0f, z = p.z + 0.0f;
  PositionBits b;
  std::memcpy(&b.x, &x, 4);
  std::memcpy(&b.y, &y, 4);
  std::memcpy(&b.z, &z, 4);
  return b;
}

}  // namespace

MeshTopology topologyOf(const Mesh& mesh) {
  MeshTopology out;
  const std::size_t nt = mesh.triangles();
  // One id per distinct position.
  std::unordered_map<PositionBits, std::uint32_t, PositionBitsHash> ids;
  ids.reserve(mesh.positions.size());
  std::vector<std::uint32_t> corner(mesh.positions.size());
  for (std::size_t v = 0; v < mesh.positions.size(); ++v)
    corner[v] = ids.emplace(bitsOf(mesh.positions[v]), static_cast<std::uint32_t>(ids.size())).first->second;
  // Directed edges a → b as (a << 32 | b), sorted.
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * nt);
  double six_volume = 0.0;
  for (std::size_t t = 0; t < nt; ++t) {
    const std::uint32_t i[3] = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    const std::uint32_t c[3] = {corner[i[0]], corner[i[1]], corner[i[2]]};
    if (c[0] == c[1] || c[1] == c[2] || c[2] == c[0]) continue;  // degenerate: no area, no edges
    for (int k = 0; k < 3; ++k) edges.push_back(std::uint64_t(c[k]) << 32 | c[(k + 1) % 3]);
    const Vec3f a = mesh.positions[i[0]], b = mesh.positions[i[1]], d = mesh.positions[i[2]];
    // 6V += a · (b × d)
    six_volume += double(a.x) * (double(b.y) * d.z - double(b.z) * d.y) +
                  double(a.y) * (double(b.z) * d.x - double(b.x) * d.z) +
                  double(a.z) * (double(b.x) * d.y - double(b.y) * d.x);
  }
  std::sort(edges.begin(), edges.end());
  out.edges = edges.size();
  out.volume = six_volume / 6.0;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const bool repeated = k + 1 < edges.size() && edges[k + 1] == edges[k];
    const std::uint64_t reverse = (edges[k] << 32) | (edges[k] >> 32);
    const bool unmatched = !std::binary_search(edges.begin(), edges.end(), reverse);
    out.repeated += repeated;
    out.unmatched += unmatched;
    out.flipped += repeated && unmatched;
  }
  return out;
}

bool isClosedOutward(const Mesh& mesh) {
  if (mesh.triangles() < 4) return false;  // the smallest closed surface is a tetrahedron
  const MeshTopology t = topologyOf(mesh);
  return t.volume > 0.0 && t.flipped == 0 && 200 * (t.repeated + t.unmatched) <= t.edges;
}

}  // namespace rs::render
