// SPDX-License-Identifier: MIT
// fixshade/vec.hpp — 3- and 4-component vectors over a fixed-point component type.
//
// Vec3<T> and Vec4<T> are aggregates (brace-initialisable, usable in const arrays in
// flash). Arithmetic on them is component-wise and inherits T's rules: + and − wrap,
// and every change of format is named (see fixed.hpp).
//   Vec3<Q16_16>  positions in model, world and eye space (units of the scene)
//   Vec3<Q2_14>   unit vectors (normals, light directions); |v| = 1 within 2^-13
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include "fixshade/config.hpp"
#include "fixshade/fixed.hpp"

namespace fixshade {

template <typename T>
struct Vec3 {
  T x, y, z;
  friend constexpr Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend constexpr Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend constexpr Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
  friend constexpr bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
  friend constexpr bool operator!=(Vec3 a, Vec3 b) { return !(a == b); }
};

template <typename T>
struct Vec4 {
  T x, y, z, w;
};

using Vec3q = Vec3<Q16_16>;  // position
using Vec3u = Vec3<Q2_14>;   // unit vector
using Vec4q = Vec4<Q16_16>;  // homogeneous position

// Vec3q from raw Q16.16 integers: the form generated mesh headers use.
constexpr Vec3q raw3(int32_t x, int32_t y, int32_t z) {
  return {Q16_16::from_raw(x), Q16_16::from_raw(y), Q16_16::from_raw(z)};
}
// Vec3u from raw Q2.14 integers.
constexpr Vec3u raw3u(int16_t x, int16_t y, int16_t z) {
  return {Q2_14::from_raw(x), Q2_14::from_raw(y), Q2_14::from_raw(z)};
}

// Dot product of two fixed vectors, exact in 64 bits, rounded half up to Out's
// fraction and saturated to Out's range.
// (Three products of two int32 reach 3·2^62, past int64: for a right shift each product is
// split at the shift and the parts summed apart; a left shift saturates on overflow.)
template <typename Out, typename A, typename B>
constexpr Out dot(Vec3<A> a, Vec3<B> b) {
  constexpr int sh = A::frac_bits + B::frac_bits - Out::frac_bits;
  const int64_t p[3] = {int64_t{a.x.raw()} * b.x.raw(), int64_t{a.y.raw()} * b.y.raw(), int64_t{a.z.raw()} * b.z.raw()};
  if constexpr (sh > 0) {
    int64_t hi = 0, lo = 0;
    for (const int64_t v : p) {
      hi += v >> sh;
      lo += v & ((int64_t{1} << sh) - 1);
    }
    return Out::from_raw(Out::clamp_rep(hi + detail::shift_round(lo, sh)));
  } else {
    int64_t s = 0;
    for (const int64_t v : p)
      if (__builtin_add_overflow(s, v, &s)) return v > 0 ? Out::max() : Out::min();
    return Out::from_raw(Out::clamp_rep(detail::shift_round(s, sh)));
  }
}

// Cross product, exact in 64 bits, rounded half up and saturated to Out's format.
template <typename Out, typename A, typename B>
constexpr Vec3<Out> cross(Vec3<A> a, Vec3<B> b) {
  constexpr int s = A::frac_bits + B::frac_bits - Out::frac_bits;
  auto c = [](int64_t v) { return Out::from_raw(Out::clamp_rep(detail::shift_round(v, s))); };
  return {c(int64_t{a.y.raw()} * b.z.raw() - int64_t{a.z.raw()} * b.y.raw()),
          c(int64_t{a.z.raw()} * b.x.raw() - int64_t{a.x.raw()} * b.z.raw()),
          c(int64_t{a.x.raw()} * b.y.raw() - int64_t{a.y.raw()} * b.x.raw())};
}

}  // namespace fixshade
