// Small float math for the renderer (see math.hpp).
#include "render/math.hpp"

#include <cmath>

namespace rs::render {

Mat4f Mat4f::translation(Vec3f t) {
  Mat4f out;
  out(0, 3) = t.x;
  out(1, 3) = t.y;
  out(2, 3) = t.z;
  return out;
}

Mat4f Mat4f::scaling(Vec3f s) {
  Mat4f out;
  out(0, 0) = s.x;
  out(1, 1) = s.y;
  out(2, 2) = s.z;
  return out;
}

Mat4f Mat4f::rigid(const float rotation_row_major[9], Vec3f p) {
  Mat4f out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = rotation_row_major[r * 3 + c];
  out(0, 3) = p.x;
  out(1, 3) = p.y;
  out(2, 3) = p.z;
  return out;
}

Mat4f Mat4f::alignZ(Vec3f origin, Vec3f axis) {
  const Vec3f z = normalize(axis);
  // Any helper not parallel to z gives x ⟂ z; y = z × x makes (x, y, z) right-handed.
  const Vec3f helper = std::fabs(z.x) < 0.9f ? Vec3f{1, 0, 0} : Vec3f{0, 1, 0};
  const Vec3f x = normalize(cross(helper, z));
  const Vec3f y = cross(z, x);
  Mat4f out;
  const Vec3f cols[3] = {x, y, z};
  for (int c = 0; c < 3; ++c) {
    out(0, c) = cols[c].x;
    out(1, c) = cols[c].y;
    out(2, c) = cols[c].z;
  }
  out(0, 3) = origin.x;
  out(1, 3) = origin.y;
  out(2, 3) = origin.z;
  return out;
}

Mat4f operator*(const Mat4f& a, const Mat4f& b) {
  Mat4f out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      float s = 0;
      for (int k = 0; k < 4; ++k) s += a(r, k) * b(k, c);
      out(r, c) = s;
    }
  return out;
}

Vec3f transformPoint(const Mat4f& m, Vec3f x) {
  return {m(0, 0) * x.x + m(0, 1) * x.y + m(0, 2) * x.z + m(0, 3),
          m(1, 0) * x.x + m(1, 1) * x.y + m(1, 2) * x.z + m(1, 3),
          m(2, 0) * x.x + m(2, 1) * x.y + m(2, 2) * x.z + m(2, 3)};
}

Vec3f transformDirection(const Mat4f& m, Vec3f d) {
  return {m(0, 0) * d.x + m(0, 1) * d.y + m(0, 2) * d.z, m(1, 0) * d.x + m(1, 1) * d.y + m(1, 2) * d.z,
          m(2, 0) * d.x + m(2, 1) * d.y + m(2, 2) * d.z};
}

