// Mass properties of a closed triangle mesh (see mesh_inertia.hpp).
#include "engine/model/mesh_inertia.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace rs {

RigidInertia MeshVolumeProperties::withMass(double mass) const {
  RigidInertia r;
  r.mass = mass;
  r.com = centroid;
  r.I_com = I_unit * (volume > 0 ? mass / volume : 0.0);
  return r;
}

MeshVolumeProperties meshVolumeProperties(const std::vector<Vec3>& vertices,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  if (triangles.empty()) throw std::invalid_argument("the mesh has no triangles");
  for (const auto& t : triangles)
    for (std::uint32_t i : t)
      if (i >= vertices.size())
        throw std::invalid_argument("a triangle names vertex " + std::to_string(i) + " of " +
                                    std::to_string(vertices.size()));

  // Join vertices at the same position (to 1e-9 of the mesh's size), and work about the
  // centre of the bounds so that the moments do not cancel far from the origin.
  Vec3 lo = vertices[triangles[0][0]], hi = lo;
  for (const auto& t : triangles)
    for (std::uint32_t i : t) {
      lo = lo.cwiseMin(vertices[i]);
      hi = hi.cwiseMax(vertices[i]);
    }
  const Vec3 ref = 0.5 * (lo + hi);
  const double size = (hi - lo).norm();
  if (!(size > 0) || !std::isfinite(size)) throw std::invalid_argument("the mesh encloses no volume");
  const double quantum = 1e-9 * size;
  std::map<std::tuple<long long, long long, long long>, std::uint32_t> joined;
  std::vector<std::uint32_t> id(vertices.size());
  std::vector<Vec3> pts;
  for (const auto& t : triangles)
    for (std::uint32_t i : t) {
      const Vec3 p = vertices[i] - ref;
      const auto key = std::make_tuple(std::llround(p.x() / quantum), std::llround(p.y() / quantum),
                                       std::llround(p.z() / quantum));
      const auto [it, added] = joined.emplace(key, std::uint32_t(pts.size()));
      if (added) pts.push_back(p);
      id[i] = it->second;
    }

  // Closed and consistently oriented: every directed edge once, and its reverse once.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const auto& t : triangles) {
    const std::uint32_t a = id[t[0]], b = id[t[1]], c = id[t[2]];
    if (a == b || b == c || c == a) continue;  // a degenerate triangle encloses nothing
    ++directed[{a, b}];
    ++directed[{b, c}];
    ++directed[{c, a}];
  }
  int open = 0, repeated = 0;
  for (const auto& [e, n] : directed) {
    if (n > 1) ++repeated;
    const auto back = directed.find({e.second, e.first});
    if (back == directed.end()) ++open;
  }
  if (open > 0)
    throw std::invalid_argument("the mesh is not closed: " + std::to_string(open) +
                                " edges belong to one triangle only (or to two facing the same way)");
  if (repeated > 0)
    throw std::invalid_argument("the mesh is not a closed surface: " + std::to_string(repeated) +
                                " edges are shared by more than two triangles, or the triangles are not "
                                "consistently oriented");

  // For the tetrahedron (0, a, b, c), with d = a · (b × c) = 6 × its signed volume:
  //   V   = d / 6
  //   ∫x  = V (a + b + c) / 4
  //   C   = ∫ x xᵀ dV = d/120 · (a aᵀ + b bᵀ + c cᵀ + s sᵀ),  s = a + b + c
  // (the canonical tetrahedron's covariance (I + 11ᵀ)/120 mapped by A = [a b c], det A = d).
  // Summed over the triangles these are the solid's volume, first and second moments.
  double V = 0;
  Vec3 first = Vec3::Zero();
  Mat3 C = Mat3::Zero();
  for (const auto& t : triangles) {
    const Vec3& a = pts[id[t[0]]];
    const Vec3& b = pts[id[t[1]]];
    const Vec3& c = pts[id[t[2]]];
    const double d = a.dot(b.cross(c));
    const Vec3 s = a + b + c;
    V += d / 6.0;
    first += d / 24.0 * s;
    C += d / 120.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  if (V < 0) {  // the triangles face inward: every term changes sign
    V = -V;
    first = -first;
    C = -C;
  }
  if (!(V > 1e-12 * size * size * size)) throw std::invalid_argument("the mesh encloses no volume");

  MeshVolumeProperties r;
  r.volume = V;
  const Vec3 c = first / V;  // centroid about ref
  r.centroid = c + ref;
  // About the centroid (parallel axis): C_c = C − V c cᵀ; inertia I = tr(C_c) 1 − C_c.
  const Mat3 Cc = C - V * c * c.transpose();
  r.I_unit = Cc.trace() * Mat3::Identity() - Cc;
  r.I_unit = 0.5 * (r.I_unit + r.I_unit.transpose()).eval();
  return r;
}

}  // namespace rs
