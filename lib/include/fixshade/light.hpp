// SPDX-License-Identifier: MIT
// fixshade/light.hpp — lights, materials and the lighting parameters of a draw.
//
// The model is GL 1.x fixed-function lighting (OpenGL ES 1.1 §2.12.1; docs/lighting.md):
//   c = e + a_m·a_global + Σ_i att_i·spot_i·[a_m·a_i + (n⊙l_i)·d_m·d_i + f_i·(n⊙h_i)^s·s_m·s_i]
// with u⊙v = max(u·v, 0), f_i = 1 iff n·l_i > 0, h_i = normalize(l_i + v) (Blinn) or the
// Phong term (r⊙v)^s with r = 2(n·l)n − l; 0^0 = 1; each channel clamped to [0, 1] once,
// after the sum. Everything here is in eye space (the camera at the origin, looking
// down −z); to_eye_space() moves a world-space light there.
//
// Units: colours and coefficients are linear intensities in Q16.16, ≥ 0 (a light may be
// brighter than 1; the sum is clamped at the end). Positions in scene units, Q16.16.
// Directions are unit vectors in Q2.14 (|v| within 2^-12 of 1, else kBadLight).
//
// Area lights (kRectangle, kDisc; feature area_light) are Lambertian emitters of radiance L_d
// (diffuse) and L_s (specular) on one side; their terms replace the point light's n⊙l·att and
// (n⊙h)^s·att by integrals over the light's surface A, seen from the point:
//   diffuse  d_m·L_d·G,  G = ∫_A cosθ_s·cosθ_l / r² dA  ∈ [0, π]   (θ_s at the surface, θ_l at the light)
//   specular s_m·L_s·S,  S = ∫_A f·(n⊙h)^s·cosθ_l / r² dA         (f = 1 iff n·l > 0 at that point)
// plus a_m·a_i, unattenuated (kc, kl, kq and the spot terms do not apply). A light of area A
// seen from far away (distance d, facing the point) tends to the point light of colour A·L and
// attenuation 1/d² (kc = kl = 0, kq = 1). A point on the light's plane or behind it receives
// nothing. docs/lighting.md has the estimates (exact, sampled, representative point).
//
// Shadows (feature shadow): a light with a shadow map (shadow.hpp) has its diffuse and
// specular terms multiplied by the map's visibility at the point, in [0, 1].
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include "fixshade/config.hpp"
#include "fixshade/fixed.hpp"
#include "fixshade/internal/area.hpp"
#include "fixshade/mat.hpp"
#include "fixshade/status.hpp"
#include "fixshade/vec.hpp"

