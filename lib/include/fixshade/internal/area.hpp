// SPDX-License-Identifier: MIT
// fixshade/internal/area.hpp — the numerics of area lights: the angle table, atan2, the
// closed-form irradiance of a polygon (Lambert's formula) with horizon clipping, and the geometry
// an area light's state (light.hpp AreaLightState) holds.
//
// Every quantity here is integer. Directions from the shaded point are kept as int32 vectors of
// any positive scale (each rescaled by a power of two so its largest component has 29 bits):
// Lambert's formula and the horizon clip depend only on directions, so the rescaling is exact
// for the formula and costs one rounding of 2^-29 per component.
#pragma once

#include <cstdint>

#include "fixshade/internal/imath.hpp"
#include "fixshade/internal/math.hpp"

namespace fixshade::internal {

inline constexpr uint32_t kPiQ30 = 3373259426u;      // round(π·2^30)
inline constexpr uint32_t kHalfPiQ30 = 1686629713u;  // round(π/2·2^30)

namespace area_detail {

// atan(x) in Q.30 for x in [0, 2^30] (Q.30, x ≤ 1), built at compile time in int64 only:
// atan(x) = π/4 − atan((1 − x)/(1 + x)) for x > tan(π/8), then the series u − u³/3 + u⁵/5 − …
// for u ≤ tan(π/8) (u² ≤ 0.172: 24 terms leave < 2^-60). Each step rounds to 2^-30, so an
// entry is within 2^-26 of exact (the test checks 2^-28).
constexpr int64_t atan_series_q30(int64_t x) {
  const int64_t one = int64_t{1} << 30;
  bool reflect = false;
  if (x > 444747130) {  // tan(π/8)·2^30
    x = ((one - x) * one + (one + x) / 2) / (one + x);
    reflect = true;
  }
  const int64_t x2 = (x * x + (one >> 1)) >> 30;
  int64_t term = x, sum = 0;
  for (int k = 0; k < 24; ++k) {
    const int64_t t = term / (2 * k + 1);
    sum += (k & 1) ? -t : t;
    term = (term * x2 + (one >> 1)) >> 30;
  }
  return reflect ? 843314857 - sum : sum;  // π/4·2^30 − atan(u)
}

inline constexpr int kAtanBits = 6;  // 64 intervals on [0, 1]
struct AtanTable {
  uint32_t v[(1 << kAtanBits) + 1];
};
constexpr AtanTable make_atan_table() {
  AtanTable t{};
  for (int i = 0; i <= (1 << kAtanBits); ++i)
    t.v[i] = static_cast<uint32_t>(atan_series_q30((int64_t{i} << 30) >> kAtanBits));
  return t;
}
// The table, 65 entries (260 bytes), defined once in lighting.cpp: an inline constexpr table would
// be emitted by every object that reads it. The check runs on the generator at compile time.
extern const AtanTable kAtan;
static_assert(make_atan_table().v[0] == 0 && make_atan_table().v[64] >= 843314850 &&
                  make_atan_table().v[64] <= 843314864,
              "atan(1) = π/4");

}  // namespace area_detail

// atan(t) in Q.30 for t in Q.32, t ≤ 2^32 (t ≤ 1): the 65-entry table with linear interpolation.
// Error ≤ 2.0e-5 rad (interpolation: max|atan''|/8·(1/64)² = 1.98e-5, entries 2^-28), and below
// 8.2e-5·t + 2^-30 for t < 1/64 (the chord of the first interval; atan'' vanishes at 0), so small
// angles keep their relative precision; tests/test_area.cpp sweeps it.
inline uint32_t atan_unit(uint64_t t_q32) {
  const uint32_t i = static_cast<uint32_t>(t_q32 >> (32 - area_detail::kAtanBits));
  if (i >= (1u << area_detail::kAtanBits)) return area_detail::kAtan.v[1 << area_detail::kAtanBits];
  const uint64_t f = t_q32 & ((uint64_t{1} << (32 - area_detail::kAtanBits)) - 1);  // < 2^26
  const uint32_t lo = area_detail::kAtan.v[i], hi = area_detail::kAtan.v[i + 1];
  return lo + static_cast<uint32_t>((uint64_t{hi - lo} * f) >> (32 - area_detail::kAtanBits));
}

namespace area_detail {
// Armv6-M: atan2_q30's one copy in the library (lighting.cpp), for the area lights and the shadow
// map's fit; an inline function's out-of-line copy would be emitted by every object calling it.
uint32_t atan2_q30_outline(uint64_t y, int64_t x);
}  // namespace area_detail

// atan2(y, x) in Q.30 for y ≥ 0 and any x: the angle in [0, π] (uint32: π·2^30 < 2^32) of the
// vector (x, y). (0, 0) gives 0. Error ≤ 2.2e-5 rad: atan_unit's, plus the ratio's 1.5e-6
// (recip) and 2^-31 (truncation).
inline uint32_t atan2_q30_of(uint64_t y, int64_t x) {
  const uint64_t ax = x < 0 ? 0 - static_cast<uint64_t>(x) : static_cast<uint64_t>(x);
  if (y == 0) return x < 0 ? kPiQ30 : 0;
  if (ax == 0) return kHalfPiQ30;
  const bool steep = y > ax;
  uint64_t lo = steep ? ax : y, hi = steep ? y : ax;
  // Scale both so that hi lies in [2^31, 2^32).
  const int z = math_detail::clz64(hi);
  if (z < 32) {
    lo >>= 32 - z, hi >>= 32 - z;
  } else {
    lo <<= z - 32, hi <<= z - 32;
  }
  const Mant r = recip(static_cast<uint32_t>(hi));  // shift = 62 for hi ≥ 2^31 (power of two: 61 + …)
  uint64_t t = umul32x32(static_cast<uint32_t>(lo), r.mant) >> (r.shift - 32);  // lo/hi in Q.32
  if (t > (uint64_t{1} << 32)) t = uint64_t{1} << 32;
  uint32_t a = atan_unit(t);
  if (steep) a = kHalfPiQ30 - a;
  return x < 0 ? kPiQ30 - a : a;
}
// Armv6-M calls the library's one copy (area_detail::atan2_q30_outline); other cores inline it.
inline uint32_t atan2_q30(uint64_t y, int64_t x) {
  if constexpr (kCompactCode) return area_detail::atan2_q30_outline(y, x);
  return atan2_q30_of(y, x);
}

// A direction of any positive scale as int32 components, the largest with exactly 29 bits
// (rounded to nearest when shifted down). v must not be the zero vector.
struct Dir {
  int32_t x, y, z;
};
FIXSHADE_V6M_OUTLINE constexpr Dir to_dir(int64_t x, int64_t y, int64_t z) {
  const uint64_t m = math_detail::abs_u64(x) | math_detail::abs_u64(y) | math_detail::abs_u64(z);
  const int bits = 64 - math_detail::clz64(m);
  const int sh = bits - 29;
  if (sh <= 0) {
    const int l = -sh;
    return {static_cast<int32_t>(x * (int64_t{1} << l)), static_cast<int32_t>(y * (int64_t{1} << l)),
            static_cast<int32_t>(z * (int64_t{1} << l))};
  }
  const int64_t half = int64_t{1} << (sh - 1);
  return {static_cast<int32_t>((x + half) >> sh), static_cast<int32_t>((y + half) >> sh),
          static_cast<int32_t>((z + half) >> sh)};
}

// A positive number in floating form m·2^e (m in [2^31, 2^32), or m = 0 for zero): the dynamic
// range of areas, solid angles and 1/r² (a light may be 2^-16 wide or 2^15 away).
struct Fl {
  uint32_t m = 0;
  int32_t e = 0;
};
// The floating forms. fl_*<true>: the inline form, all the way down (what every core but Armv6-M
// compiles for every call, and what the area lights' per-sample loop asks for on every core).
// Armv6-M: a call without template arguments goes to the form's one out-of-line copy (the
// overloads under FIXSHADE_COMPACT_CODE, a non-template being preferred), whose body is
// fl_*<false>: the forms it uses are calls of their copies in turn.
template <bool kInline = !kCompactCode>
constexpr Fl fl_from_u64(uint64_t v, int32_t e = 0) {
  if (v == 0) return {};
  const int z = math_detail::clz64(v);
  if (z >= 32) return {static_cast<uint32_t>(v << (z - 32)), e - (z - 32)};
  return {static_cast<uint32_t>(v >> (32 - z)), e + (32 - z)};  // truncated: relative error < 2^-31
}
#if FIXSHADE_COMPACT_CODE
FIXSHADE_V6M_OUTLINE constexpr Fl fl_from_u64(uint64_t v, int32_t e = 0) {
  return fl_from_u64<false>(v, e);
}
#endif
template <bool kInline = !kCompactCode>
constexpr Fl fl_mul(Fl a, Fl b) {
  if (a.m == 0 || b.m == 0) return {};
  if constexpr (kInline)
    return fl_from_u64<true>(umul32x32(a.m, b.m), a.e + b.e);
  else
    return fl_from_u64(umul32x32(a.m, b.m), a.e + b.e);
}
template <bool kInline = !kCompactCode>
constexpr Fl fl_add(Fl a, Fl b) {
  if (a.m == 0) return b;
  if (b.m == 0) return a;
  if (a.e < b.e) {
    const Fl t = a;
    a = b;
    b = t;
  }
  const int d = a.e - b.e;
  const uint64_t s = uint64_t{a.m} + (d >= 32 ? 0 : (uint64_t{b.m} >> d));
  if constexpr (kInline)
    return fl_from_u64<true>(s, a.e);
  else
    return fl_from_u64(s, a.e);
}
// 1/a (a ≠ 0), relative error ≤ 1.5e-6 (recip).
template <bool kInline = !kCompactCode>
constexpr Fl fl_recip(Fl a) {
  const Mant r = recip(a.m);  // 1/m = mant·2^-shift
  if constexpr (kInline)
    return fl_from_u64<true>(r.mant, -r.shift - a.e);
  else
    return fl_from_u64(r.mant, -r.shift - a.e);
}
// round(a·2^frac) saturated at 2^62.
template <bool kInline = !kCompactCode>
constexpr uint64_t fl_fixed(Fl a, int frac) {
  if (a.m == 0) return 0;
  const int s = a.e + frac;  // left shift
  if (s >= 30) return uint64_t{1} << 62;
  if (s >= 0) return uint64_t{a.m} << s;
  if (s <= -33) return 0;
  return (uint64_t{a.m} + (uint64_t{1} << (-s - 1))) >> -s;
}
#if FIXSHADE_COMPACT_CODE
FIXSHADE_V6M_OUTLINE constexpr Fl fl_mul(Fl a, Fl b) {
  return fl_mul<false>(a, b);
}
FIXSHADE_V6M_OUTLINE constexpr Fl fl_add(Fl a, Fl b) {
  return fl_add<false>(a, b);
}
FIXSHADE_V6M_OUTLINE constexpr Fl fl_recip(Fl a) {
  return fl_recip<false>(a);
}
FIXSHADE_V6M_OUTLINE constexpr uint64_t fl_fixed(Fl a, int frac) {
  return fl_fixed<false>(a, frac);
}
#endif

// x >> s, arithmetic, for 0 ≤ s < 64. Armv6-M: one out-of-line copy (the parts with the least
// flash), where a 64-bit shift by a variable amount is some 90 bytes inline.
FIXSHADE_V6M_OUTLINE constexpr int64_t asr64(int64_t x, int s) {
  return x >> s;
}

inline constexpr int kMaxPolygon = 16;  // a kDiscSides-gon clipped by one plane: kDiscSides + 1

// ½·Σ_edges θ_e·(n·γ_e) over the polygon of directions d[0 .. m) from the point (consecutive
// vertices adjacent; counter-clockwise seen from the point, i.e. clockwise around the emitting
// normal when the light faces it), after clipping it to the upper hemisphere n·x ≥ 0 (horizon
// clipping): γ_e = (a × b)/|a × b| for the edge a → b, θ_e = atan2(|a × b|, a·b). That is the
// irradiance factor G = ∫ cosθ_s·cosθ_l/r² dA of a uniform Lambertian emitter (Lambert's
// formula), in Q.30, clamped to [0, π]. n is a Q2.14 unit vector; m ≤ kMaxPolygon − 1.
// Error: per edge θ within 2.2e-5 rad and n·γ within 2^-20, so |ΔG| ≤ ½·m·(2.2e-5 + π·2^-20) ≤ 2e-4
// for m ≤ 13 (tests/test_area.cpp measures it against the double formula).
inline uint32_t polygon_irradiance(const Dir* d, int m, Vec3u n) {
  const int32_t nx = n.x.raw(), ny = n.y.raw(), nz = n.z.raw();
  Dir poly[kMaxPolygon];
  int64_t h[kMaxPolygon];
  for (int k = 0; k < m; ++k) h[k] = int64_t{nx} * d[k].x + int64_t{ny} * d[k].y + int64_t{nz} * d[k].z;
  int count = 0;
  for (int k = 0; k < m; ++k) {
    const int j = k + 1 == m ? 0 : k + 1;
    const int64_t hc = h[k], hn = h[j];
    if (hc >= 0) poly[count++] = d[k];
    if ((hc > 0 && hn < 0) || (hc < 0 && hn > 0)) {
      // The edge's crossing of the horizon: |hn|·d_k + |hc|·d_j lies on n·x = 0, between them.
      uint64_t a = math_detail::abs_u64(hc), b = math_detail::abs_u64(hn);
      while ((a | b) >= (uint64_t{1} << 31)) a >>= 1, b >>= 1;
      const int64_t wa = static_cast<int64_t>(b), wb = static_cast<int64_t>(a);  // weights of d_k, d_j
      poly[count++] = to_dir(wa * d[k].x + wb * d[j].x, wa * d[k].y + wb * d[j].y, wa * d[k].z + wb * d[j].z);
    }
  }
  if (count < 3) return 0;
  int64_t sum = 0;  // Q.30
  for (int k = 0; k < count; ++k) {
    const Dir a = poly[k], b = poly[k + 1 == count ? 0 : k + 1];
    int64_t cx, cy, cz, dd;
    int64_t nc_v6m = 0;  // Armv6-M: n·c, formed in the loop
    uint64_t sq;
    if constexpr (kCompactCode) {
      // Armv6-M (the parts with the least flash): the same exact sums as loops over the
      // components, one copy of each 64-bit product instead of three.
      const int32_t av[3] = {a.x, a.y, a.z}, bv[3] = {b.x, b.y, b.z}, nv[3] = {nx, ny, nz};
      int64_t c[3];
      uint64_t mc = 0;
      dd = 0;
      for (int i = 0; i < 3; ++i) {
        const int j = i == 2 ? 0 : i + 1, l = j == 2 ? 0 : j + 1;
        c[i] = int64_t{av[j]} * bv[l] - int64_t{av[l]} * bv[j];  // (a × b)_i
        dd += int64_t{av[i]} * bv[i];
        mc |= math_detail::abs_u64(c[i]);
      }
      if (mc == 0) continue;
      const int bits = 64 - math_detail::clz64(mc);
      const int sh = bits > 30 ? bits - 30 : 0;
      dd = asr64(dd, sh);
      int64_t s2 = 0;
      for (int i = 0; i < 3; ++i) c[i] = asr64(c[i], sh), s2 += c[i] * c[i], nc_v6m += nv[i] * c[i];
      cx = c[0], cy = c[1], cz = c[2];
      sq = static_cast<uint64_t>(s2);
    } else {
      cx = int64_t{a.y} * b.z - int64_t{a.z} * b.y;  // |.| < 2^59
      cy = int64_t{a.z} * b.x - int64_t{a.x} * b.z;
      cz = int64_t{a.x} * b.y - int64_t{a.y} * b.x;
      dd = int64_t{a.x} * b.x + int64_t{a.y} * b.y + int64_t{a.z} * b.z;  // |.| < 3·2^58
      const uint64_t mc = math_detail::abs_u64(cx) | math_detail::abs_u64(cy) | math_detail::abs_u64(cz);
      if (mc == 0) continue;  // a zero-length edge (or antiparallel directions: impossible in front)
      // Common shift: components below 2^30, so Σc² < 3·2^60.
      const int bits = 64 - math_detail::clz64(mc);
      const int sh = bits > 30 ? bits - 30 : 0;
      cx = asr64(cx, sh), cy = asr64(cy, sh), cz = asr64(cz, sh), dd = asr64(dd, sh);
      sq = static_cast<uint64_t>(cx * cx + cy * cy + cz * cz);
    }
    if (sq == 0) continue;
    // |c| and 1/|c| from one rsqrt of sq rounded to 32 bits (even shift 2k).
    const int zb = 64 - math_detail::clz64(sq);
    const int k2 = zb > 32 ? ((zb - 31) & ~1) : 0;  // sq >> k2 < 2^32
    const uint32_t s32 = static_cast<uint32_t>(sq >> k2);
    const Mant rs = rsqrt(s32);  // 1/sqrt(s32) = mant·2^-shift
    // |c| = s32·rsqrt(s32)·2^(k2/2) = s32·mant·2^(k2/2 − shift), shift − k2/2 ≥ 14.
    const uint64_t len_c = umul32x32(s32, rs.mant) >> (rs.shift - k2 / 2);
    const uint32_t theta = atan2_q30(len_c, dd);
    // n·c/|c| in Q.30 = (n·c >> 16)·2^32/|c| = (n·c >> 16)·mant·2^(32 − shift − k2/2).
    const int64_t nc =
        (kCompactCode ? nc_v6m : int64_t{nx} * cx + int64_t{ny} * cy + int64_t{nz} * cz) >> 16;  // |.| < 2^31
    const int64_t pr = nc * static_cast<int64_t>(rs.mant);                                       // |.| < 2^62
    const int e = rs.shift + k2 / 2 - 32;                                                        // right shift
    const int64_t ratio = e >= 0 ? (e >= 63 ? 0 : pr >> e) : pr * (int64_t{1} << (-e > 30 ? 30 : -e));
    sum += (static_cast<int64_t>(theta) * ratio) >> 30;
  }
  const int64_t g = sum / 2;
  if (g <= 0) return 0;
  return g > int64_t{kPiQ30} ? kPiQ30 : static_cast<uint32_t>(g);
}

// An area light's geometry in eye space, as shade() reads it: what prepare() writes into the
// caller's AreaLightState (light.hpp). Every field follows from the light alone (not the material).
struct AreaGeometry {
  Vec3q centre{};
  Vec3q u{}, w{};        // rectangle: the half-edges; disc: orthogonal radius vectors, w = e × u
  Vec3u e{};             // unit emitting normal
  Vec3u uhat{}, what{};  // u/|u|, w/|w|
  // |u|, |w| (raw; a disc's radius), ≥ 1 once make_area has set them. Zero by default: GCC
  // stores a non-zero 64-bit constant through VFP registers on M4F and M7.
  int64_t ulen = 0, wlen = 0;
  bool disc = false;
  bool exact = true;          // AreaDiffuse::kExact, else sampled
  bool spec_sampled = false;  // AreaSpecular::kSampled, else the representative point
  uint8_t k = 4;              // sampled: k² points
  Fl area{};                  // A in raw Q16.16² units (2^32 per square scene unit)
  Fl area_n{};                // A / k²
  // Sample coefficients, Q.14: a rectangle's point (i, j) is centre + ca[i]·u + ca[j]·w
  // (ca[i] = (2i + 1 − k)/k); a disc's centre + ring[i]·(ca[j]·u + cb[j]·w) (ring[i] =
  // sqrt((i + ½)/k), (ca, cb)[j] = (cos, sin)(2π(j + ½)/k)): the centres of k² equal-area strata.
  int16_t ring[kMaxAreaSamples]{}, ca[kMaxAreaSamples]{}, cb[kMaxAreaSamples]{};
  Fl area_2pi{};  // A·(1/(2π)): the representative point's A/(2π), formed once per draw
};

}  // namespace fixshade::internal
