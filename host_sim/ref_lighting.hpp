// SPDX-License-Identifier: MIT
// host_sim/ref_lighting.hpp — the lighting model of light.hpp in double precision.
//
// The same equation as the library (GL 1.x fixed function, numerics.md §1) with exact
// std::pow and no quantisation, and the same edge conventions as lighting.hpp:
//   - a light exactly at the point (l = 0): no diffuse or specular, a spot's −l·s is 0;
//   - att = 1/(kc + kl·d + kq·d²); a zero denominator gives att = 1e30 (the fixed path
//     saturates at 65536, so any non-zero product reaches the clamp in both);
//   - Blinn with l + v = 0: cos(n, h) = 0; local viewer at the eye: v = (0, 0, 1);
//   - 0^0 = 1 (n_shiny or spot exponent 0); spot cone only for kSpot with cutoff < 180°.
// Lights are in eye space (LightD::view_space is not consulted).
//
// Two evaluations of it: ref_shade() evaluates every term of every light (the general
// form); RefShader is the same model specialised to the effect set of one draw
// (ref_lighting_effects(), the rules of the library's lighting_effects() applied to the
// double products): it does no work for a term that is exactly zero — no pow, h or r
// without specular, no distance or division without attenuation, no cone without a spot,
// no normal at all without diffuse and specular, one precomputed colour when nothing
// depends on the point. Its results are the general form's doubles, bit for bit
// (tests/test_ref_effects.cpp), because every skipped term adds exactly +0.
#pragma once

#include <vector>

#include "fixshade/effects.hpp"
#include "scene.hpp"

namespace fixshade::host {

struct RefLighting {
  MaterialD material{};
  std::vector<LightD> lights;  // eye space
  V3 global_ambient{};
  bool blinn = true;
  bool local_viewer = false;
};

// Each channel clamped to [0, 1].
V3 ref_shade(const RefLighting& lighting, V3 p_eye, V3 n_unit);
// The sum before the clamp (for tests of single terms).
V3 ref_shade_unclamped(const RefLighting& lighting, V3 p_eye, V3 n_unit);
// Convenience form for the reference renderer: global ambient, Blinn and viewer flags
// from the scene, lights already moved to eye space.
V3 ref_shade(const SceneD& scene, const std::vector<LightD>& eye_lights, const MaterialD& m, V3 p_eye, V3 n_unit);
RefLighting ref_lighting(const SceneD& scene, const std::vector<LightD>& eye_lights, const MaterialD& m);

// The lighting bits (effect::kLightingBits) the model needs for this material and these
// lights, by the rules of the library's lighting_effects() on the double products m·l
// (a product is "zero" when every channel is exactly 0.0): a light whose three products are
// all zero is dropped; kAmbient if e + a_m·a_global + Σ directional a_m·a_i ≠ 0 or some
// positional light's ambient product is; kDiffuse / kSpecular if some light's product is;
// kPositional for a point or spot light, kAttenuation if (kc, kl, kq) ≠ (1, 0, 0), kSpot for
// a spot with cutoff < 180°; kBlinn and kLocalViewer from the flags, only with kSpecular.
// On the quantised inputs (FixedScene::snapped) this equals the library's derived lighting
// bits except where a product is below the library's Q16.16 resolution (< 2^-17: the
// library rounds it to 0, the double keeps it).
EffectMask ref_lighting_effects(const RefLighting& lighting);

// True when (p, n) lies within tol of a discontinuity of the model, for some light, whose
// jump there exceeds ½ LSB of the 6-bit channel: n·l = 0 (the specular switch f_i), or
// −l·s = cos(cutoff) at a spot cone's edge. General form: every light is checked.
bool ref_near_lighting_edge(const RefLighting& lighting, V3 p_eye, V3 n_unit, double tol);

// The model prepared for one draw and specialised to its effect set. specialise = false
// keeps the general form (every call forwards to ref_shade / ref_near_lighting_edge), for
// the bit-identity tests and the instruction counts of docs/effects.md.
class RefShader {
 public:
  explicit RefShader(RefLighting lighting, bool specialise = true);

  EffectMask effects() const { return effects_; }  // ref_lighting_effects(lighting)
  bool specialised() const { return specialise_; }
  // The result depends on n only with diffuse or specular (else any finite n will do).
  bool needs_normals() const { return (effects_ & (effect::kDiffuse | effect::kSpecular)) != 0; }
  // The result depends on p only with a positional light or the local viewer.
  bool needs_position() const { return (effects_ & (effect::kPositional | effect::kLocalViewer)) != 0; }
  // Neither: one colour for every point (the effect set has no kVaryingColor).
  bool constant() const { return !needs_normals() && !needs_position(); }
  // Whether ref_near_lighting_edge can ever be true: only with specular or a spot cone.
  bool has_edges() const { return (effects_ & (effect::kSpecular | effect::kSpot)) != 0; }

  V3 shade(V3 p_eye, V3 n_unit) const;  // == ref_shade(lighting, p, n), bit for bit
  V3 shade_unclamped(V3 p_eye, V3 n_unit) const;
  bool near_lighting_edge(V3 p_eye, V3 n_unit, double tol) const;  // == ref_near_lighting_edge
  const RefLighting& lighting() const { return lighting_; }

 private:
  struct Light {
    const LightD* src = nullptr;
    bool directional = true, attenuated = false, cone = false;
    bool diffuse = false, specular = false;  // some channel of d_m·d_i, resp. s_m·s_i ≠ 0
    V3 l{};                                  // directional: unit3(direction)
    bool h_valid = false;
    V3 h{};         // directional, infinite viewer: unit3(l + (0, 0, 1))
    V3 spot_dir{};  // cone: unit3(spot_direction)
    double cos_cutoff = -1;
    V3 amb{}, dif{}, spe{};  // m·l products
  };
  RefLighting lighting_;
  bool specialise_ = true;
  EffectMask effects_ = 0;
  V3 base_{};                  // e + a_m·a_global
  V3 constant_{};              // constant(): the unclamped colour
  std::vector<Light> lights_;  // the lights with some non-zero product, in order
};

}  // namespace fixshade::host
