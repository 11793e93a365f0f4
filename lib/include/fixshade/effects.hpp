// SPDX-License-Identifier: MIT
// fixshade/effects.hpp — the effect set of a draw: what a scene calls for, as a type.
//
// A draw's effect set is a bit mask. The pipeline is compiled per effect set (templates
// and `if constexpr`), so a draw pays only for the effects it uses; the library derives
// the minimal set from the draw's parameters at run time and dispatches to the matching
// instantiation (render.hpp). Output is bit-identical to the general path, which is the
// instantiation with every bit that the draw's shading mode allows.
#pragma once

#include <cstdint>

namespace fixshade {

using EffectMask = uint32_t;

namespace effect {
inline constexpr EffectMask kAmbient = 1u << 0;        // any emission / ambient term is non-zero
inline constexpr EffectMask kDiffuse = 1u << 1;        // some light with non-zero d_m·d_i
inline constexpr EffectMask kSpecular = 1u << 2;       // some light with non-zero s_m·s_i
inline constexpr EffectMask kBlinn = 1u << 3;          // specular uses n·h (else Phong r·v)
inline constexpr EffectMask kPositional = 1u << 4;     // some point or spot light (needs l per vertex)
inline constexpr EffectMask kAttenuation = 1u << 5;    // some positional light with kl or kq ≠ 0 or kc ≠ 1
inline constexpr EffectMask kSpot = 1u << 6;           // some spot light
inline constexpr EffectMask kLocalViewer = 1u << 7;    // v towards the eye (else (0,0,1))
inline constexpr EffectMask kDepthTest = 1u << 8;      // depth test and write
inline constexpr EffectMask kDither = 1u << 9;         // 4×4 ordered dither before 565 rounding
inline constexpr EffectMask kVaryingColor = 1u << 10;  // colour varies across a triangle (else one colour)
inline constexpr EffectMask kShadeFlat = 1u << 11;     // one evaluation per triangle
inline constexpr EffectMask kShadeGouraud = 1u << 12;  // per vertex, colours interpolated
inline constexpr EffectMask kShadePhong = 1u << 13;    // normals interpolated, lit per pixel
inline constexpr EffectMask kCullBack = 1u << 14;      // back faces skipped
// The general path: every lighting effect compiled in, and the choices the other bits
// encode (Blinn or Phong, local or infinite viewer, which lights exist) read at run time.
inline constexpr EffectMask kGeneral = 1u << 15;

inline constexpr EffectMask kShadingBits = kShadeFlat | kShadeGouraud | kShadePhong;
inline constexpr EffectMask kLightingBits =
    kAmbient | kDiffuse | kSpecular | kBlinn | kPositional | kAttenuation | kSpot | kLocalViewer;
}  // namespace effect

// The effect set as a type, for `if constexpr`.
template <EffectMask M>
struct Effects {
  static constexpr EffectMask mask = M;
  static constexpr bool general = (M & effect::kGeneral) != 0;
  // has_*: the code for the effect is compiled in. In the general path everything is, and
  // whether the draw uses it is read at run time; in a specialised path the bit says.
  static constexpr bool has_ambient = general || (M & effect::kAmbient) != 0;
  static constexpr bool has_diffuse = general || (M & effect::kDiffuse) != 0;
  static constexpr bool has_specular = general || (M & effect::kSpecular) != 0;
  static constexpr bool has_positional = general || (M & effect::kPositional) != 0;
  static constexpr bool has_attenuation = general || (M & effect::kAttenuation) != 0;
  static constexpr bool has_spot = general || (M & effect::kSpot) != 0;
  static constexpr bool has_varying_color = general || (M & effect::kVaryingColor) != 0;
  // Choices, fixed at compile time in a specialised path (meaningless when general):
  static constexpr bool blinn = (M & effect::kBlinn) != 0;
  static constexpr bool local_viewer = (M & effect::kLocalViewer) != 0;
  // Raster options and the shading mode are always compile-time, general or not.
  static constexpr bool depth_test = (M & effect::kDepthTest) != 0;
  static constexpr bool dither = (M & effect::kDither) != 0;
  static constexpr bool flat = (M & effect::kShadeFlat) != 0;
  static constexpr bool gouraud = (M & effect::kShadeGouraud) != 0;
  static constexpr bool phong = (M & effect::kShadePhong) != 0;
  static constexpr bool cull_back = (M & effect::kCullBack) != 0;
  // Normals are needed when anything depends on the surface orientation.
  static constexpr bool needs_normals = has_diffuse || has_specular;
};

// The general path's mask for a draw whose minimal mask is `derived`: the shading mode and
// raster options kept, every lighting effect left to run time.
constexpr EffectMask general_mask(EffectMask derived) {
  return (derived & (effect::kShadingBits | effect::kDepthTest | effect::kDither | effect::kCullBack)) |
         effect::kGeneral;
}

}  // namespace fixshade
