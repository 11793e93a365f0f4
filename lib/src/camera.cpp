// SPDX-License-Identifier: MIT
#include "fixshade/camera.hpp"

#include "fixshade/internal/imath.hpp"
#include "fixshade/internal/math.hpp"

namespace fixshade {
namespace {

using internal::mul64_setup;  // a·b exactly, int32 × int32 → int64

// |v[0]| | |v[1]| | |v[2]| (bitwise or): it has the highest set bit of the largest magnitude,
// so it compares with any power of two as max |v[i]| does, and is 0 only for v == 0.
FIXSHADE_V6M_OUTLINE uint64_t magnitude_bits(const int64_t v[3]) {
  uint64_t m = 0;
  for (int i = 0; i < 3; ++i) m |= static_cast<uint64_t>(internal::abs64(v[i]));
  return m;
}

// Unit vector in Q16.16 along v (raw Q16.16 components of magnitude < 2^63; look_at passes
// differences of points, < 2^32): each component within 2^-16 of exact (isqrt is exact; one
// rounding per division). False for v == 0. Odd: unit16(−v) is −unit16(v) exactly (the
// halving and div_round are symmetric in sign).
bool unit16(const int64_t v[3], int32_t out[3]) {
  // Differences of two Q16.16 points reach 2^32 raw, whose square passes int64: halve all
  // three, rounding towards zero (the direction is unchanged up to 2^-30), until each is
  // below 2^30; k such halvings are one division by 2^k.
  const uint64_t m = magnitude_bits(v);
  if (m == 0) return false;
  int k = 0;
  if constexpr (kCompactCode) {
    // Armv6-M: the same k (the fewest halvings leaving m below 2^30) from m's bit length.
    k = (m >> 30) == 0 ? 0 : 64 - math_detail::clz64(m) - 30;
  } else {
    while ((m >> k) >= (uint64_t{1} << 30)) ++k;
  }
  int32_t c[3];
  uint64_t len2 = 0;  // Q32, < 3·2^60
  for (int i = 0; i < 3; ++i) {
    c[i] = static_cast<int32_t>(v[i] / (int64_t{1} << k));
    len2 += static_cast<uint64_t>(mul64_setup(c[i], c[i]));
  }
  const int64_t len = internal::isqrt64_round(len2);  // Q16, ≥ 1 since v ≠ 0
  for (int i = 0; i < 3; ++i) out[i] = static_cast<int32_t>(internal::div_round(int64_t{c[i]} * 65536, len));
  return true;
}

// Unit vector along a × b for unit Q16.16 vectors a, b: the cross product rounded to Q16.16
// (exact products, one rounding half up per component), then unit16. False when every
// component of the rounded product is below 2^-12 (a, b parallel within ~2^-12 rad).
bool cross_unit(const int32_t a[3], const int32_t b[3], int32_t out[3]) {
  int64_t s[3];
  detail::cross_exact(a, b, s);  // the library's one cross product (per frame)
  for (int64_t& c : s) c = detail::shift_round(c, 16);
  if (magnitude_bits(s) < (uint64_t{1} << 4)) return false;  // < 2^-12
  return unit16(s, out);
}

// Armv6-M: the projection matrix from its four entries, shared by perspective and orthographic
// (the parts with the least flash; per frame). e[0], e[1] are the x and y scales, ≥ 0 by the
// callers' checks, so "fits int32 and is not 0" is e ∈ [1, INT32_MAX]; e[2], e[3] the depth row
// (perspective: both ≤ 0). A perspective matrix has −1 at [3][2], an orthographic one 1 at [3][3].
[[maybe_unused]] FIXSHADE_V6M_OUTLINE Status make_projection(const int64_t e[4], bool persp, Mat4* out) {
  for (int i = 0; i < 4; ++i) {
    const int64_t lo = i < 2 ? 1 : INT32_MIN;  // e ∈ [lo, INT32_MAX] as one unsigned compare
    if (static_cast<uint64_t>(e[i] - lo) > static_cast<uint64_t>(INT32_MAX - lo)) return Status::kBadProjection;
  }
  *out = Mat4{};
  Mat4& m = *out;
  m.m[0][0] = Q16_16::from_raw(static_cast<int32_t>(e[0]));
  m.m[1][1] = Q16_16::from_raw(static_cast<int32_t>(e[1]));
  m.m[2][2] = Q16_16::from_raw(static_cast<int32_t>(e[2]));
  m.m[2][3] = Q16_16::from_raw(static_cast<int32_t>(e[3]));
  m.m[3][persp ? 2 : 3] = Q16_16::from_raw(persp ? -65536 : 65536);
  return Status::kOk;
}

}  // namespace

FIXSHADE_V6M_COLD Status look_at(Vec3q eye, Vec3q target, Vec3q up, Mat4* out) {
  const int32_t e[3] = {eye.x.raw(), eye.y.raw(), eye.z.raw()};
  // eye − target (raw, |.| < 2^32) and up.
  const int64_t back[3] = {int64_t{e[0]} - target.x.raw(), int64_t{e[1]} - target.y.raw(),
                           int64_t{e[2]} - target.z.raw()};
  const int64_t up64[3] = {up.x.raw(), up.y.raw(), up.z.raw()};
  // Rows of the rotation: s = f × up, u = s × f, −f, with f the unit forward vector. Since
  // unit16 is odd and a × (−b) = −(a × b) exactly in integers, −f = unit16(eye − target),
  // s = up × (−f) and u = (−f) × s give exactly the values of the forms with f. The second
  // cross_unit cannot fail: the rounded s is at least 2^-12 and within 2^-17 per component
  // of the exact f × up, which is ⟂ f; so s ⟂ f within 0.06 rad and |u| > 0.99.
  int32_t r[3][3], up_unit[3];
  if (!unit16(back, r[2]) || !unit16(up64, up_unit) || !cross_unit(up_unit, r[2], r[0]) ||
      !cross_unit(r[2], r[0], r[1]))
    return Status::kDegenerateCamera;
  Mat4 m{};
  m.m[3][3] = Q16_16::one();
  // Translation: −R·eye, exact in 64 bits then rounded.
  for (int i = 0; i < 3; ++i) {
    int64_t dot = 0;
    for (int j = 0; j < 3; ++j) {
      m.m[i][j] = Q16_16::from_raw(r[i][j]);
      dot += mul64_setup(r[i][j], e[j]);
    }
    const int64_t v = -detail::shift_round(dot, 16);
    if (v > INT32_MAX || v < INT32_MIN) return Status::kOutOfRange;
    m.m[i][3] = Q16_16::from_raw(static_cast<int32_t>(v));
  }
  *out = m;
  return Status::kOk;
}

FIXSHADE_V6M_COLD Status perspective(Angle fov_x, int32_t width, int32_t height, Q16_16 near, Q16_16 far, Mat4* out) {
  if (fov_x.units == 0 || fov_x.units >= 32768) return Status::kBadProjection;  // (0°, 180°)
  if (width < 1 || height < 1 || width > kMaxBufferDim || height > kMaxBufferDim) return Status::kBadProjection;
  if (near.raw() <= 0 || far <= near) return Status::kBadProjection;
  // f = cot(fov_x/2) = cos/sin of the half angle, from Q2.30 values.
  const internal::SinCos sc = internal::sincos_binary(static_cast<uint16_t>(fov_x.units / 2));
  if (sc.sin_q30 <= 0) return Status::kBadProjection;
  const int64_t fx = internal::div_round(int64_t{sc.cos_q30} * 65536, sc.sin_q30);  // Q16.16
  const int64_t fy = internal::div_round(fx * width, height);                       // square pixels
  const int64_t n = near.raw(), f = far.raw();
  if constexpr (kCompactCode) {
    const int64_t e[4] = {fx, fy, internal::div_round(-(f + n) * 65536, f - n), internal::div_round(-2 * f * n, f - n)};
    return make_projection(e, true, out);
  }
  if (fx > INT32_MAX || fy > INT32_MAX || fx < 1 || fy < 1) return Status::kBadProjection;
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

FIXSHADE_V6M_COLD Status orthographic(Q16_16 half_w, Q16_16 half_h, Q16_16 near, Q16_16 far, Mat4* out) {
  if (half_w.raw() <= 0 || half_h.raw() <= 0 || far <= near) return Status::kBadProjection;
  const int64_t n = near.raw(), f = far.raw();
  // Every entry must fit Q16.16 (tiny extents or depth ranges give scales ≥ 32768).
  const int64_t e[4] = {internal::div_round(int64_t{65536} * 65536, half_w.raw()),
                        internal::div_round(int64_t{65536} * 65536, half_h.raw()),
                        internal::div_round(int64_t{-2} * 65536 * 65536, f - n),
                        internal::div_round(-(f + n) * 65536, f - n)};
  if constexpr (kCompactCode) return make_projection(e, false, out);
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
