// SPDX-License-Identifier: MIT
// host_sim/host_math.hpp — small double-precision vector and matrix helpers for host code.
//
// Same conventions as the library (mat.hpp, camera.hpp): column vectors, p' = M·p, m[row][col],
// right-handed, eye space looks down −z with +y up, GL clip space. These are the exact
// counterparts of fixshade::look_at / perspective / orthographic / rotate, used by the scene
// loader, the quantiser and the double reference.
#pragma once

#include <cmath>

#include "scene.hpp"

namespace fixshade::host {

inline constexpr double kPi = 3.14159265358979323846;

inline V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline V3 operator-(V3 a) {
  return {-a.x, -a.y, -a.z};
}
inline V3 operator*(double s, V3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline V3 operator*(V3 a, double s) {
  return s * a;
}
inline V3 mul(V3 a, V3 b) {
  return {a.x * b.x, a.y * b.y, a.z * b.z};
}  // component-wise
inline double dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(V3 a) {
  return std::sqrt(dot(a, a));
}
// a/|a|; the zero vector stays zero.
inline V3 normalize(V3 a) {
  const double l = length(a);
  return l > 0 ? (1.0 / l) * a : V3{};
}
inline bool finite(V3 a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

inline M4 m4_identity() {
  M4 r{};
  for (int i = 0; i < 4; ++i) r[static_cast<size_t>(i)][static_cast<size_t>(i)] = 1.0;
  return r;
}

inline M4 operator*(const M4& a, const M4& b) {
  M4 r{};
  for (size_t i = 0; i < 4; ++i)
    for (size_t j = 0; j < 4; ++j) {
      double s = 0;
      for (size_t k = 0; k < 4; ++k) s += a[i][k] * b[k][j];
      r[i][j] = s;
    }
  return r;
}

// M·(p, 1), dropping w (affine matrices).
inline V3 transform_point(const M4& m, V3 p) {
  return {m[0][0] * p.x + m[0][1] * p.y + m[0][2] * p.z + m[0][3],
          m[1][0] * p.x + m[1][1] * p.y + m[1][2] * p.z + m[1][3],
          m[2][0] * p.x + m[2][1] * p.y + m[2][2] * p.z + m[2][3]};
}
// M·(p, 1) with w: out4 = {x, y, z, w}.
inline void transform_point4(const M4& m, V3 p, double out4[4]) {
  for (size_t i = 0; i < 4; ++i) out4[i] = m[i][0] * p.x + m[i][1] * p.y + m[i][2] * p.z + m[i][3];
}
// Upper-left 3×3 times v (directions).
inline V3 transform_dir(const M4& m, V3 v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

// Inverse transpose of the upper-left 3×3 (as rows of a 3×3 in an M4, translation zero).
// For a singular matrix returns the zero matrix.
inline M4 normal_matrix(const M4& m) {
  const double a = m[0][0], b = m[0][1], c = m[0][2];
  const double d = m[1][0], e = m[1][1], f = m[1][2];
  const double g = m[2][0], h = m[2][1], i = m[2][2];
  const double det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  M4 r{};
  if (det == 0) return r;
  const double s = 1.0 / det;
  // cofactor matrix / det = (M^-1)^T
  r[0][0] = (e * i - f * h) * s;
  r[0][1] = -(d * i - f * g) * s;
  r[0][2] = (d * h - e * g) * s;
  r[1][0] = -(b * i - c * h) * s;
  r[1][1] = (a * i - c * g) * s;
  r[1][2] = -(a * h - b * g) * s;
  r[2][0] = (b * f - c * e) * s;
  r[2][1] = -(a * f - c * d) * s;
  r[2][2] = (a * e - b * d) * s;
  r[3][3] = 1;
  return r;
}

inline M4 m4_translate(V3 t) {
  M4 r = m4_identity();
  r[0][3] = t.x;
  r[1][3] = t.y;
  r[2][3] = t.z;
  return r;
}

inline M4 m4_scale(V3 s) {
  M4 r = m4_identity();
  r[0][0] = s.x;
  r[1][1] = s.y;
  r[2][2] = s.z;
  return r;
}

// Right-handed rotation by deg degrees about a unit axis (Rodrigues). Counter-clockwise
// looking down the axis towards the origin, as fixshade::rotate.
inline M4 m4_rotate(V3 axis, double deg) {
  const V3 u = normalize(axis);
  const double t = deg * kPi / 180.0;
  const double c = std::cos(t), s = std::sin(t), k = 1 - c;
  M4 r = m4_identity();
  r[0][0] = c + u.x * u.x * k;
  r[0][1] = u.x * u.y * k - u.z * s;
  r[0][2] = u.x * u.z * k + u.y * s;
  r[1][0] = u.y * u.x * k + u.z * s;
  r[1][1] = c + u.y * u.y * k;
  r[1][2] = u.y * u.z * k - u.x * s;
  r[2][0] = u.z * u.x * k - u.y * s;
  r[2][1] = u.z * u.y * k + u.x * s;
  r[2][2] = c + u.z * u.z * k;
  return r;
}

// World → eye, as gluLookAt. Returns false (out untouched) when eye == target or up is
// parallel to the view direction (same test as fixshade::look_at: |f × up| < 2^-12·|f|·|up|).
inline bool m4_look_at(V3 eye, V3 target, V3 up, M4* out) {
  const V3 f0 = target - eye;
  const double lf = length(f0), lu = length(up);
  if (lf == 0 || lu == 0) return false;
  const V3 s0 = cross(f0, up);
  if (length(s0) < lf * lu / 4096.0) return false;
  const V3 f = normalize(f0);
  const V3 s = normalize(s0);
  const V3 u = cross(s, f);
  M4 r = m4_identity();
  r[0][0] = s.x, r[0][1] = s.y, r[0][2] = s.z, r[0][3] = -dot(s, eye);
  r[1][0] = u.x, r[1][1] = u.y, r[1][2] = u.z, r[1][3] = -dot(u, eye);
  r[2][0] = -f.x, r[2][1] = -f.y, r[2][2] = -f.z, r[2][3] = dot(f, eye);
  *out = r;
  return true;
}

// GL perspective with horizontal field of view fov_x_deg for a width × height frame.
inline M4 m4_perspective(double fov_x_deg, int width, int height, double near, double far) {
  const double tx = std::tan(fov_x_deg * kPi / 360.0);  // tan(fov_x / 2)
  const double ty = tx * height / width;
  M4 r{};
  r[0][0] = 1.0 / tx;
  r[1][1] = 1.0 / ty;
  r[2][2] = -(far + near) / (far - near);
  r[2][3] = -2.0 * far * near / (far - near);
  r[3][2] = -1.0;
  return r;
}

// GL orthographic projection of [−hw, hw] × [−hh, hh] × [−far, −near].
inline M4 m4_orthographic(double hw, double hh, double near, double far) {
  M4 r{};
  r[0][0] = 1.0 / hw;
  r[1][1] = 1.0 / hh;
  r[2][2] = -2.0 / (far - near);
  r[2][3] = -(far + near) / (far - near);
  r[3][3] = 1.0;
  return r;
}

}  // namespace fixshade::host
