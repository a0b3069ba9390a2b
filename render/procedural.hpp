// Procedural meshes for links that have no mesh file, markers and gears. Every shape is
// built in its own frame, with outward normals and counter-clockwise triangles.
#pragma once

#include "render/scene.hpp"

namespace rs::render {

/// A box centred at the origin with the given full edge lengths (flat normals).
Mesh boxMesh(Vec3f size);

/// A closed cylinder of `radius` along +z from z = 0 to z = `height`, `segments` around
/// (smooth sides, flat caps).
Mesh cylinderMesh(float radius, float height, int segments = 24);

/// A capsule (cylinder with hemispherical ends) along +z whose axis runs from z = 0 to
/// z = `height`; the ends reach to −radius and height + radius.
Mesh capsuleMesh(float radius, float height, int segments = 24, int rings = 6);

/// A UV sphere of `radius` at the origin.
Mesh sphereMesh(float radius, int segments = 24, int rings = 12);

/// An arrow of unit length along +z from the origin: a shaft of `shaft_radius` and a cone
/// head of `head_radius` over the last `head_length` (all as fractions of the length).
Mesh arrowMesh(float shaft_radius = 0.035f, float head_radius = 0.08f, float head_length = 0.25f, int segments = 16);

/// A spur gear with `teeth` involute teeth of module `module` (pitch diameter m·z,
/// addendum m, dedendum 1.25 m, 20° pressure angle), axis +z, faces at z = ±face_width/2,
/// with a bore of half the root diameter. Internal (a ring gear): the teeth point inwards,
/// tip circle r_p − m, root circle r_p + 1.25 m, an outer rim 2 m beyond the root. Throws
/// std::invalid_argument when teeth < 6 or module or face_width is not positive.
Mesh gearMesh(int teeth, float module, float face_width, bool internal = false);

/// Appends `part`, mapped by `transform` (rigid, or with positive scale), to `mesh`.
void appendMesh(Mesh& mesh, const Mesh& part, const Mat4f& transform);

}  // namespace rs::render
