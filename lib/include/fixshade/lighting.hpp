// SPDX-License-Identifier: MIT
// fixshade/lighting.hpp — evaluation of the lighting model of light.hpp.
//
// prepare_lighting() validates and precomputes a draw's lighting once (material × light
// colour products, directional lights' ambient folded into one base colour, the infinite
// viewer's half vectors, spot cut-offs, prepared pow exponents); shade<M>() evaluates the
// model at one point. Everything is integer; only shade's positional-light attenuation
// uses 64-bit multiplies.
//
// Numeric summary (docs/numerics.md has the measured figures):
//   - colour products m·l: Q16.16 rounded half up, saturated at 65535.99 (uint32).
//   - n·l: exact Q4.28 dot of the Q2.14 vectors, rounded to Q.16, clamped to [0, 1].
//   - specular and spot powers: pow_t() of t = 1 − cos formed as a sum of squared Q2.14
//     differences: |n − h|²/2 (Blinn), |r − v|²/2 (Phong, r = 2(n·l)n − l rounded to
//     Q2.14), |l + s|²/2 (spot; the cone test is the same t ≤ 1 − cos_cutoff).
//   - attenuation: d and d² from the light vector's normalisation (relative error
//     ≤ 2^-14), denominator in 64 bits, reciprocal (≤ 1.5e-6) rounded to Q16.16 and
//     saturated at 65535.99 (so kc = 0 at d = 0 saturates, never divides by zero).
//   - every term is a non-negative exact-rounded product accumulated in 64 bits (no
//     overflow for any input); each channel is clamped to [0, 65536] once at the end.
// Edge conventions (the double reference host_sim/ref_lighting.cpp uses the same ones):
//   - light exactly at the point (l = 0): no diffuse or specular; a spot's −l·s is 0.
//   - l + v = 0 (Blinn) or v undefined (local viewer at the eye): cos(n, h) = 0, resp.
//     v = (0, 0, 1).
#pragma once

#include "fixshade/effects.hpp"
#include "fixshade/light.hpp"
#include "fixshade/math.hpp"
#include "fixshade/pow.hpp"

