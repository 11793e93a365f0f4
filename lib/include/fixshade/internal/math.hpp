// SPDX-License-Identifier: MIT
// fixshade/math.hpp — hot-path integer math: reciprocal square root, reciprocal, vector
// normalisation, and the saturating helpers the lighting code needs.
//
// Only 32×32→32 multiplies in rsqrt, recip and normalize (a Cortex-M0+ has nothing wider);
// the 64-bit entry points (normalize64, normalize_len64) are for setup code and for
// positional-light attenuation. No division anywhere. The table readers (rsqrt_core, recip_core
// and what calls them) run at run time only: their tables are defined once, in math.cpp.
//
// Both approximations work the same way: normalise the input to X in [1/4, 1) (rsqrt,
// even shift) or [1/2, 1) (recip), read a first guess y0 = k/2^m from a small table
// indexed by the top bits, compute the residual e = 1 − X·y0² (or 1 − X·y0) *exactly
// modulo 2^32* with one wrapping multiply (its true value is small, so the wrap recovers
// it), then apply the series y = y0·(1 + e/2 + 3e²/8) (or y0·(1 + e + e²)). That is one
// Newton-like correction of third (resp. cubic) order at the cost of ~4 multiplies.
#pragma once

#include <cstdint>

#include "fixshade/precision.hpp"
#include "fixshade/vec.hpp"

