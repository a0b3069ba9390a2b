// The renderer's input: an API-free description of what to draw (as MuJoCo's mjvScene),
// built by app code from the engine's results and drawn by Renderer. Nothing here knows of
// OpenGL, assimp or the engine.
//
// World coordinates are the engine's: SI metres, z up (the ground grid lies in z = const).
#pragma once

#include "render/math.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rs::render {

/// An indexed triangle mesh with one normal per vertex, in its own coordinates.
struct Mesh {
  std::vector<Vec3f> positions;        ///< vertex positions (nv)
  std::vector<Vec3f> normals;          ///< unit vertex normals (nv)
  std::vector<std::uint32_t> indices;  ///< three per triangle, counter-clockwise seen from outside
  /// The surface of a solid, closed and wound outward: its back faces are never seen, and the
  /// renderer culls them (the generators' shapes; mesh files that isClosedOutward accepts).
  bool solid = false;

  /// Number of triangles.
  std::size_t triangles() const { return indices.size() / 3; }
};

/// Axis-aligned bounds; empty until a point is added.
struct Bounds {
  Vec3f min{1e30f, 1e30f, 1e30f};     ///< smallest corner
  Vec3f max{-1e30f, -1e30f, -1e30f};  ///< largest corner

  /// True when no point has been added.
  bool empty() const { return min.x > max.x; }
  /// Grows the bounds to hold p.
  void add(Vec3f p);
  /// Grows the bounds to hold another box.
  void add(const Bounds& b);
  /// The 8 corners: bit 0 of the index picks max.x, bit 1 max.y, bit 2 max.z.
  void corners(Vec3f out[8]) const;
  /// Centre of the box.
  Vec3f center() const { return (min + max) * 0.5f; }
  /// Length of the diagonal.
  float diagonal() const { return length(max - min); }
};

/// Bounds of a mesh's vertices in its own coordinates.
Bounds meshBounds(const Mesh& mesh);

/// A rigid body to draw: a shared mesh placed in the world.
struct Body {
  std::string name;                   ///< what it is (a link's full name), for labels and messages
  std::shared_ptr<const Mesh> mesh;   ///< its shape; bodies may share one
  Mat4f transform;                    ///< world ← mesh coordinates (pose · mesh offset · scale)
  Color color{0.7f, 0.7f, 0.7f, 1};   ///< base colour; alpha < 1: translucent, drawn X-ray (see Renderer)
  bool highlight = false;             ///< selected or interfering: drawn in the highlight red
  bool unlit = false;                 ///< flat colour, no lighting (markers, exact-pixel tests)
};

/// A frame drawn as an axis triad: x red, y green, z blue.
struct Triad {
  Mat4f pose;            ///< world ← frame (rigid)
  float length = 0.1f;   ///< axis length [m]
};

/// A text label anchored at a point in the world, drawn in screen space.
struct Label {
  Vec3f position;                   ///< anchor in world coordinates
  std::string text;                 ///< what it says
  Color color{0.1f, 0.1f, 0.1f, 1};  ///< text colour
};

/// One row of a colour legend: a swatch and what it stands for.
struct LegendEntry {
  Color color;        ///< the swatch (its alpha shown as a hatched, lighter swatch when < 1)
  std::string text;   ///< what the colour means ("base", "low level", "highlighted")
};

/// Everything one frame shows.
struct Scene {
  std::vector<Body> bodies;    ///< solid bodies
  std::vector<Triad> triads;   ///< frames as axis triads
  std::vector<Label> labels;   ///< text labels
  bool grid = true;            ///< draw the ground grid under the scene
  std::string legend_title;    ///< heading of the legend ("Colour: module")
  std::vector<LegendEntry> legend;  ///< drawn in the top-left corner when not empty
};

/// World-space bounds of everything drawn (bodies and triads; the grid not included).
Bounds sceneBounds(const Scene& scene);

/// Every vertex of every body in world coordinates, and the triads' tips (for camera fitting).
std::vector<Vec3f> scenePoints(const Scene& scene);

/// The colour highlighted bodies are drawn in.
inline constexpr Color kHighlightColor{0.90f, 0.12f, 0.10f, 1};

}  // namespace rs::render
