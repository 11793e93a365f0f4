// SPDX-License-Identifier: MIT
// fixshade/mat.hpp — 4×4 matrices in Q16.16 and the model transforms.
//
// Convention: column vectors, p' = M·p; m[row][col]; right-handed; angles are binary
// angles (Angle, 65536 per turn) so no float is ever needed. Entries are Q16_16
// (range ±32768, step 2^-16); products are exact in 64 bits and rounded half up once per
// entry, so composing k matrices adds at most k·2^-17 per entry.
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include "fixshade/config.hpp"
#include "fixshade/fixed.hpp"
#include "fixshade/internal/imath.hpp"
#include "fixshade/vec.hpp"

namespace fixshade {

namespace detail {
// Exact Σ of int32×int32 products (each |p| ≤ 2^62), rounded half up by 2^16. Up to four
// products can reach 2^64, past int64, so each is split at bit 16 and the parts summed
// separately: Σp = hi·2^16 + lo with |hi| < 2^49, 0 ≤ lo < 2^18 — no overflow, same result.
struct SumQ16 {
  int64_t hi = 0;
  int64_t lo = 0;
  constexpr void add(int64_t p) {
    hi += p >> 16;  // arithmetic shift (floor), as shift_round assumes
    lo += p & 0xFFFF;
  }
  constexpr int64_t rounded() const { return hi + ((lo + 0x8000) >> 16); }
};
}  // namespace detail

namespace detail {
// round(|num|·65536 / (|den|·360)) mod 2^16, half away from zero, for any int64 num and
// den ≠ 0: the numerator (< 2^80) and the denominator (< 2^73) in 128 bits as (hi, lo)
// pairs, divided by shift and subtract, keeping the low 16 quotient bits. Exact.
struct U128 {
  uint64_t hi = 0, lo = 0;
};
constexpr U128 add128(U128 a, U128 b) {
  const uint64_t lo = a.lo + b.lo;
  return {a.hi + b.hi + (lo < a.lo ? 1u : 0u), lo};
}
constexpr U128 mul128(uint64_t a, uint32_t b) {  // a·b exactly
  const uint64_t p0 = (a & 0xFFFFFFFFu) * b, p1 = (a >> 32) * b;
  return add128({p1 >> 32, p1 << 32}, {0, p0});
}
constexpr bool less128(U128 a, U128 b) {
  return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
}
constexpr uint16_t degrees_units_wide(int64_t num, int64_t den) {
  const uint64_t n = num < 0 ? 0 - static_cast<uint64_t>(num) : static_cast<uint64_t>(num);
  const uint64_t d = den < 0 ? 0 - static_cast<uint64_t>(den) : static_cast<uint64_t>(den);
  const U128 y = mul128(d, 360);                              // the divisor, < 2^73
  const U128 x = add128({n >> 48, n << 16}, mul128(d, 180));  // |num|·65536 + |den|·360/2
  U128 r{};
  uint32_t q = 0;
  for (int bit = 127; bit >= 0; --bit) {
    // r = 2r + bit of x; r < y < 2^73 before, so no overflow.
    r = {(r.hi << 1) | (r.lo >> 63), r.lo << 1};
    r.lo |= ((bit >= 64 ? x.hi >> (bit - 64) : x.lo >> bit) & 1u);
    q <<= 1;
    if (!less128(r, y)) {
      const uint64_t lo = r.lo - y.lo;
      r = {r.hi - y.hi - (r.lo < y.lo ? 1u : 0u), lo};
      q |= 1u;
    }
  }
  const uint32_t u = q & 0xFFFFu;
  return static_cast<uint16_t>(((num < 0) != (den < 0) ? 0x10000u - u : u) & 0xFFFFu);
}
}  // namespace detail

// A binary angle: 65536 units per turn (so 16384 = 90°). Wraps naturally.
struct Angle {
  uint16_t units;
  // Nearest binary angle to num/den degrees: round(num·65536 / (den·360)), ties away from
  // zero, taken mod 65536 — exact for every int64 num and den (any number of turns wraps;
  // nothing overflows). Precondition: den ≠ 0; a zero denominator reaches the assert hook
  // (a compile error in a constant expression) and, with asserts off, gives Angle{0}.
  static constexpr Angle degrees(int64_t num, int64_t den = 1) {
    FIXSHADE_ASSERT(den != 0);
    if (den == 0) return {0};
    // num·65536 and den·360 fit int64: one division (the common, cheap case).
    constexpr int64_t kNum = int64_t{1} << 47, kDen = int64_t{1} << 54;
    if (num > -kNum && num < kNum && den > -kDen && den < kDen) {
      const int64_t u = internal::div_round(num * 65536, den * 360);
      return {static_cast<uint16_t>(static_cast<uint64_t>(u) & 0xFFFF)};
    }
    return {detail::degrees_units_wide(num, den)};
  }
};

struct Mat4 {
  Q16_16 m[4][4];

