// SPDX-License-Identifier: MIT
// fixshade/trig.hpp — sine and cosine of a binary angle (Angle, mat.hpp) in fixed point.
//
// Range: every Angle (65536 units per turn, so 16384 = 90°); results in [−1, 1]. One core
// computes both in Q2.30 (internal::sincos_binary: the angle reduced to its quadrant, the
// Taylor series of sin to x^13 in 64-bit integers); every other format is that value rounded
// half up (fixed.hpp's saturate). rotate() and perspective() use the same core, so a matrix
// entry built from sin<Q16_16>(a) equals rotate()'s.
//
// Error bounds, |result − exact| over all 65536 angles (tests/test_trig.cpp sweeps every one):
//   Q2_30    ≤ 2.04·2^-30 (1.9e-9): the series' truncations, not rounded to nearest.
//   Q16_16   ≤ ½·2^-16 + 2.04·2^-30: the correctly rounded value at all but 20 of the 131072
//            sin and cos results, which are its neighbour (the exact value lies within
//            2.04·2^-30 of a rounding boundary there).
//   Q2_14    ≤ ½·2^-14 + 2.04·2^-30: correctly rounded at all but 4 of the 131072.
//   any other Fixed format with F ≤ 30 fraction bits that holds ±1: ≤ ½·2^-F + 2.04·2^-30.
// Exact: 0 and ±1 at multiples of 90°; |result| ≤ 1 everywhere. In every format
// sin(a + 90°) = cos(a) and cos(−a) = cos(a) bit for bit (the quadrant reduction is exact); in
// Q2_30 also cos(a + 90°) = −sin(a) and sin(−a) = −sin(a) (elsewhere not where the Q2.30 value
// lies exactly halfway between two values of the format: rounding half up is not symmetric).
// Cost: two series of six multiply-and-divide steps in 64 bits — for setup code (matrices,
// meshes, cameras), not per pixel.
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include "fixshade/config.hpp"
#include "fixshade/fixed.hpp"
#include "fixshade/internal/imath.hpp"
#include "fixshade/mat.hpp"

namespace fixshade {

template <typename Q>
struct SinCosOf {
  Q sin;
  Q cos;
};

// sin and cos of a in format Q (default Q16_16), rounded from the Q2.30 core as stated above.
template <typename Q = Q16_16>
constexpr SinCosOf<Q> sincos(Angle a) {
  static_assert(Q::frac_bits <= 30, "sincos: at most 30 fraction bits (the core's precision)");
  static_assert(Q::int_bits >= 2 && std::is_signed_v<typename Q::rep>, "sincos: the format must hold −1 and 1");
  const internal::SinCos sc = internal::sincos_binary(a.units);
  return {saturate<Q>(Q2_30::from_raw(sc.sin_q30)), saturate<Q>(Q2_30::from_raw(sc.cos_q30))};
}

template <typename Q = Q16_16>
constexpr Q sin(Angle a) {
  return sincos<Q>(a).sin;
}

template <typename Q = Q16_16>
constexpr Q cos(Angle a) {
  return sincos<Q>(a).cos;
}

}  // namespace fixshade