namespace fixshade {

// A positive number in floating form: value = mant · 2^-shift, mant ≈ [2^30, 2^31].
struct Mant {
  uint32_t mant;
  int32_t shift;
};

namespace math_detail {

constexpr int clz32(uint32_t v) {
  return v == 0 ? 32 : __builtin_clz(v);
}
constexpr int clz64(uint64_t v) {
  return v == 0 ? 64 : __builtin_clzll(v);
}
// Two's-complement reinterpretation (modular on every supported compiler; C++20 defines it).
constexpr int32_t as_signed(uint32_t v) {
  return static_cast<int32_t>(v);
}
constexpr uint32_t abs_u32(int32_t v) {
  return v < 0 ? 0u - static_cast<uint32_t>(v) : static_cast<uint32_t>(v);
}
constexpr uint64_t abs_u64(int64_t v) {
  return v < 0 ? 0u - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
}

// rsqrt first guesses for a table of B index bits: bin j in [2^(B−2), 2^B) covers X = u/2^32
// in [j/2^B, (j+1)/2^B), 3·2^(B−2) entries; k = y0·2^B is chosen to minimise max |1 − X·y0²|
// over the bin (k² ≈ 2^(3B+1)/(2j+1) balances the residual at both ends). The default,
// B = 8, is 192 entries with residual ≤ 0.0099 (below); the precision knob rsqrt_entries
// selects another B (rsqrt_core_b).
template <int B>
struct RsqrtTableB {
  uint16_t k[3 << (B - 2)];
};
template <int B>
constexpr RsqrtTableB<B> make_rsqrt_table_b() {
  RsqrtTableB<B> t{};
  const int64_t lo = int64_t{1} << (B - 2), hi = int64_t{1} << B, one = int64_t{1} << (3 * B);
  for (int64_t j = lo; j < hi; ++j) {
    int64_t k0 = 1, top = int64_t{1} << (B + 2);  // largest k0 with k0²·(2j+1) ≤ 2^(3B+1)
    while (top - k0 > 1) {
      const int64_t mid = (k0 + top) / 2;
      (mid * mid * (2 * j + 1) <= 2 * one ? k0 : top) = mid;
    }
    int64_t best = k0, best_err = int64_t{1} << 62;
    for (int64_t k = k0 - 1; k <= k0 + 2; ++k) {
      const int64_t a = one - j * k * k, b = one - (j + 1) * k * k;
      const int64_t err = (a < 0 ? -a : a) > (b < 0 ? -b : b) ? (a < 0 ? -a : a) : (b < 0 ? -b : b);
      if (err < best_err) best_err = err, best = k;
    }
    t.k[j - lo] = static_cast<uint16_t>(best);
  }
  return t;
}
template <int B>
inline constexpr RsqrtTableB<B> kRsqrtB = make_rsqrt_table_b<B>();
// max |1 − X·y0²| over all bins, in units of 2^-(3B): the first guess's residual e0.
template <int B>
constexpr int64_t rsqrt_b_max_residual() {
  int64_t m = 0;
  const int64_t lo = int64_t{1} << (B - 2), one = int64_t{1} << (3 * B);
  for (int64_t j = lo; j < (int64_t{1} << B); ++j) {
    const int64_t k = kRsqrtB<B>.k[j - lo];
    const int64_t a = one - j * k * k, b = one - (j + 1) * k * k;
    m = a > m ? a : m, m = -a > m ? -a : m, m = b > m ? b : m, m = -b > m ? -b : m;
  }
  return m;
}
// The default table (B = 8) as run-time code reads it: one definition, in math.cpp, instead of
// a copy in every object that normalises a vector. kRsqrtB<8> is its constant-evaluated twin.
extern const RsqrtTableB<8> kRsqrt;
// |e| < 2^-6.6: keeps the wrapped residual 2^36·e far inside int32 and the dropped series
// term 5e³/16 below 3.1e-7.
static_assert(rsqrt_b_max_residual<8>() < 166000, "rsqrt table residual too large");
static_assert(kRsqrtB<8>.k[0] <= 511, "k<<22 must fit in 31 bits");

// Reciprocal first guesses: bin j in [128, 256) covers X in [j/256, (j+1)/256); k = y0·2^12.
struct RecipTable {
  uint16_t k[128];
};
constexpr RecipTable make_recip_table() {
  RecipTable t{};
  for (int64_t j = 128; j < 256; ++j) {
    // y0 ≈ 2/(X_lo + X_hi) = 512/(2j+1); k = round(y0·2^12).
    const int64_t num = int64_t{512} << 12;
    t.k[j - 128] = static_cast<uint16_t>((2 * num + (2 * j + 1)) / (2 * (2 * j + 1)));
  }
  return t;
}
// The table as run-time code reads it: one definition, in math.cpp.
extern const RecipTable kRecip;
constexpr int64_t recip_table_max_residual() {  // max |1 − X·y0| · 2^20
  constexpr RecipTable t = make_recip_table();
  int64_t m = 0;
  for (int64_t j = 128; j < 256; ++j) {
    const int64_t k = t.k[j - 128];
    const int64_t a = (int64_t{1} << 20) - j * k, b = (int64_t{1} << 20) - (j + 1) * k;
    m = a > m ? a : m, m = -a > m ? -a : m, m = b > m ? b : m, m = -b > m ? -b : m;
  }
  return m;
}
static_assert(recip_table_max_residual() < 4200, "recip residual must stay below 0.004");

// y·2^30 ≈ 1/sqrt(u/2^32) for u in [2^30, 2^32); y in (1, 2]. Relative error ≤ 2.5e-6
// (measured 1.3e-6 over 10^6 random and all edge inputs; bound: u rounded to 20 bits
// 2^-20, dropped 5e³/16 ≤ 3.1e-7, truncations ≤ 2^-22).
inline uint32_t rsqrt_core(uint32_t u) {
  const uint32_t k = kRsqrt.k[(u >> 24) - 64];                         // y0·2^8, k ≤ 511
  const uint32_t ut = (u >> 12) + ((u >> 11) & 1u);                    // round(u/2^12) ≤ 2^20
  const int32_t d = as_signed(0u - ut * (k * k));                      // 2^36·e, wrapped product
  const int32_t dd = d >> 15;                                          // e in Q.21, |dd| ≤ 2^15
  const uint32_t sq = static_cast<uint32_t>(dd * dd);                  // e² in Q.42, ≤ 2^30
  const int32_t p = (d >> 8) + static_cast<int32_t>((3u * sq) >> 16);  // e/2 + 3e²/8, Q.29
  return (k << 22) + static_cast<uint32_t>((static_cast<int32_t>(k) * p) >> 7);
}

// The precision knobs rsqrt_entries and rsqrt_newton (precision.hpp) select another table
// and step count; the default (192 entries, one step) is rsqrt_core above.
// rsqrt_core for B index bits and S correction steps, each step y ← y·(1 + e/2 + 3e²/8)
// with e = 1 − X·y² formed in 64 bits (setup-grade arithmetic: on ARMv6-M these are
// library multiplies). Relative error ≈ e0/2 for S = 0 (e0 = rsqrt_b_max_residual:
// 0.062 at B = 5, 0.0099 at B = 8, 0.0025 at B = 10), ≈ 5e0³/16 + 2^-29 for S = 1 and
// 2^-28 beyond; tests/test_math.cpp measures each. Output y·2^30 < 2^31·1.04 (uint32).
template <int B, int S>
constexpr uint32_t rsqrt_core_b(uint32_t u) {
  static_assert(B >= 5 && B <= 10, "rsqrt table index bits in [5, 10]");
  static_assert(S >= 0 && S <= 3, "rsqrt steps in [0, 3]");
  if constexpr (B == 8 && S == 1) {
    return rsqrt_core(u);
  } else {
    const uint32_t k = kRsqrtB<B>.k[(u >> (32 - B)) - (1u << (B - 2))];  // y0·2^B
    int64_t y = int64_t{k} << (30 - B);                                  // Q2.30
    for (int i = 0; i < S; ++i) {
      const uint64_t y2 = (static_cast<uint64_t>(y) * static_cast<uint64_t>(y)) >> 30;  // y² in Q.30, < 2^33
      const int64_t xy2 = static_cast<int64_t>((uint64_t{u} * (y2 >> 1)) >> 31);        // X·y² in Q.30
      const int64_t e = (int64_t{1} << 30) - xy2;                                       // |e| < 2^26.1
      const int64_t p = e / 2 + ((3 * e * e) >> 33);                                    // e/2 + 3e²/8
      y += (y * p) >> 30;                                                               // |y·p| < 2^57
    }
    return static_cast<uint32_t>(y);
  }
}

// The build's configuration (precision.hpp): rsqrt_entries = 3·2^(B−2) entries.
constexpr int rsqrt_bits_for(int entries) {
  for (int b = 5; b <= 10; ++b)
    if ((3 << (b - 2)) == entries) return b;
  return -1;
}
inline constexpr int kRsqrtBits = rsqrt_bits_for(BuildPrecision::rsqrt_entries);
static_assert(kRsqrtBits > 0, "rsqrt_entries must be one of 24, 48, 96, 192, 384, 768");
inline constexpr int kRsqrtSteps = BuildPrecision::rsqrt_newton;
constexpr uint32_t rsqrt_core_build(uint32_t u) {
  return rsqrt_core_b<kRsqrtBits, kRsqrtSteps>(u);
}

// Unit-vector components are kept to unit_frac_bits fraction bits (precision.hpp): the
// Q2.14 container stays, the value is rounded (half away from zero) to a multiple of
// 2^(14−F), i.e. exactly the values of a format with F fraction bits (F = 7: Q1.7).
template <int F>
constexpr int32_t quantize_unit(int32_t v) {
  static_assert(F >= 6 && F <= 14, "unit_frac_bits in [6, 14]");
  if constexpr (F == 14) {
    return v;
  } else {
    const int32_t a = v < 0 ? -v : v;
    const int32_t q = ((a + (1 << (13 - F))) >> (14 - F)) << (14 - F);
    return v < 0 ? -q : q;
  }
}
inline constexpr int kUnitFracBits = BuildPrecision::unit_frac_bits;
// Whether every unit vector this build makes is within 2^-12 of unit length (the default
// and every configuration with a correction step and ≥ 13 unit fraction bits); otherwise
// code that relies on it (lighting.hpp unit_q28) takes a wider path. Components stay
// below 1.07·2^14 in magnitude in every configuration.
inline constexpr bool kUnitVectorsTight = kRsqrtSteps >= 1 && kUnitFracBits >= 13;

// y·2^30 ≈ 1/(u/2^32) for u in [2^31, 2^32); y in (1, 2]. Relative error ≤ 1.5e-6
// (u rounded to 20 bits: 2^-20; dropped e³ ≤ 6.4e-8; truncations ≤ 2^-23).
inline uint32_t recip_core(uint32_t u) {
  const uint32_t k = kRecip.k[(u >> 24) - 128];                 // y0·2^12, k ≤ 8192
  const uint32_t ut = (u >> 12) + ((u >> 11) & 1u);             // round(u/2^12) ≤ 2^20
  const int32_t d = as_signed(0u - ut * k);                     // 2^32·e, |d| < 2^24
  const int32_t dd = d >> 9;                                    // e in Q.23, |dd| ≤ 2^15
  const uint32_t sq = static_cast<uint32_t>(dd * dd);           // e² in Q.46
  const int32_t c = (d >> 7) + static_cast<int32_t>(sq >> 21);  // e + e², Q.25
  return (k << 18) + static_cast<uint32_t>((static_cast<int32_t>(k) * c) >> 7);
}

// Unit vector from magnitudes c (max in [2^14, 2^15], so Σc² in [2^28, 3·2^30]) and signs.
constexpr void unit_from_mags(uint32_t cx, uint32_t cy, uint32_t cz, bool nx, bool ny, bool nz, Vec3u* out) {
  const uint32_t s = cx * cx + cy * cy + cz * cz;
  const int z2 = clz32(s) & ~1;                  // 0 or 2
  const uint32_t y = rsqrt_core_build(s << z2);  // 2^(16−z2/2)/sqrt(s) · 2^30
  const uint32_t y16 = (y + (1u << 14)) >> 15;   // ≤ 2^16 + 1
  const int r = 17 - z2 / 2;                     // out = c·y16 / 2^r
  const uint32_t half = 1u << (r - 1);
  const auto comp = [&](uint32_t c, bool neg) {
    const int32_t v = quantize_unit<kUnitFracBits>(static_cast<int32_t>((c * y16 + half) >> r));
    return Q2_14::from_raw(static_cast<int16_t>(neg ? -v : v));  // c·y16 ≤ (2^31 + 2^15)·1.04
  };
  *out = {comp(cx, nx), comp(cy, ny), comp(cz, nz)};
}

}  // namespace math_detail

// 1/sqrt(x) for x ≥ 1 in floating form {mant, shift}: 1/sqrt(x) ≈ mant·2^-shift with
// mant in (2^30, 2^31] (up to rounding) and shift = 46 − ⌊clz(x)/2⌋. Relative error
// ≤ 2.5e-6 (stated bound; measured max in tests/test_math.cpp). x = 0 saturates:
// {UINT32_MAX, 0}. Five 32-bit multiplies, one table read, no division.
constexpr Mant rsqrt(uint32_t x) {
  if (x == 0) return {UINT32_MAX, 0};
  const int z = math_detail::clz32(x) & ~1;
  return {math_detail::rsqrt_core_build(x << z), 46 - z / 2};
}
// The 16-bit entry point: the same core, so its error is swept over all 65,535 inputs.
constexpr Mant rsqrt16(uint16_t x) {
  return rsqrt(x);
}

// 1/x for x ≥ 1: 1/x ≈ mant·2^-shift, mant in (2^30, 2^31], shift = 62 − clz(x).
// Relative error ≤ 1.5e-6. x = 0 saturates: {UINT32_MAX, 0}. Four 32-bit multiplies.
// Powers of two are exact (so 1/kc for kc = 2^k gives the exact attenuation).
constexpr Mant recip(uint32_t x) {
  if (x == 0) return {UINT32_MAX, 0};
  const int z = math_detail::clz32(x);
  if ((x & (x - 1)) == 0) return {1u << 30, 61 - z};  // 2^-(31−z)
  return {math_detail::recip_core(x << z), 62 - z};
}
constexpr Mant recip16(uint16_t x) {
  return recip(x);
}

// round(m.mant · 2^(frac − m.shift)) saturated to UINT32_MAX: a Mant as a fixed-point
// number with `frac` fraction bits (e.g. 16 for Q16.16).
constexpr uint32_t mant_to_fixed(Mant m, int frac) {
  const int s = m.shift - frac;  // right shift
  if (s == 0) return m.mant;
  if (s < 0) {
    if (s <= -32 || (m.mant >> (32 + s)) != 0) return m.mant == 0 ? 0 : UINT32_MAX;
    return m.mant << (-s);
  }
  if (s > 32) return 0;
  return static_cast<uint32_t>((uint64_t{m.mant} + (uint64_t{1} << (s - 1))) >> s);
}

// Unit vector (Q2.14) in the direction of the integer vector (x, y, z), any int32 values
// (any common scale: the direction does not depend on it). false, *out untouched, iff the
// vector is zero — every other integer vector has an exact direction.
// Error per component ≤ 2^-13 (bound: magnitudes rounded to 15 bits ≤ 2^-15, rsqrt
// 2.5e-6, factor rounding 2^-17, output rounding 2^-15; measured in tests/test_math.cpp).
// Cost: ~50 x86 instructions, 3+1+5+3 32-bit multiplies, no division.
namespace math_detail {
constexpr bool normalize_of(int32_t x, int32_t y, int32_t z, Vec3u* out) {
  uint32_t ax = math_detail::abs_u32(x), ay = math_detail::abs_u32(y), az = math_detail::abs_u32(z);
  const uint32_t m = ax | ay | az;  // same bit length as the largest magnitude
  if (m == 0) return false;
  const int sh = 17 - math_detail::clz32(m);  // bit length − 15
  if (sh > 0) {
    const uint32_t half = 1u << (sh - 1);  // ax + half ≤ 2^31 + 2^16: no overflow
    ax = (ax + half) >> sh, ay = (ay + half) >> sh, az = (az + half) >> sh;
  } else {
    ax <<= -sh, ay <<= -sh, az <<= -sh;
  }
  unit_from_mags(ax, ay, az, x < 0, y < 0, z < 0, out);
  return true;
}
// Armv6-M's one copy of normalize_of, defined in math.cpp (see normalize).
bool normalize_outline(int32_t x, int32_t y, int32_t z, Vec3u* out);
}  // namespace math_detail
// Armv6-M (kCompactCode) calls one out-of-line copy for the whole library at run time, instead of
// a copy per object; constant evaluation and other cores use the body directly.
constexpr bool normalize(int32_t x, int32_t y, int32_t z, Vec3u* out) {
  if constexpr (kCompactCode) {
    if (!__builtin_is_constant_evaluated()) return math_detail::normalize_outline(x, y, z, out);
  }
  return math_detail::normalize_of(x, y, z, out);
}
constexpr bool normalize(Vec3<Q16_16> v, Vec3u* out) {
  return normalize(v.x.raw(), v.y.raw(), v.z.raw(), out);
}

// Length of a vector in floating form: |v| ≈ mant · 2^exp (mant in [2^31, 2^32) or 0),
// and |v|² ≈ sq · 2^sq_exp (sq = Σ of the 15-bit rounded magnitudes squared). Both in
// the input's raw units. Relative error ≤ 2^-14 (from the 15-bit rounding).
struct VecLength {
  uint32_t mant;
  int32_t exp;
  uint32_t sq;
  int32_t sq_exp;
};

// normalize for int64 components (|v| < 2^62): setup code, face normals, light vectors.
// Same error bound. Optionally returns the length (may be null).
namespace math_detail {
constexpr bool normalize_len64_of(int64_t x, int64_t y, int64_t z, Vec3u* out, VecLength* len) {
  uint64_t ax = math_detail::abs_u64(x), ay = math_detail::abs_u64(y), az = math_detail::abs_u64(z);
  const uint64_t m = ax | ay | az;
  if (m == 0) return false;
  const int sh = 49 - math_detail::clz64(m);
  if (sh > 0) {
    const uint64_t half = uint64_t{1} << (sh - 1);
    ax = (ax + half) >> sh, ay = (ay + half) >> sh, az = (az + half) >> sh;
  } else {
    ax <<= -sh, ay <<= -sh, az <<= -sh;
  }
  const auto cx = static_cast<uint32_t>(ax), cy = static_cast<uint32_t>(ay), cz = static_cast<uint32_t>(az);
  math_detail::unit_from_mags(cx, cy, cz, x < 0, y < 0, z < 0, out);
  if (len != nullptr) {
    const uint32_t s = cx * cx + cy * cy + cz * cz;  // [2^28, 3·2^30]
    // sqrt(s) = s · rsqrt(s): 64-bit product, normalised to 32 bits.
    const Mant r = rsqrt(s);
    const uint64_t p = uint64_t{s} * r.mant;  // sqrt(s)·2^shift, < 2^63
    const int pz = math_detail::clz64(p);
    len->mant = static_cast<uint32_t>(p >> (32 - pz));
    len->exp = (32 - pz) - r.shift + sh;
    len->sq = s;
    len->sq_exp = 2 * sh;
  }
  return true;
}
// Armv6-M's one copy of normalize_len64_of, defined in math.cpp.
bool normalize_len64_outline(int64_t x, int64_t y, int64_t z, Vec3u* out, VecLength* len);
}  // namespace math_detail
// One out-of-line copy on Armv6-M, as normalize.
constexpr bool normalize_len64(int64_t x, int64_t y, int64_t z, Vec3u* out, VecLength* len) {
  if constexpr (kCompactCode) {
    if (!__builtin_is_constant_evaluated()) return math_detail::normalize_len64_outline(x, y, z, out, len);
  }
  return math_detail::normalize_len64_of(x, y, z, out, len);
}
constexpr bool normalize64(int64_t x, int64_t y, int64_t z, Vec3u* out) {
  return normalize_len64(x, y, z, out, nullptr);
}

// min(a, b) for unsigned; branch-free on every target the compilers know.
constexpr uint32_t min_u32(uint32_t a, uint32_t b) {
  return a < b ? a : b;
}

// Product of two Q16.16-like unsigned values: round(a·b / 2^16), exact, as 64 bits (< 2^48).
// On ARMv6-M (no long multiply) the common case b ≤ 2^16 takes two 32-bit multiplies;
// both forms give identical results.
constexpr uint64_t mul_q16_wide(uint32_t a, uint32_t b) {
#if defined(__ARM_ARCH_6M__) || defined(__ARM_ARCH_8M_BASE__)
  if (b <= 65536u) return uint64_t{(a >> 16) * b + (((a & 0xFFFFu) * b + 0x8000u) >> 16)};
#endif
  return (uint64_t{a} * b + 0x8000u) >> 16;
}
// The split form of mul_q16_wide for b ≤ 2^16 (result ≤ a), exposed for tests.
constexpr uint32_t mul_q16_small(uint32_t a, uint32_t b) {
  return (a >> 16) * b + (((a & 0xFFFFu) * b + 0x8000u) >> 16);
}
// round(a·b / 2^16) saturated to UINT32_MAX.
constexpr uint32_t mul_q16_sat(uint32_t a, uint32_t b) {
  const uint64_t p = mul_q16_wide(a, b);
  return p > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(p);
}
constexpr uint32_t add_sat_u32(uint32_t a, uint32_t b) {
  const uint32_t s = a + b;
  return s < a ? UINT32_MAX : s;
}

}  // namespace fixshade
