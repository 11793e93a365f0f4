// SPDX-License-Identifier: MIT
// host_sim/ref_lighting.hpp — the lighting model of light.hpp in double precision: the oracle.
//
// One function, ref_shade, written as the equation reads (GL 1.x fixed-function lighting, see
// docs/lighting.md), with exact std::pow and no quantisation, and the same edge conventions as
// the library (internal/lighting.hpp):
//   - a light exactly at the point (l = 0): no diffuse or specular, a spot's −l·s is 0;
//   - att = 1/(kc + kl·d + kq·d²); a zero denominator gives att = 1e30 (the fixed path
//     saturates at 65536, so any non-zero product reaches the clamp in both);
//   - Blinn with l + v = 0: cos(n, h) = 0; local viewer at the eye: v = (0, 0, 1);
//   - 0^0 = 1 (n_shiny or spot exponent 0); spot cone only for kSpot with cutoff < 180°.
// It skips what a scene does not call for with plain run-time checks — a light whose products
// with the material are all zero, a zero diffuse or specular product, attenuation with
// (kc, kl, kq) = (1, 0, 0), a cone of 180° — each of which would add exactly 0.
// Lights are in eye space (LightD::view_space is not consulted).
#pragma once

#include <vector>

#include "fixshade/features.hpp"
#include "scene.hpp"

namespace fixshade::host {

// The scene's triangles in eye space for exact visibility (raycast.hpp): the ideal reference's shadows.
class Occluders;

struct RefLighting {
  MaterialD material{};
  std::vector<LightD> lights;  // eye space
  V3 global_ambient{};
  bool blinn = true;
  bool local_viewer = false;
  // false: the same algorithm as the library (area lights by the light's own estimate, shadows by
  // the library's map through LightD::shadow_lookup). true: the ideal model — area lights
  // integrated densely (kIdealSamples² points), shadows by exact ray casts against `occluders`
  // (none: unshadowed).
  bool ideal = false;
  const Occluders* occluders = nullptr;
};

inline constexpr int kIdealSamples = 16;  // per axis: 256 points per area light

// The lighting of one draw: the scene's global ambient, specular model and viewer, the lights
// already moved to eye space, and the draw's material.
RefLighting ref_lighting(const SceneD& scene, const std::vector<LightD>& eye_lights, const MaterialD& m);

// The lit colour at eye-space point p with unit normal n, each channel clamped to [0, 1].
V3 ref_shade(const RefLighting& lighting, V3 p_eye, V3 n_unit);
// The sum before the clamp (for tests of single terms).
V3 ref_shade_unclamped(const RefLighting& lighting, V3 p_eye, V3 n_unit);

// An area light's G = ∫ cosθ_s·cosθ_l/r² dA and S = ∫ f·lobe·cosθ_l/r² dA at p (eye space) by the
// light's estimate (ideal: false) or dense integration (ideal: true), visibility not included.
struct AreaFactors {
  double g = 0, s = 0;
};
AreaFactors ref_area_factors(const RefLighting& lighting, const LightD& light, V3 p, V3 n, bool ideal);
// The library's shadow-map lookup (shadow.hpp) in double: visibility in [0, 1].
double ref_shadow_visibility(const ShadowLookupD& map, V3 p_eye, double cos_nl);

// The lighting features (features.hpp) the model uses for this material and these lights, by
// the library's rule (lighting_features) on the double products m·l, a product being "zero"
// when every channel is exactly 0.0: a light whose three products are all zero is dropped;
// kSpecular if some specular product is non-zero, with kPhongSpecular (r·v) and kLocalViewer
// from the flags; kPointLight, kSpotLight (cutoff < 180°), kAttenuation ((kc, kl, kq) ≠
// (1, 0, 0)) per contributing positional light. On the quantised inputs (FixedScene::snapped)
// this equals the library's set except where a product is below its Q16.16 resolution.
FeatureMask ref_lighting_features(const RefLighting& lighting);
// Whether the colour depends on the normal (a non-zero diffuse or specular product) or on the
// point (a contributing positional light, or specular seen by a local viewer).
bool ref_needs_normal(const RefLighting& lighting);
bool ref_needs_position(const RefLighting& lighting);

// True when (p, n) lies within tol of a discontinuity of the model, for some light, whose jump
// there exceeds ½ LSB of the 6-bit channel: n·l = 0 (the specular switch f_i), or
// −l·s = cos(cutoff) at a spot cone's edge; or, for a shadowed light, when moving p by
// tol·max(|p|, 1)/64 along an axis or cos(n, l) by tol changes its shadow-map visibility.
bool ref_near_lighting_edge(const RefLighting& lighting, V3 p_eye, V3 n_unit, double tol);

}  // namespace fixshade::host