namespace fixshade {

struct Rgb {
  Q16_16 r, g, b;
  friend constexpr bool operator==(Rgb a, Rgb c) { return a.r == c.r && a.g == c.g && a.b == c.b; }
};

// Nearest Rgb to (r, g, b) / den.
constexpr Rgb rgb_ratio(int64_t r, int64_t g, int64_t b, int64_t den) {
  return {Q16_16::from_ratio(r, den), Q16_16::from_ratio(g, den), Q16_16::from_ratio(b, den)};
}

enum class LightType : uint8_t {
  kDirectional,  // at infinity: direction only, att = 1
  kPoint,        // at position, attenuated by 1/(kc + kl·d + kq·d²)
  kSpot,         // a point light with a cone: spot_direction, cos_cutoff, spot_exponent
  kRectangle,    // area light: the parallelogram position ± edge_u ± edge_v, emitting along edge_u × edge_v
  kDisc,         // area light: the disc of `radius` about position, emitting along spot_direction
};

// How an area light's diffuse term G is evaluated, per light (lighting.hpp states the bounds).
enum class AreaDiffuse : uint8_t {
  kExact,    // closed form: the polygon (a disc as a kDiscSides-gon) clipped to the surface's upper
             // hemisphere, G = ½·Σ_edges θ_e·(n·γ_e) (Lambert's formula)
  kSampled,  // area_samples² stratified points, each a point light of colour L·A/N
};
// How an area light's specular term S is evaluated, per light.
enum class AreaSpecular : uint8_t {
  kRepresentative,  // the light's point closest to the reflected ray, its lobe value times an
                    // effective solid angle (the light's, limited by the lobe's)
  kSampled,         // the same area_samples² points as kSampled diffuse
};

struct ShadowMap;  // shadow.hpp

// Caller memory for one area light's set-up: its eye-space frame, area and stratified sample
// points, which shade() reads at every lit point. An area light (kRectangle, kDisc) names one in
// Light::area_state; prepare() fills it from the light alone (not the material) and the Prepared
// points at it, so it must outlive the draw's raster() calls. Draws that share the light may
// share its state: each prepare() writes the same bytes (so does required_features()). A draw
// without area lights needs none, and its Prepared has no room for one. The layout is not part
// of the API, only sizeof(AreaLightState).
struct AreaLightState {
  internal::AreaGeometry geometry{};
};

struct Light {
  LightType type = LightType::kDirectional;
  Vec3q position{};        // kPoint, kSpot: eye-space position
  Vec3u direction{};       // kDirectional: unit vector from the surface towards the light
  Vec3u spot_direction{};  // kSpot: unit vector along which the spot shines
  Rgb ambient{};
  Rgb diffuse{};
  Rgb specular{};
  Q16_16 kc = Q16_16::one();  // attenuation; kc, kl, kq ≥ 0, not all zero
  Q16_16 kl{};
  Q16_16 kq{};
  // kSpot: cos(cutoff) for a cutoff in [0°, 90°] (GL's 180° "no cone" is kPoint).
  // A point is inside the cone when −l·spot_direction ≥ cos_cutoff.
  Q2_14 cos_cutoff = Q2_14::zero();
  uint8_t spot_exponent = 0;  // [0, kMaxSpotExponent]
  // Area lights. kRectangle: half-edge vectors (scene units; |edge_u × edge_v| > 0, every corner
  // representable); kDisc: radius > 0 and the emitting side's unit normal in spot_direction.
  Vec3q edge_u{}, edge_v{};
  Q16_16 radius{};
  AreaDiffuse area_diffuse = AreaDiffuse::kExact;
  AreaSpecular area_specular = AreaSpecular::kRepresentative;
  uint8_t area_samples = 4;  // sampled estimates use area_samples² points, [1, kMaxAreaSamples]
  // kRectangle, kDisc: the caller's state for this light (above); prepare() refuses an area light
  // without one (kBadArgument). Not read for other lights.
  AreaLightState* area_state = nullptr;
  // kDirectional, kSpot, kRectangle, kDisc: the light's shadow map (shadow.hpp: rendered and bound
  // to the camera before the draw), or none. A kPoint light casts no shadow (kBadLight).
  const ShadowMap* shadow = nullptr;
};

struct Material {
  Rgb emission{};
  Rgb ambient{};
  Rgb diffuse{};
  Rgb specular{};
  uint16_t shininess = 0;  // n_shiny in [0, kMaxShininess]
};

enum class SpecularModel : uint8_t { kPhong, kBlinnPhong };
enum class Viewer : uint8_t { kInfinite, kLocal };  // v = (0,0,1), or towards the eye

struct LightingParams {
  Rgb global_ambient{};
  const Light* lights = nullptr;  // light_count entries, eye space
  uint8_t light_count = 0;        // ≤ kMaxLights
  SpecularModel specular = SpecularModel::kBlinnPhong;
  Viewer viewer = Viewer::kInfinite;
};

// The light moved from world to eye space by the view matrix: positions are transformed
// as points, directions by the view's rotation (the view matrix from look_at is
// orthonormal, so no normal matrix is needed) and renormalised; an area light's half-edges
// are transformed as directions and keep their length (not renormalised). The light is first
// checked as validate() checks it (below). An area light in a build without the area_light
// feature: kFeatureNotCompiled.
[[nodiscard]] Status to_eye_space(const Light& world, const Mat4& view, Light* eye);

// kOk, kTooManyLights, kBadLight or kBadMaterial: checks every range stated above. A light whose
// type or part needs a feature the build left out (features.hpp: area_light, point_light,
// spot_light for a spot's cone, shadow for its shadow map) is checked only for what the build
// compiles: prepare() refuses the draw with kFeatureNotCompiled naming the feature.
[[nodiscard]] Status validate(const LightingParams& params);
[[nodiscard]] Status validate(const Material& m);

}  // namespace fixshade