float determinant3(const Mat4f& m) {
  // det = m00 (m11 m22 − m12 m21) − m01 (m10 m22 − m12 m20) + m02 (m10 m21 − m11 m20)
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

Mat4f inverse(const Mat4f& m) {
  // Laplace expansion by complementary 2×2 minors: s_i from rows 0–1, c_i from rows 2–3;
  // det = s0c5 − s1c4 + s2c3 + s3c2 − s4c1 + s5c0, and M⁻¹ = adj(M) / det.
  auto a = [&](int r, int c) { return m(r, c); };
  const float s0 = a(0, 0) * a(1, 1) - a(1, 0) * a(0, 1);
  const float s1 = a(0, 0) * a(1, 2) - a(1, 0) * a(0, 2);
  const float s2 = a(0, 0) * a(1, 3) - a(1, 0) * a(0, 3);
  const float s3 = a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2);
  const float s4 = a(0, 1) * a(1, 3) - a(1, 1) * a(0, 3);
  const float s5 = a(0, 2) * a(1, 3) - a(1, 2) * a(0, 3);
  const float c5 = a(2, 2) * a(3, 3) - a(3, 2) * a(2, 3);
  const float c4 = a(2, 1) * a(3, 3) - a(3, 1) * a(2, 3);
  const float c3 = a(2, 1) * a(3, 2) - a(3, 1) * a(2, 2);
  const float c2 = a(2, 0) * a(3, 3) - a(3, 0) * a(2, 3);
  const float c1 = a(2, 0) * a(3, 2) - a(3, 0) * a(2, 2);
  const float c0 = a(2, 0) * a(3, 1) - a(3, 0) * a(2, 1);
  const float det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
  if (det == 0.0f) return Mat4f::identity();
  const float k = 1.0f / det;
  Mat4f b;
  b(0, 0) = (a(1, 1) * c5 - a(1, 2) * c4 + a(1, 3) * c3) * k;
  b(0, 1) = (-a(0, 1) * c5 + a(0, 2) * c4 - a(0, 3) * c3) * k;
  b(0, 2) = (a(3, 1) * s5 - a(3, 2) * s4 + a(3, 3) * s3) * k;
  b(0, 3) = (-a(2, 1) * s5 + a(2, 2) * s4 - a(2, 3) * s3) * k;
  b(1, 0) = (-a(1, 0) * c5 + a(1, 2) * c2 - a(1, 3) * c1) * k;
  b(1, 1) = (a(0, 0) * c5 - a(0, 2) * c2 + a(0, 3) * c1) * k;
  b(1, 2) = (-a(3, 0) * s5 + a(3, 2) * s2 - a(3, 3) * s1) * k;
  b(1, 3) = (a(2, 0) * s5 - a(2, 2) * s2 + a(2, 3) * s1) * k;
  b(2, 0) = (a(1, 0) * c4 - a(1, 1) * c2 + a(1, 3) * c0) * k;
  b(2, 1) = (-a(0, 0) * c4 + a(0, 1) * c2 - a(0, 3) * c0) * k;
  b(2, 2) = (a(3, 0) * s4 - a(3, 1) * s2 + a(3, 3) * s0) * k;
  b(2, 3) = (-a(2, 0) * s4 + a(2, 1) * s2 - a(2, 3) * s0) * k;
  b(3, 0) = (-a(1, 0) * c3 + a(1, 1) * c1 - a(1, 2) * c0) * k;
  b(3, 1) = (a(0, 0) * c3 - a(0, 1) * c1 + a(0, 2) * c0) * k;
  b(3, 2) = (-a(3, 0) * s3 + a(3, 1) * s1 - a(3, 2) * s0) * k;
  b(3, 3) = (a(2, 0) * s3 - a(2, 1) * s1 + a(2, 2) * s0) * k;
  return b;
}

Mat4f transpose(const Mat4f& m) {
  Mat4f out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = m(c, r);
  return out;
}

Mat4f lookAt(Vec3f eye, Vec3f target, Vec3f up) {
  // Rows of the rotation are the camera axes in world coordinates: s (right), u (up), −f
  // (the camera looks down its −z); the translation moves the eye to the origin.
  const Vec3f f = normalize(target - eye);
  const Vec3f s = normalize(cross(f, up));
  const Vec3f u = cross(s, f);
  Mat4f out;
  out(0, 0) = s.x, out(0, 1) = s.y, out(0, 2) = s.z, out(0, 3) = -dot(s, eye);
  out(1, 0) = u.x, out(1, 1) = u.y, out(1, 2) = u.z, out(1, 3) = -dot(u, eye);
  out(2, 0) = -f.x, out(2, 1) = -f.y, out(2, 2) = -f.z, out(2, 3) = dot(f, eye);
  return out;
}

Mat4f perspective(float fovy, float aspect, float n, float f) {
  // x' = (c/aspect) x, y' = c y, depth mapped so that z = −n → −1 and z = −f → +1; c = cot(fovy/2).
  const float c = 1.0f / std::tan(fovy / 2);
  Mat4f out;
  out(0, 0) = c / aspect;
  out(1, 1) = c;
  out(2, 2) = (f + n) / (n - f);
  out(2, 3) = 2 * f * n / (n - f);
  out(3, 2) = -1;
  out(3, 3) = 0;
  return out;
}

Mat4f orthographic(float l, float r, float b, float t, float n, float f) {
  Mat4f out;
  out(0, 0) = 2 / (r - l);
  out(1, 1) = 2 / (t - b);
  out(2, 2) = -2 / (f - n);
  out(0, 3) = -(r + l) / (r - l);
  out(1, 3) = -(t + b) / (t - b);
  out(2, 3) = -(f + n) / (f - n);
  return out;
}

}  // namespace rs::render
