// SPDX-License-Identifier: MIT
// fixshade/internal/imath.hpp — integer helpers for setup code (not for per-pixel use).
#pragma once

#include <cstdint>

namespace fixshade::internal {

// floor(sqrt(v)) for v < 2^64, exact. Bit-by-bit, 32 iterations: setup only.
constexpr uint32_t isqrt64(uint64_t v) {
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

// round(sqrt(v)): isqrt64 then one correction (v < 2^62).
constexpr uint32_t isqrt64_round(uint64_t v) {
  const uint32_t r = isqrt64(v);
  // r+½ squared = r² + r + ¼: round up when v > r² + r.
  return (v > uint64_t{r} * r + r) ? r + 1 : r;
}

// Division rounding to nearest, ties away from zero; d != 0: sign · floor((|n| + floor(|d|/2)) / |d|).
constexpr int64_t div_round(int64_t n, int64_t d) {
  const bool neg = (n < 0) != (d < 0);
  const uint64_t an = static_cast<uint64_t>(n < 0 ? -n : n);
  const uint64_t ad = static_cast<uint64_t>(d < 0 ? -d : d);
  const uint64_t q = (an + ad / 2) / ad;
  return neg ? -static_cast<int64_t>(q) : static_cast<int64_t>(q);
}

// ---- exact division by a reciprocal ---------------------------------------------------
// On ARMv6-M every 64-bit `/` is a __aeabi_uldivmod call costing hundreds of instructions.
// A divisor used several times (w for the three coordinates of a vertex, area2 for every
// attribute gradient of a triangle) is inverted once (Divisor), and each division is then a
// multiply by the reciprocal plus an exact remainder correction: the results are bit for bit
// those of div_round / plain division, for every input (tests/test_imath.cpp).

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

// The reciprocal of a 32-bit divisor d ≥ 1 in Möller & Granlund's form ("Improved division
// by invariant integers", IEEE TC 2011): dn = d·2^s with the top bit set, and
// v = floor((2^64 − 1)/dn) − 2^32 ∈ [0, 2^32), exact.
struct Recip32 {
  uint32_t d;
  uint32_t dn;
  uint32_t v;
  int s;
};
// v for a normalised dn (top bit set), without a 64-bit division: V = 2^32 + v from a 32-bit
// division (x0 = floor((2^32 − 1)/(⌊dn/2^16⌋ + 1)), so V0 = x0·2^16 ≤ 2^64/dn with relative
// error < 1.5·2^-15), one Newton step V1 = V0 + V0·(2^64 − V0·dn)/2^64 (error squared: V1
// is at most ~20 below), then the exact remainder E = 2^64 − 1 − V·dn: one more step
// V += ⌊E·V/2^64⌋ and ±1 corrections until 0 ≤ E < dn, which is the definition of V. The
// corrections loop on the remainder, so the result is exact whatever the estimate; checked
// for all 2^31 normalised dn, where at most one correction was ever needed.
constexpr uint32_t recip_v(uint32_t dn) {
  const uint32_t x0 = 0xFFFFFFFFu / ((dn >> 16) + 1);  // [2^16 − 1, 2^17)
  const uint64_t e0 = 0 - (umul32x32(x0, dn) << 16);   // 2^64 − V0·dn < 2^50
  uint64_t big_v = (uint64_t{x0} << 16) + (umul32x32(x0, static_cast<uint32_t>(e0 >> 18)) >> 30);
  // V·dn for V < 2^33, mod 2^64.
  uint64_t e =
      ~uint64_t{0} - (umul32x32(static_cast<uint32_t>(big_v), dn) + ((big_v >> 32) != 0 ? uint64_t{dn} << 32 : 0));
  if ((e >> 37) == 0) {  // always (V1 below by < 32): ⌊E·V/2^64⌋ from E/2^5 and V/2
    const uint32_t k =
        static_cast<uint32_t>(umul32x32(static_cast<uint32_t>(e >> 5), static_cast<uint32_t>(big_v >> 1)) >> 58);
    big_v += k;
    e -= umul32x32(k, dn);
  }
  while (static_cast<int64_t>(e) < 0) {
    --big_v;
    e += dn;
  }
  while (e >= dn) {
    ++big_v;
    e -= dn;
  }
  return static_cast<uint32_t>(big_v - (uint64_t{1} << 32));
}
constexpr Recip32 make_recip32(uint32_t d) {
  const int s = __builtin_clz(d);  // d ≥ 1
  const uint32_t dn = d << s;
  return {d, dn, recip_v(dn), s};
}

// floor(m / d), exact for every m < 2^64. When the quotient fits 32 bits (m < d·2^32) it is
// Möller & Granlund's Algorithm 4 (udiv_qrnnd_preinv) on mn = m·2^s < dn·2^32, whose
// high word u1 is below dn as the algorithm requires: one umul32x32, one 32-bit multiply,
// at most two corrections by the exact remainder mod 2^32 (the theorem: the estimate q1 is
// the quotient or one above/below, and r ∈ [0, dn) identifies it). Otherwise m / d.
constexpr uint64_t udiv_floor(uint64_t m, const Recip32& r) {
  if ((m >> 32) >= r.d) return m / r.d;
  const uint64_t mn = m << r.s;
  const uint32_t u1 = static_cast<uint32_t>(mn >> 32), u0 = static_cast<uint32_t>(mn);
  const uint64_t sum = umul32x32(r.v, u1) + mn;  // (q1:q0) = v·u1 + (u1:u0) mod 2^64
  uint32_t q1 = static_cast<uint32_t>(sum >> 32) + 1;
  const uint32_t q0 = static_cast<uint32_t>(sum);
  uint32_t rem = u0 - q1 * r.dn;  // mod 2^32
  if (rem > q0) {
    --q1;
    rem += r.dn;
  }
  if (rem >= r.dn) ++q1;
  return q1;
}

// A nonzero int64 divisor prepared for repeated div_round by reciprocal (|d| < 2^32; larger
// divisors fall back to the 64-bit division, with the same results).
class RecipDivisor {
 public:
  explicit constexpr RecipDivisor(int64_t d)
      : d_(d),
        r_(make_recip32(d < 0 ? (d > -(int64_t{1} << 32) ? static_cast<uint32_t>(-d) : 1u)
                              : (d < (int64_t{1} << 32) ? static_cast<uint32_t>(d) : 1u))),
        neg_(d < 0),
        wide_(d <= -(int64_t{1} << 32) || d >= (int64_t{1} << 32)) {}
  // Exactly div_round(n, d) for every n with |n| ≤ 2^63 − 1: the same expression, sign ·
  // floor((|n| + floor(|d|/2)) / |d|), with the floor division by udiv_floor (exact), and
  // |n| + floor(|d|/2) < 2^64.
  constexpr int64_t div_round(int64_t n) const {
    if (wide_) return internal::div_round(n, d_);
    const bool neg = (n < 0) != neg_;
    const uint64_t an = n < 0 ? 0 - static_cast<uint64_t>(n) : static_cast<uint64_t>(n);
    const uint64_t q = udiv_floor(an + (r_.d >> 1), r_);
    return neg ? -static_cast<int64_t>(q) : static_cast<int64_t>(q);
  }

 private:
  int64_t d_;
  Recip32 r_;
  bool neg_;
  bool wide_;
};

// The same interface dividing directly, for targets with a 64-bit hardware divide, where one
// division is fewer instructions than the reciprocal's multiplies and corrections.
class PlainDivisor {
 public:
  explicit constexpr PlainDivisor(int64_t d) : d_(d) {}
  constexpr int64_t div_round(int64_t n) const { return internal::div_round(n, d_); }

 private:
  int64_t d_;
};

// Divisor: what project_vertex and setup_gradients divide by — RecipDivisor on 32-bit targets
// (no 64-bit divide: Cortex-M, where `/` is __aeabi_uldivmod), PlainDivisor on 64-bit hosts.
// Both give div_round's results bit for bit (tests/test_imath.cpp; firmware frames = host).
#if UINTPTR_MAX > 0xFFFFFFFFu
using Divisor = PlainDivisor;
#else
using Divisor = RecipDivisor;
#endif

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

// sin and cos of a binary angle (65536 = one turn) in Q2.30, error ≤ 4e-9 plus rounding.
// Reduced to the first octant-pair quadrant, then Taylor series to x^11 in Q2.30 (the
// truncation error at π/2 is (π/2)^13/13! < 6e-8; measured max |err| over all 65536
// inputs is below 1.2e-7 — see tests/test_mat.cpp).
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
  int64_t t = (int64_t{1} << 30);
  const int64_t den[6] = {156, 110, 72, 42, 20, 6};
  for (int i = 0; i < 6; ++i) t = (int64_t{1} << 30) - ((x2 * t) >> 30) / den[i];
  return (x * t) >> 30;
}
}  // namespace detail_sincos

constexpr SinCos sincos_binary(uint16_t angle) {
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

}  // namespace fixshade::internal