  static constexpr Mat4 identity() {
    Mat4 r{};
    for (int i = 0; i < 4; ++i) r.m[i][i] = Q16_16::one();
    return r;
  }
};

namespace detail {
// a × b of integer vectors, each component exact: a product of int32 values lies in
// [−2^62 + 2^31, 2^62], so their difference within ±(2^63 − 2^31). One copy (mat.cpp) for the
// set-up code that forms cross products: look-at, shadow fitting, area lights, face normals.
void cross_exact(const int32_t a[3], const int32_t b[3], int64_t out[3]);
}  // namespace detail

// a·b: exact 64-bit dot products, each entry rounded half up and saturated. (mat.cpp)
Mat4 operator*(const Mat4& a, const Mat4& b);

// M·(p, 1). Each component exact in 64 bits, rounded half up, saturated to ±32768.
Vec4q transform_point(const Mat4& a, Vec3q p);  // mat.cpp

// Upper-left 3×3 of M times v (a direction; no translation). Same rounding.
constexpr Vec3q transform_dir(const Mat4& a, Vec3q v) {
  Q16_16 out[3];
  for (int i = 0; i < 3; ++i) {
    detail::SumQ16 s;
    s.add(int64_t{a.m[i][0].raw()} * v.x.raw());
    s.add(int64_t{a.m[i][1].raw()} * v.y.raw());
    s.add(int64_t{a.m[i][2].raw()} * v.z.raw());
    out[i] = Q16_16::from_raw(Q16_16::clamp_rep(s.rounded()));
  }
  return {out[0], out[1], out[2]};
}

constexpr Mat4 translate(Vec3q t) {
  Mat4 r = Mat4::identity();
  r.m[0][3] = t.x;
  r.m[1][3] = t.y;
  r.m[2][3] = t.z;
  return r;
}

constexpr Mat4 scale(Q16_16 sx, Q16_16 sy, Q16_16 sz) {
  Mat4 r = Mat4::identity();
  r.m[0][0] = sx;
  r.m[1][1] = sy;
  r.m[2][2] = sz;
  return r;
}

enum class Axis : uint8_t { kX, kY, kZ };

// Right-handed rotation by a about the axis (counter-clockwise looking down the axis).
// cos and sin are rounded from Q2.30 to Q16.16: trig.hpp's cos<Q16_16> and sin<Q16_16>
// (error ≤ 2^-17 + 1.9e-9).
constexpr Mat4 rotate(Axis axis, Angle a) {
  const internal::SinCos sc = internal::sincos_binary(a.units);
  const Q16_16 c = Q16_16::from_raw(static_cast<int32_t>(detail::shift_round(sc.cos_q30, 14)));
  const Q16_16 s = Q16_16::from_raw(static_cast<int32_t>(detail::shift_round(sc.sin_q30, 14)));
  Mat4 r = Mat4::identity();
  const int i = axis == Axis::kX ? 1 : axis == Axis::kY ? 2 : 0;
  const int j = axis == Axis::kX ? 2 : axis == Axis::kY ? 0 : 1;
  r.m[i][i] = c;
  r.m[i][j] = -s;
  r.m[j][i] = s;
  r.m[j][j] = c;
  return r;
}

// Normal matrix for M: the cofactor matrix of M's upper 3×3, which equals det·M^-T and so
// transforms normals correctly up to a positive or negative scale. Normals are renormalised
// after transformation, so the scale does not matter, only its sign: for det < 0 (a
// mirroring transform) the cofactors are negated. The result is scaled by a power of two
// so its largest entry lies in [0.5, 1) (keeps 16 significant bits). A singular M (det = 0)
// yields the zero matrix; the caller then falls back to face normals.
struct NormalMatrix {
  Q16_16 m[3][3];
};
NormalMatrix normal_matrix(const Mat4& a);

}  // namespace fixshade
