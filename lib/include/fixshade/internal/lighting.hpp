// SPDX-License-Identifier: MIT
// fixshade/internal/lighting.hpp — evaluation of the lighting model of light.hpp.
//
// prepare_lighting() validates and precomputes a draw's lighting once (material × light
// colour products, directional lights' ambient folded into one base colour, the infinite
// viewer's half vectors, spot cut-offs, prepared pow exponents, and which terms are exactly
// zero); shade() evaluates the model at one point and skips, per light, every term the setup
// marked zero, so a draw pays only for what its lighting calls for. Code for features the
// build leaves out (features.hpp) is not compiled. Everything is integer; only shade's
// positional-light attenuation uses 64-bit multiplies.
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

#include "fixshade/features.hpp"
#include "fixshade/internal/area.hpp"
#include "fixshade/internal/math.hpp"
#include "fixshade/internal/pow.hpp"
#include "fixshade/light.hpp"

namespace fixshade {

struct ShadowMap;

// One light as shade() reads it. Colours are raw Q16.16 products, unsigned.
struct PreparedLight {
  LightType type = LightType::kDirectional;
  bool attenuated = false;  // positional and (kc, kl, kq) ≠ (1, 0, 0)
  bool ambient = false;     // positional: some channel of a_m·a_i ≠ 0 (directional: in base)
  bool diffuse = false;     // some channel of d_m·d_i ≠ 0
  bool specular = false;    // some channel of s_m·s_i ≠ 0
  bool spot = false;        // a spot cone (kSpot)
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

// A light shade() evaluates in its second loop: an area light, or a light with a shadow map. Its
// colour products, flags and point/spot/directional fields are LightingSetup::lights[kMaxLights −
// 1 − i] (extra_light()): the top of the array, which the count lights of the first loop never
// reach (count + extra_count ≤ light_count ≤ kMaxLights).
struct ExtraLight {
  const ShadowMap* shadow = nullptr;             // null: unshadowed (an area light)
  const internal::AreaGeometry* area = nullptr;  // an area light: its Light::area_state; null: a shadowed light
};
inline constexpr bool kAreaCompiled = compiled(feature::kAreaLight);
inline constexpr bool kShadowCompiled = compiled(feature::kShadow);
inline constexpr int kExtraSlots = (kAreaCompiled || kShadowCompiled) ? kMaxAreaLights : 1;

// Per-draw precomputed lighting state: what shade() reads, nothing of the inputs it does not.
// An area light's geometry is not here but in the caller's AreaLightState (light.hpp), which
// extra[] points at, so a draw without area lights carries no room for them.
struct LightingSetup {
  uint32_t base[3] = {0, 0, 0};        // e + a_m·a_global + Σ_directional a_m·a_i, saturated
  PreparedLight lights[kMaxLights]{};  // [0, count): the first loop's; the top extra_count: extra[]'s
  uint8_t count = 0;                   // lights with a non-zero product (others are dropped)
  bool blinn = true;
  bool local_viewer = false;
  // What the lit colour depends on: the normal (some diffuse or specular term) and the point
  // (a positional light, or specular seen by a local viewer). Neither: one colour everywhere.
  bool needs_normal = false;
  bool needs_position = false;
  SpecularPow shiny{};       // n_shiny: PowN, or the uniform table (precision::pow_method)
  FeatureMask features = 0;  // lighting_features()
  // Area lights and shadowed lights (at most kMaxAreaLights, else kTooManyLights): shade()'s
  // second loop, which a draw without them never enters.
  ExtraLight extra[kExtraSlots]{};
  uint8_t extra_count = 0;
  bool general = false;  // shade()'s general form: local_viewer or extra_count != 0 (Armv6-M also Phong's model)
  internal::Fl lobe{};   // 8π/(n_shiny + 4), the specular lobe's solid angle; set with the first specular area light
};

// The PreparedLight of extra[i].
constexpr PreparedLight& extra_light(LightingSetup& s, int i) {
  return s.lights[kMaxLights - 1 - i];
}
constexpr const PreparedLight& extra_light(const LightingSetup& s, int i) {
  return s.lights[kMaxLights - 1 - i];
}

// Validates params and material and fills *out in place (no copy of the setup on the stack), and
// each contributing area light's AreaLightState (light.hpp). kBadLight, kBadMaterial from
// validating the inputs leave *out untouched; kBadArgument (an area light without its
// area_state; not checked without the area_light feature, whose absence prepare() reports),
// kTooManyLights (more than kMaxAreaLights area or shadowed lights) and kBadLight for an area
// light whose geometry the fixed formats cannot hold leave *out reset, without lights. A light
// whose three products with the material are all zero contributes exactly nothing and is dropped;
// so is the shadow map of a light whose diffuse and specular products are zero (it could darken
// nothing).
[[nodiscard]] Status prepare_lighting(const LightingParams& params, const Material& material, LightingSetup* out);

// The lighting features (features.hpp) this setup uses: kSpecular if some light's specular
// product is non-zero, and then kPhongSpecular (r·v model) and kLocalViewer from the
// parameters; kPointLight, kSpotLight, kAttenuation per light that contributes; kAreaLight
// per contributing area light, kShadow per light whose shadow map is kept.
FeatureMask lighting_features(const LightingSetup& setup);

namespace lighting_detail {

// 1/(kc + kl·d + kq·d²) in Q16.16, saturated to UINT32_MAX; len null means d = 0.
inline uint32_t attenuation(const PreparedLight& L, const VecLength* len) {
  uint64_t den = L.kc;  // Q16.16
  if (len != nullptr) {
    // kl·d: d = mant·2^exp raw Q16.16 → kl·mant·2^(exp−16); kq·d² = kq·sq·2^(sq_exp−32).
    // Armv6-M: one out-of-line copy for the two terms.
    const auto term = [](uint32_t k, uint32_t m, int e) FIXSHADE_V6M_OUTLINE -> uint64_t {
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

// acc[c] += round(col[c]·k / 2^16) for the three channels, with k > 2^16 (an attenuation above
// 1): Armv6-M's one out-of-line copy of the 64-bit products (lighting.cpp).
void add3_acc_wide(uint64_t acc[3], const uint32_t col[3], uint32_t k);

// acc[c] += round(col[c]·k / 2^16) for the three channels. Armv6-M: one test of k ≤ 2^16 (every
// directional light's term; a positional light's unless attenuated above 1) takes mul_q16_wide's
// 32-bit form inline for all three, which is what mul_q16_wide computes there; the 64-bit products
// are one call.
[[gnu::always_inline]] inline void add3_acc(uint64_t acc[3], const uint32_t col[3], uint32_t k) {
  if constexpr (kCompactCode) {
    if (k > 65536u) return add3_acc_wide(acc, col, k);
    acc[0] += mul_q16_small(col[0], k), acc[1] += mul_q16_small(col[1], k), acc[2] += mul_q16_small(col[2], k);
  } else {
    acc[0] += mul_q16_wide(col[0], k), acc[1] += mul_q16_wide(col[1], k), acc[2] += mul_q16_wide(col[2], k);
  }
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

// The visibility of eye-space point p in the light's shadow map, Q.16 in [0, 65536], with
// ndl16 = cos(n, l) in Q.16 (the slope of the bias; shadow.hpp states the lookup).
uint32_t shadow_visibility(const ShadowMap& map, Vec3q p, uint32_t ndl16);

// An area light's diffuse factor G (Q.30, [0, π]) and specular factor S (Q.28, [0, 2π]) at p with
// normal n, viewer direction v; s_shiny is the setup's specular exponent (S is 0 unless
// want_specular). G by the light's estimate (exact or sampled), S likewise.
struct AreaTerms {
  uint32_t g = 0;      // Q.30
  uint32_t s = 0;      // Q.28
  Vec3u l_centre{};    // unit vector towards the light's centre (the shadow bias's slope)
  bool front = false;  // p strictly on the emitting side
};
AreaTerms area_terms(const LightingSetup& setup, const internal::AreaGeometry& a, Vec3q p, Vec3u n, Vec3u v,
                     bool want_specular);

}  // namespace lighting_detail

// The lit colour at eye-space point p with unit normal n (Q2.14, |n| within 2^-12 of 1),
// each channel clamped to [0, 1] (Q16.16, 0 .. 65536). Terms the setup marked zero are
// skipped, which changes no result: each would add exactly 0.
Rgb shade(const LightingSetup& setup, Vec3q p, Vec3u n);

}  // namespace fixshade
