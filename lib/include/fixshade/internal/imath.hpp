// SPDX-License-Identifier: MIT
// fixshade/internal/imath.hpp — integer helpers for setup code (not for per-pixel use).
#pragma once

#include <cstdint>

#include "fixshade/internal/math.hpp"

namespace fixshade::internal {

// Armv6-M (kCompactCode) calls one out-of-line copy of each helper below that carries an
// `_outline` twin, for the whole library (defined in imath.cpp), instead of a copy per object;
// constant evaluation and other cores use the body directly. Same results either way.
uint32_t isqrt64_outline(uint64_t v);
int64_t div_round_outline(int64_t n, int64_t d);
struct SinCos;
SinCos sincos_binary_outline(uint16_t angle);
uint32_t recip62_outline(uint32_t u);

// floor(sqrt(v)) for v < 2^64, exact. Bit-by-bit, 32 iterations: setup only.
constexpr uint32_t isqrt64_of(uint64_t v) {
  uint64_t res = 0;
  uint64_t bit = uint64_t{1} << 62;
  while (bit > v) bit >>= 2;
  while (bit != 0) {
    if (v >= res + bit) {
      v -= res + bit;
      res = (res >> 1) + bit;
    } else {
      res >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<uint32_t>(res);
}
constexpr uint32_t isqrt64(uint64_t v) {
  if constexpr (kCompactCode) {
    if (!__builtin_is_constant_evaluated()) return isqrt64_outline(v);
  }
  return isqrt64_of(v);
}

// round(sqrt(v)): isqrt64 then one correction (v < 2^62).
constexpr uint32_t isqrt64_round(uint64_t v) {
  const uint32_t r = isqrt64(v);
  // r+½ squared = r² + r + ¼: round up when v > r² + r.
  return (v > uint64_t{r} * r + r) ? r + 1 : r;
}

// Division rounding to nearest, ties away from zero; d != 0: sign · floor((|n| + floor(|d|/2)) / |d|).
constexpr int64_t div_round_of(int64_t n, int64_t d) {
  const bool neg = (n < 0) != (d < 0);
  const uint64_t an = static_cast<uint64_t>(n < 0 ? -n : n);
  const uint64_t ad = static_cast<uint64_t>(d < 0 ? -d : d);
  const uint64_t q = (an + ad / 2) / ad;
  return neg ? -static_cast<int64_t>(q) : static_cast<int64_t>(q);
}
constexpr int64_t div_round(int64_t n, int64_t d) {
  if constexpr (kCompactCode) {
    if (!__builtin_is_constant_evaluated()) return div_round_outline(n, d);
  }
  return div_round_of(n, d);
}

// ---- 64-bit products without a 64-bit multiplier -------------------------------------------

// True on cores without a 32×32 → 64-bit multiply (Armv6-M, Armv8-M Baseline): code that can
// split a product into 32-bit ones takes that path there (it costs more where UMULL exists).
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
inline constexpr bool kNoLongMultiply = true;
#else
inline constexpr bool kNoLongMultiply = false;
#endif

// a·b, 32×32 → 64 bits unsigned, exact. On ARMv6-M (no UMULL) from four 16×16 products
// inline instead of a __aeabi_lmul call, which multiplies 64×64 (umul32x32_split, also
// compiled and tested on hosts). Measured on the benchmark frame: the split form saves 3% of
// the M0+ frame in the divisions below; for signed products (transform_point) the libgcc
// call stays cheaper than a split with sign fixes, so it is only used here.
constexpr uint64_t umul32x32_split(uint32_t a, uint32_t b) {
  const uint32_t al = a & 0xFFFFu, ah = a >> 16, bl = b & 0xFFFFu, bh = b >> 16;
  const uint32_t ll = al * bl, lh = al * bh, hl = ah * bl, hh = ah * bh;  // each < 2^32
  const uint32_t mid = (ll >> 16) + (lh & 0xFFFFu) + (hl & 0xFFFFu);      // < 3·2^16
  const uint32_t lo = (mid << 16) | (ll & 0xFFFFu);
  const uint32_t hi = hh + (lh >> 16) + (hl >> 16) + (mid >> 16);  // < 2^32: a·b < 2^64
  return (uint64_t{hi} << 32) | lo;
}
constexpr uint64_t umul32x32(uint32_t a, uint32_t b) {
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
  return umul32x32_split(a, b);
#else
  return uint64_t{a} * b;
#endif
}

// a·b exactly, int32 × int32 → int64, from four 16×16 products (the ARMv6-M form of mul64: no
// __aeabi_lmul call, which multiplies 64 × 64). Compiled everywhere, so tests compare it.
constexpr int64_t mul64_split(int32_t a, int32_t b) {
  const uint32_t al = static_cast<uint32_t>(a) & 0xFFFFu, bl = static_cast<uint32_t>(b) & 0xFFFFu;
  const int32_t ah = a >> 16, bh = b >> 16;
  const uint32_t ll = al * bl;
  const int32_t lh = static_cast<int32_t>(al) * bh, hl = ah * static_cast<int32_t>(bl);  // |.| < 2^31
  uint32_t lo = ll;
  uint32_t t = static_cast<uint32_t>(lh) << 16;
  lo += t;
  uint32_t c = lo < t;
  t = static_cast<uint32_t>(hl) << 16;
  lo += t;
  c += lo < t;
  const uint32_t hi =
      static_cast<uint32_t>(ah * bh) + static_cast<uint32_t>(lh >> 16) + static_cast<uint32_t>(hl >> 16) + c;
  return static_cast<int64_t>((uint64_t{hi} << 32) | lo);
}
// a·b exactly, int32 × int32 → int64: the native product where the core has a long multiply.
constexpr int64_t mul64(int32_t a, int32_t b) {
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
  return mul64_split(a, b);
#else
  return int64_t{a} * b;
#endif
}

// mul64 for set-up code (per triangle or per vertex): on ARMv6-M one out-of-line copy of the
// split product for the whole library (imath.cpp), which is smaller than a split at each call
// site or a copy per object (a call across objects costs the triangle set-up slightly more: the
// caller must assume every argument register clobbered). Loops over pixels call mul64 itself.
int64_t mul64_setup_outline(int32_t a, int32_t b);
inline int64_t mul64_setup(int32_t a, int32_t b) {
  if constexpr (kCompactCode) return mul64_setup_outline(a, b);
  return mul64(a, b);
}
// mul64_setup with one out-of-line copy per object on ARMv6-M, for callers where the call's
// clobbers cost more than the copy (raster.cpp's triangle loop and Phong renormalisation: within
// one object the compiler knows which registers the copy uses).
FIXSHADE_V6M_OUTLINE inline int64_t mul64_local(int32_t a, int32_t b) {
  return mul64(a, b);
}

// round(Σ_{j<3} m[j]·p[j] / 2^16) + t, modulo 2^32: bits 16..47 of the exact sum + 2^15, plus t.
// Exact (no rounding beyond the one stated) whenever the true value fits int32; callers prove
// that bound first (vertex.hpp). This form splits each product in 16-bit halves and forms only
// the bits that reach the result: high×value (the high×high product shifted by 16 plus high×low,
// both modulo 2^32), low×high, and the carry out of the low×low parts (whose low halves are
// summed exactly) — 9 32-bit multiplies, no 64-bit arithmetic: the ARMv6-M form of dot3_q16_wrap.
constexpr int32_t dot3_q16_wrap_split(const int32_t m[3], int32_t x, int32_t y, int32_t z, int32_t t) {
  const int32_t p[3] = {x, y, z};
  uint32_t acc = static_cast<uint32_t>(t), low = 0x8000u;
  for (int j = 0; j < 3; ++j) {
    const uint32_t ml = static_cast<uint32_t>(m[j]) & 0xFFFFu, pl = static_cast<uint32_t>(p[j]) & 0xFFFFu;
    const int32_t mh = m[j] >> 16, ph = p[j] >> 16;
    const uint32_t ll = ml * pl;
    acc += static_cast<uint32_t>(mh) * static_cast<uint32_t>(p[j]) +
           static_cast<uint32_t>(static_cast<int32_t>(ml) * ph) + (ll >> 16);
    low += ll & 0xFFFFu;
  }
  return static_cast<int32_t>(acc + (low >> 16));
}
constexpr int32_t dot3_q16_wrap(const int32_t m[3], int32_t x, int32_t y, int32_t z, int32_t t) {
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
  return dot3_q16_wrap_split(m, x, y, z, t);
#else
  // Summed modulo 2^64 (three products reach 3·2^62): bits 16..47 are those of the true sum.
  const uint64_t s = static_cast<uint64_t>(int64_t{m[0]} * x) + static_cast<uint64_t>(int64_t{m[1]} * y) +
                     static_cast<uint64_t>(int64_t{m[2]} * z) + 0x8000u;
  return static_cast<int32_t>(static_cast<uint32_t>(s >> 16) + static_cast<uint32_t>(t));
#endif
}

// 2^62 / u for u in [2^31, 2^32): the table guess recip_core (relative error ≤ 1.5e-6) and one
// Newton step y += y·(2^62 − u·y)/2^62 in 64 bits. Within 2 units of the exact quotient, and
// below 2^31 (u = 2^31 gives 2^31 − 1). Cost: one table read, six 32-bit multiplies and two
// 32×32 → 64-bit products.
inline uint32_t recip62_of(uint32_t u) {
  uint32_t y = math_detail::recip_core(u);                                        // (2^30, 2^31]
  const int64_t e = static_cast<int64_t>((uint64_t{1} << 62) - umul32x32(u, y));  // |e| < 2^43
  y = static_cast<uint32_t>(static_cast<int64_t>(y) +
                            (mul64(static_cast<int32_t>(y >> 1), static_cast<int32_t>(e >> 12)) >> 49));
  return y > 0x7FFFFFFFu ? 0x7FFFFFFFu : y;
}
// Armv6-M: one out-of-line copy for the whole library (imath.cpp).
inline uint32_t recip62(uint32_t u) {
  if constexpr (kCompactCode) return recip62_outline(u);
  return recip62_of(u);
}

// a·b − c·d for int32 inputs, exact (each product ≤ 2^62, the difference < 2^63). When all
// four lie in [−2^15, 2^15) the products are within (−2^30, 2^30] and the difference within
// (−2^31, 2^31), so 32-bit multiplies give the same value (cross2_small; the triangle areas
// of snapped screen vertices, whose edges are below 2^15 subpixels on frames up to 2048 px).
// cross2 takes that path on ARMv6-M, where an int64 product is a __aeabi_lmul call (cores
// with SMULL gain nothing from it: measured +1% on the M4F frame).
constexpr int64_t cross2_small(int32_t a, int32_t b, int32_t c, int32_t d) {
  auto small = [](int32_t v) { return static_cast<uint32_t>(v) + (1u << 15) < (1u << 16); };
  if (small(a) && small(b) && small(c) && small(d)) return a * b - c * d;
  return int64_t{a} * b - int64_t{c} * d;
}
constexpr int64_t cross2(int32_t a, int32_t b, int32_t c, int32_t d) {
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
  return cross2_small(a, b, c, d);
#else
  return int64_t{a} * b - int64_t{c} * d;
#endif
}

// Floor division (rounds towards −∞); d > 0.
constexpr int64_t div_floor(int64_t n, int64_t d) {
  const int64_t q = n / d;
  return (q * d > n) ? q - 1 : q;
}

constexpr int64_t abs64(int64_t v) {
  return v < 0 ? -v : v;
}

// sin and cos of a binary angle (65536 = one turn) in Q2.30. Reduced to the first quadrant,
// then the Taylor series to x^13 in Q2.30 (its truncation error at π/2 is
// (π/2)^15/15! < 7e-10); with the truncating shifts the error is ≤ 2.04·2^-30 (1.9e-9) over
// all 65536 inputs. The public form, with the bounds in other formats: trig.hpp (swept by
// tests/test_trig.cpp).
struct SinCos {
  int32_t sin_q30;
  int32_t cos_q30;
};
namespace detail_sincos {
// sin(x) for x = k·(π/2)/16384, k in [0, 16384], Q2.30.
constexpr int64_t sin_quadrant(int64_t k) {
  // x in Q2.60? keep Q30: x = k·π/32768 ; π in Q30 = 3373259426.
  const int64_t pi_q30 = 3373259426;     // round(π·2^30)
  const int64_t x = (k * pi_q30) >> 15;  // Q30, ≤ π/2·2^30 < 2^31
  const int64_t x2 = (x * x) >> 30;      // Q30
  // Horner: x(1 − x²/6(1 − x²/20(1 − x²/42(1 − x²/72(1 − x²/110(1 − x²/156))))))
  // The divisors 156, 110, 72, 42, 20, 6 are 2n·(2n + 1) for n = 6 … 1 (no table in flash).
  int64_t t = (int64_t{1} << 30);
  for (int32_t n = 6; n >= 1; --n) t = (int64_t{1} << 30) - ((x2 * t) >> 30) / (2 * n * (2 * n + 1));
  return (x * t) >> 30;
}
}  // namespace detail_sincos

constexpr SinCos sincos_binary_of(uint16_t angle) {
  const int32_t quadrant = angle >> 14;
  const int64_t k = angle & 0x3FFF;  // [0, 16384)
  const int64_t s = detail_sincos::sin_quadrant(k);
  const int64_t c = detail_sincos::sin_quadrant(16384 - k);
  switch (quadrant) {
    case 0:
      return {static_cast<int32_t>(s), static_cast<int32_t>(c)};
    case 1:
      return {static_cast<int32_t>(c), static_cast<int32_t>(-s)};
    case 2:
      return {static_cast<int32_t>(-s), static_cast<int32_t>(-c)};
    default:
      return {static_cast<int32_t>(-c), static_cast<int32_t>(s)};
  }
}
constexpr SinCos sincos_binary(uint16_t angle) {
  if constexpr (kCompactCode) {
    if (!__builtin_is_constant_evaluated()) return sincos_binary_outline(angle);
  }
  return sincos_binary_of(angle);
}

}  // namespace fixshade::internal
