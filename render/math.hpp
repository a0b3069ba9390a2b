// Small float math for the renderer: 3-vectors, RGBA colours and 4×4 column-major matrices,
// as OpenGL takes them. render/ has its own types so that it needs neither Eigen nor any
// engine header (DESIGN.md §1: render/ knows nothing of the engine).
//
// Conventions: a Mat4f maps column vectors, y = M x; m[c * 4 + r] is row r of column c;
// a rigid transform world ← body is [R p; 0 1].
#pragma once

#include <cmath>

namespace rs::render {

/// A 3-vector of floats (a point or a direction).
struct Vec3f {
  float x = 0, y = 0, z = 0;  ///< components
};

/// Component-wise sum.
inline Vec3f operator+(Vec3f a, Vec3f b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
/// Component-wise difference.
inline Vec3f operator-(Vec3f a, Vec3f b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
/// Scaling by a number.
inline Vec3f operator*(Vec3f a, float s) { return {a.x * s, a.y * s, a.z * s}; }
/// Scaling by a number.
inline Vec3f operator*(float s, Vec3f a) { return a * s; }
/// Dot product.
inline float dot(Vec3f a, Vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// Cross product a × b.
inline Vec3f cross(Vec3f a, Vec3f b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
/// Euclidean length.
inline float length(Vec3f a) { return std::sqrt(dot(a, a)); }
/// a / |a|, or a itself when it is zero.
inline Vec3f normalize(Vec3f a) {
  const float n = length(a);
  return n > 0 ? a * (1.0f / n) : a;
}

/// A linear RGBA colour, each channel in [0, 1].
struct Color {
  float r = 0, g = 0, b = 0, a = 1;  ///< red, green, blue, opacity
};

/// A 4×4 matrix, column-major (see the header comment).
struct Mat4f {
  float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};  ///< identity by default

  /// Element at row r, column c.
  float& operator()(int r, int c) { return m[c * 4 + r]; }
  /// Element at row r, column c.
  float operator()(int r, int c) const { return m[c * 4 + r]; }
  /// The identity.
  static Mat4f identity() { return {}; }
  /// A translation by t.
  static Mat4f translation(Vec3f t);
  /// A scaling by s along each axis.
  static Mat4f scaling(Vec3f s);
  /// The rigid transform [R p] from a row-major 3×3 rotation and a translation.
  static Mat4f rigid(const float rotation_row_major[9], Vec3f p);
  /// The rigid transform whose z axis points along `axis` (x, y completed arbitrarily but
  /// deterministically), with origin at `origin`.
  static Mat4f alignZ(Vec3f origin, Vec3f axis);
};

/// Matrix product a · b.
Mat4f operator*(const Mat4f& a, const Mat4f& b);
/// Maps a point: (M [x 1])_xyz (no perspective divide).
Vec3f transformPoint(const Mat4f& m, Vec3f x);
/// Maps a direction: the upper-left 3×3 of M times d.
Vec3f transformDirection(const Mat4f& m, Vec3f d);
/// The general inverse (cofactors); the identity when M is singular.
Mat4f inverse(const Mat4f& m);
/// Determinant of the upper-left 3×3 (the linear part): negative when `m` mirrors.
float determinant3(const Mat4f& m);
/// The transpose.
Mat4f transpose(const Mat4f& m);

/// View matrix of a camera at `eye` looking at `target` with `up` roughly up (as gluLookAt).
Mat4f lookAt(Vec3f eye, Vec3f target, Vec3f up);
/// Perspective projection (as gluPerspective), vertical field of view in radians.
Mat4f perspective(float fovy, float aspect, float near_plane, float far_plane);
/// Orthographic projection of the box [l, r] × [b, t] × [−n, −f] in view space (as glOrtho).
Mat4f orthographic(float l, float r, float b, float t, float near_plane, float far_plane);

}  // namespace rs::render
