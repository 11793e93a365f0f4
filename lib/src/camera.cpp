// SPDX-License-Identifier: MIT
#include "fixshade/camera.hpp"

#include "fixshade/internal/imath.hpp"

namespace fixshade {
namespace {

struct V64 {
  int64_t x, y, z;
};

V64 sub(Vec3q a, Vec3q b) {
  return {int64_t{a.x.raw()} - b.x.raw(), int64_t{a.y.raw()} - b.y.raw(), int64_t{a.z.raw()} - b.z.raw()};
}

// Cross product of Q16.16 vectors (differences may reach 2^17): components up to 2^35
// before the shift; shifted back to Q16.16 with rounding. Overflow-free for |v| < 2^23.
V64 cross16(V64 a, V64 b) {
  return {detail::shift_round(a.y * b.z - a.z * b.y, 16), detail::shift_round(a.z * b.x - a.x * b.z, 16),
          detail::shift_round(a.x * b.y - a.y * b.x, 16)};
}

// Unit vector in Q16.16 along v (v in Q16.16 units, |v| < 2^23): each component within
// 2^-16 of exact (isqrt is exact; one rounding per division). False for v == 0.
bool unit16(V64 v, Q16_16 out[3]) {
  // Differences of two Q16.16 points reach 2^32 raw, whose square passes int64: halve all
  // three (the direction is unchanged up to 2^-30) until each is below 2^30.
  while (internal::abs64(v.x) >= (int64_t{1} << 30) || internal::abs64(v.y) >= (int64_t{1} << 30) ||
         internal::abs64(v.z) >= (int64_t{1} << 30))
    v = {v.x / 2, v.y / 2, v.z / 2};
  const uint64_t len2 = static_cast<uint64_t>(v.x * v.x + v.y * v.y + v.z * v.z);  // Q32
  if (len2 == 0) return false;
  const int64_t len = internal::isqrt64_round(len2);  // Q16
  if (len == 0) return false;
  const int64_t c[3] = {v.x, v.y, v.z};
  for (int i = 0; i < 3; ++i) out[i] = Q16_16::from_raw(static_cast<int32_t>(internal::div_round(c[i] * 65536, len)));
  return true;
}

int64_t abs_max(V64 v) {
  const int64_t a = internal::abs64(v.x), b = internal::abs64(v.y), c = internal::abs64(v.z);
  return a > b ? (a > c ? a : c) : (b > c ? b : c);
}

}  // namespace

Status look_at(Vec3q eye, Vec3q target, Vec3q up, Mat4* out) {
  const V64 f = sub(target, eye);
  if (f.x == 0 && f.y == 0 && f.z == 0) return Status::kDegenerateCamera;
  Q16_16 fu[3];
  if (!unit16(f, fu)) return Status::kDegenerateCamera;
  const V64 u0{up.x.raw(), up.y.raw(), up.z.raw()};
  if (u0.x == 0 && u0.y == 0 && u0.z == 0) return Status::kDegenerateCamera;
  Q16_16 uu[3];
  if (!unit16(u0, uu)) return Status::kDegenerateCamera;
  // s = f × up with unit inputs: |s| = sin(angle). Reject angles below ~2^-12 rad.
  const V64 fv{fu[0].raw(), fu[1].raw(), fu[2].raw()};
  const V64 uv{uu[0].raw(), uu[1].raw(), uu[2].raw()};
  const V64 s = cross16(fv, uv);
  if (abs_max(s) < (int64_t{1} << 4)) return Status::kDegenerateCamera;  // < 2^-12
  Q16_16 su[3];
  if (!unit16(s, su)) return Status::kDegenerateCamera;
  const V64 sv{su[0].raw(), su[1].raw(), su[2].raw()};
  const V64 u = cross16(sv, fv);  // unit within rounding, since s ⟂ f
  Q16_16 uun[3];
  if (!unit16(u, uun)) return Status::kDegenerateCamera;

  Mat4 m = Mat4::identity();
  for (int j = 0; j < 3; ++j) {
    m.m[0][j] = su[j];
    m.m[1][j] = uun[j];
    m.m[2][j] = -fu[j];
  }
  // Translation: −R·eye, exact in 64 bits then rounded.
  const int64_t e[3] = {eye.x.raw(), eye.y.raw(), eye.z.raw()};
  for (int i = 0; i < 3; ++i) {
    int64_t t = 0;
    for (int j = 0; j < 3; ++j) t += int64_t{m.m[i][j].raw()} * e[j];
    const int64_t v = -detail::shift_round(t, 16);
    if (v > INT32_MAX || v < INT32_MIN) return Status::kOutOfRange;
    m.m[i][3] = Q16_16::from_raw(static_cast<int32_t>(v));
  }
  *out = m;
  return Status::kOk;
}

Status perspective(Angle fov_x, int32_t width, int32_t height, Q16_16 near, Q16_16 far, Mat4* out) {
  if (fov_x.units == 0 || fov_x.units >= 32768) return Status::kBadProjection;  // (0°, 180°)
  if (width < 1 || height < 1 || width > kMaxBufferDim || height > kMaxBufferDim) return Status::kBadProjection;
  if (near.raw() <= 0 || far <= near) return Status::kBadProjection;
  // f = cot(fov_x/2) = cos/sin of the half angle, from Q2.30 values.
  const internal::SinCos sc = internal::sincos_binary(static_cast<uint16_t>(fov_x.units / 2));
  if (sc.sin_q30 <= 0) return Status::kBadProjection;
  const int64_t fx = internal::div_round(int64_t{sc.cos_q30} * 65536, sc.sin_q30);  // Q16.16
  const int64_t fy = internal::div_round(fx * width, height);                       // square pixels
  if (fx > INT32_MAX || fy > INT32_MAX || fx < 1 || fy < 1) return Status::kBadProjection;
  const int64_t n = near.raw(), f = far.raw();
  const int64_t a = internal::div_round(-(f + n) * 65536, f - n);  // Q16.16
  const int64_t b = internal::div_round(-2 * f * n, f - n);        // Q16.16 (n·f is Q32)
  if (a < INT32_MIN || b < INT32_MIN) return Status::kBadProjection;
  Mat4 m{};
  m.m[0][0] = Q16_16::from_raw(static_cast<int32_t>(fx));
  m.m[1][1] = Q16_16::from_raw(static_cast<int32_t>(fy));
  m.m[2][2] = Q16_16::from_raw(static_cast<int32_t>(a));
  m.m[2][3] = Q16_16::from_raw(static_cast<int32_t>(b));
  m.m[3][2] = Q16_16::from_raw(-65536);
  *out = m;
  return Status::kOk;
}

Status orthographic(Q16_16 half_w, Q16_16 half_h, Q16_16 near, Q16_16 far, Mat4* out) {
  if (half_w.raw() <= 0 || half_h.raw() <= 0 || far <= near) return Status::kBadProjection;
  const int64_t n = near.raw(), f = far.raw();
  // Every entry must fit Q16.16 (tiny extents or depth ranges give scales ≥ 32768).
  const int64_t e[4] = {internal::div_round(int64_t{65536} * 65536, half_w.raw()),
                        internal::div_round(int64_t{65536} * 65536, half_h.raw()),
                        internal::div_round(int64_t{-2} * 65536 * 65536, f - n),
                        internal::div_round(-(f + n) * 65536, f - n)};
  for (const int64_t v : e)
    if (v > INT32_MAX || v < INT32_MIN) return Status::kBadProjection;
  Mat4 m = Mat4::identity();
  m.m[0][0] = Q16_16::from_raw(static_cast<int32_t>(e[0]));
  m.m[1][1] = Q16_16::from_raw(static_cast<int32_t>(e[1]));
  m.m[2][2] = Q16_16::from_raw(static_cast<int32_t>(e[2]));
  m.m[2][3] = Q16_16::from_raw(static_cast<int32_t>(e[3]));
  if (m.m[0][0].raw() == 0 || m.m[1][1].raw() == 0) return Status::kBadProjection;
  *out = m;
  return Status::kOk;
}

}  // namespace fixshade