namespace fixshade {

// One light as shade() reads it. Colours are raw Q16.16 products, unsigned.
struct PreparedLight {
  LightType type = LightType::kDirectional;
  bool attenuated = false;  // positional and (kc, kl, kq) ≠ (1, 0, 0)
  bool specular = false;    // some channel of s_m·s_i ≠ 0
  bool h_valid = false;     // directional: l + (0,0,1) ≠ 0
  Vec3q position{};         // positional: eye space
  Vec3u l{};                // directional: unit vector towards the light
  Vec3u h{};                // directional: normalize(l + (0,0,1)), the infinite viewer's h
  Vec3u spot_dir{};         // spot: unit vector along which it shines
  uint32_t spot_tcut = 0;   // spot: inside iff |l + s|²/2 ≤ spot_tcut (Q3.29)
  PowN spot_pow{};
  uint32_t kc = 65536, kl = 0, kq = 0;  // Q16.16
  uint32_t amb[3] = {0, 0, 0};          // a_m·a_i (positional lights only; directional → base)
  uint32_t dif[3] = {0, 0, 0};          // d_m·d_i
  uint32_t spe[3] = {0, 0, 0};          // s_m·s_i
};

// Per-draw precomputed lighting state. params and material are copies of the inputs
// (params.lights still points at the caller's array; shade() never reads it).
struct LightingSetup {
  LightingParams params{};
  Material material{};
  uint32_t base[3] = {0, 0, 0};  // e + a_m·a_global + Σ_directional a_m·a_i, saturated
  PreparedLight lights[kMaxLights]{};
  uint8_t count = 0;  // lights with a non-zero product (others are dropped)
  bool blinn = true;
  bool local_viewer = false;
  SpecularPow shiny{};     // n_shiny: PowN, or the uniform table (precision::pow_method)
  EffectMask effects = 0;  // lighting_effects()
};

// Validates params and material and fills *out. kTooManyLights, kBadLight, kBadMaterial
// (then *out is untouched).
[[nodiscard]] Status prepare_lighting(const LightingParams& params, const Material& material, LightingSetup* out);

// The minimal lighting bits (effect::kLightingBits) this setup needs: kAmbient if any
// emission/ambient product is non-zero, kDiffuse / kSpecular if some light's product is,
// kBlinn and kLocalViewer only with kSpecular, kPositional / kAttenuation / kSpot per light.
EffectMask lighting_effects(const LightingSetup& setup);

namespace lighting_detail {

// 1/(kc + kl·d + kq·d²) in Q16.16, saturated to UINT32_MAX; len null means d = 0.
inline uint32_t attenuation(const PreparedLight& L, const VecLength* len) {
  uint64_t den = L.kc;  // Q16.16
  if (len != nullptr) {
    // kl·d: d = mant·2^exp raw Q16.16 → kl·mant·2^(exp−16); kq·d² = kq·sq·2^(sq_exp−32).
    const auto term = [](uint32_t k, uint32_t m, int e) -> uint64_t {
      if (k == 0 || m == 0) return 0;
      const uint64_t p = uint64_t{k} * m;  // < 2^64
      if (e >= 0) return (e >= 60 || (p >> (60 - e)) != 0) ? (uint64_t{1} << 60) : (p << e);
      if (e <= -64) return 0;
      return (p >> -e) + ((p >> (-e - 1)) & 1u);
    };
    den += term(L.kl, len->mant, len->exp - 16);
    den += term(L.kq, len->sq, len->sq_exp - 32);
  }
  if (den == 0) return UINT32_MAX;
  if (den >= (uint64_t{1} << 49)) return 0;  // att < 2^-17
  // att_raw = 2^32 / den.
  const int r = den >> 32 ? 32 - math_detail::clz32(static_cast<uint32_t>(den >> 32)) : 0;
  const uint32_t d32 = static_cast<uint32_t>((den + (r ? (uint64_t{1} << (r - 1)) : 0)) >> r);
  Mant m = recip(d32 == 0 ? UINT32_MAX : d32);
  m.shift += r;
  return mant_to_fixed(m, 32);
}

// Squares in uint32 wrap (never undefined behaviour); for the near-unit vectors shade()
// receives every sum is exact: |a ± b|² ≤ 4·(1 + 2^-12)² → Σ < 2^30.1.
constexpr uint32_t sq_u32(int32_t d) {
  return static_cast<uint32_t>(d) * static_cast<uint32_t>(d);
}
// Σ (a_i − b_i)² of Q2.14 vectors = |a − b|²/2 in Q3.29: the t of pow_t.
constexpr uint32_t dist2(Vec3u a, Vec3u b) {
  return sq_u32(a.x.raw() - b.x.raw()) + sq_u32(a.y.raw() - b.y.raw()) + sq_u32(a.z.raw() - b.z.raw());
}
// Σ (a_i + b_i)² = |a + b|²/2 in Q3.29.
constexpr uint32_t sum2(Vec3u a, Vec3u b) {
  return sq_u32(a.x.raw() + b.x.raw()) + sq_u32(a.y.raw() + b.y.raw()) + sq_u32(a.z.raw() + b.z.raw());
}
// n·l in Q4.28, computed modulo 2^32 (exact for near-unit vectors: |n·l| < 2^28.01).
constexpr int32_t dot_q28(Vec3u a, Vec3u b) {
  const uint32_t s = static_cast<uint32_t>(a.x.raw() * b.x.raw()) + static_cast<uint32_t>(a.y.raw() * b.y.raw()) +
                     static_cast<uint32_t>(a.z.raw() * b.z.raw());
  return math_detail::as_signed(s);
}

struct Vec3i28 {
  int32_t x, y, z;
};
// u/|u| in Q.28 for a near-unit Q2.14 u: u·(1 − δ/2) with δ = |u|² − 1 (error O(δ²) ≈ 2^-28).
// Components below 1.07·2^14 (math.hpp): the squares sum below 2^30.
constexpr Vec3i28 unit_q28(Vec3u u) {
  const int32_t x = u.x.raw(), y = u.y.raw(), z = u.z.raw();
  const int32_t e = (1 << 28) - (x * x + y * y + z * z);  // −δ·2^28
  if constexpr (math_detail::kUnitVectorsTight) {
    // |u| within 2^-12: |e| ≤ 2^17, a·e ≤ 2^14·2^17.
    const auto c = [e](int32_t a) { return a * (1 << 14) + ((a * e) >> 15); };
    return {c(x), c(y), c(z)};
  } else {
    // Coarse unit vectors (|δ| up to ~0.15): the product needs 64 bits.
    const auto c = [e](int32_t a) { return a * (1 << 14) + static_cast<int32_t>((int64_t{a} * e) >> 15); };
    return {c(x), c(y), c(z)};
  }
}

}  // namespace lighting_detail

// The lit colour at eye-space point p with unit normal n (Q2.14, |n| within 2^-12 of 1),
// each channel clamped to [0, 1] (Q16.16, 0 .. 65536).
//
// M is an effect mask: either general (effect::kGeneral set: every lighting effect compiled
// in, choices read from the setup) or a mask containing at least lighting_effects(setup),
// with kBlinn and kLocalViewer equal to the setup's (when kSpecular is set). The result is
// bit-identical for every such M: a specialised mask only removes code whose contribution
// is exactly zero for this setup (tests/test_lighting.cpp checks it on random setups).
template <EffectMask M>
Rgb shade(const LightingSetup& setup, Vec3q p, Vec3u n) {
  using E = Effects<M>;
  using namespace lighting_detail;
  uint64_t r = 0, g = 0, b = 0;  // non-negative terms, each < 2^48: no overflow
  if constexpr (E::has_ambient) r = setup.base[0], g = setup.base[1], b = setup.base[2];
  const auto add3 = [&r, &g, &b](const uint32_t c[3], uint32_t k) {
    r += mul_q16_wide(c[0], k), g += mul_q16_wide(c[1], k), b += mul_q16_wide(c[2], k);
  };
  if constexpr (E::needs_normals || E::has_positional) {
    const bool blinn = E::general ? setup.blinn : E::blinn;
    const bool local = E::general ? setup.local_viewer : E::local_viewer;
    Vec3u v = raw3u(0, 0, 16384);
    if constexpr (E::has_specular) {
      if (local) {
        Vec3u pv{};
        if (normalize(p, &pv)) v = -pv;  // towards the eye; the eye itself keeps (0,0,1)
      }
    }
    const int count = setup.count;
    for (int i = 0; i < count; ++i) {
      const PreparedLight& L = setup.lights[i];
      const bool positional = E::has_positional && L.type != LightType::kDirectional;
      Vec3u l = L.l;
      bool l_valid = true;
      uint32_t s = 65536;  // att·spot, Q16.16
      if (positional) {
        const int64_t dx = int64_t{L.position.x.raw()} - p.x.raw();
        const int64_t dy = int64_t{L.position.y.raw()} - p.y.raw();
        const int64_t dz = int64_t{L.position.z.raw()} - p.z.raw();
        const bool need_len = E::has_attenuation && L.attenuated;
        VecLength len{};
        l_valid = normalize_len64(dx, dy, dz, &l, need_len ? &len : nullptr);
        if (need_len) s = attenuation(L, l_valid ? &len : nullptr);
        if (E::has_spot && L.type == LightType::kSpot) {
          const uint32_t ts = l_valid ? sum2(l, L.spot_dir) : (1u << 29);  // −l·s = 0 if l = 0
          const uint32_t spot = ts <= L.spot_tcut ? pow_t(L.spot_pow, ts) : 0;
          s = mul_q16_small(s, spot);
        }
        if constexpr (E::has_ambient) add3(L.amb, s);
      }
      if constexpr (E::needs_normals) {
        if (!l_valid) continue;
        const int32_t ndl = dot_q28(n, l);
        if (ndl <= 0) continue;                                                  // f_i = 0: no diffuse, no specular
        const uint32_t ndl16 = (static_cast<uint32_t>(ndl) + (1u << 11)) >> 12;  // Q.16
        if constexpr (E::has_diffuse) {
          const uint32_t kd = mul_q16_small(s, min_u32(ndl16, 65536));
          add3(L.dif, kd);
        }
        if constexpr (E::has_specular) {
          if (!L.specular) continue;
          uint32_t t = 1u << 29;  // cos = 0 where h is undefined
          if (blinn) {
            if (!positional && !local) {
              if (L.h_valid) t = dist2(n, L.h);
            } else {
              // l and v are unit only within ~2^-14; h = normalize(l + v) amplifies that by
              // 1/|l + v|, so both are rescaled to unit length first (first order, in Q.28).
              const Vec3i28 lu = unit_q28(l), vu = unit_q28(v);
              Vec3u h{};
              if (normalize(lu.x + vu.x, lu.y + vu.y, lu.z + vu.z, &h)) t = dist2(n, h);
            }
          } else {
            // r = 2(n·l)n − l: ndl16·n_i ≤ (2^16 + 64)(2^15) < 2^31 (ndl16 ≤ 2^16 + 16 for
            // near-unit input; the clamp only keeps garbage input defined).
            const int32_t k = static_cast<int32_t>(min_u32(ndl16, 65600));
            const auto refl = [k](Q2_14 nc, Q2_14 lc) {
              return static_cast<int16_t>(((k * nc.raw() + (1 << 14)) >> 15) - lc.raw());
            };
            t = dist2(raw3u(refl(n.x, l.x), refl(n.y, l.y), refl(n.z, l.z)), v);
          }
          const uint32_t ks = mul_q16_small(s, pow_t(setup.shiny, t));
          add3(L.spe, ks);
        }
      }
    }
  }
  const auto out = [](uint64_t a) { return Q16_16::from_raw(static_cast<int32_t>(a > 65536 ? 65536 : a)); };
  return {out(r), out(g), out(b)};
}

// The general path, compiled once in lighting.cpp.
extern template Rgb shade<effect::kGeneral>(const LightingSetup&, Vec3q, Vec3u);

}  // namespace fixshade
