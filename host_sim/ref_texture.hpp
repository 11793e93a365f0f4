// SPDX-License-Identifier: MIT
// host_sim/ref_texture.hpp — texture sampling for the double reference: one obviously correct
// form of each rule of texture.hpp, in double.
//
// Same algorithm (the library's rules, exact arithmetic): the level from ρ by GL's
// nearest-mipmap rule; nearest: the texel containing (u, v) = (s·width_k, t·height_k); bilinear:
// the four texels around (u − ½, v − ½) weighed by that point's fraction quantised down to
// 1/32 (the algorithm's weight precision), blended exactly. Colours are RGB565 texels as
// linear values in [0, 1] (channel / 31 or / 63).
// Ideal: the texture's level 0, as a grid of constant-coloured texels, averaged exactly over the
// pixel's footprint (the preimage of the pixel square), approximated by n × n stratified point
// samples of the perspective-correct mapping (n from the footprint's size).
#pragma once

#include <functional>

#include "fixshade/features.hpp"
#include "scene.hpp"

namespace fixshade::host {

struct TexRgb {
  double r = 0, g = 0, b = 0;
};

// Texel (i, j) of level k, wrapped or clamped per axis.
TexRgb ref_texel(const TextureD& t, int k, long i, long j);

// The filtered texture at (s, t) on level k, by the texture's filter.
TexRgb ref_sample(const TextureD& t, int k, double s, double tt);

// The level for ρ (level-0 texels per pixel).
int ref_mip_level(const TextureD& t, double rho);

// The box-filtered level 0 over the pixel [x, x + 1) × [y, y + 1) (screen coordinates, pixel
// centres at + ½), st(sx, sy, &s, &t) the perspective-correct texture coordinates at a screen
// point; rho (texels per pixel at the centre) sets the sample count: n = clamp(⌈4ρ⌉, 4, 32).
TexRgb ref_ideal(const TextureD& t, double x, double y, double rho,
                 const std::function<void(double, double, double*, double*)>& st);

// The features a mesh's texture stage calls for, from the scene as loaded: texture, and
// texture_bilinear, texture_formats (not RGB565) and mipmap (more than one level) from its
// texture; 0 for an untextured mesh. A texture that replaces the lit colour calls for no
// lighting feature (ref_draw_features).
FeatureMask ref_texture_features(const SceneD& scene, const MeshD& mesh);
// A mesh's features besides its shading mode and dither: lit_features (ref_lighting_features)
// unless its texture replaces the lit colour, and ref_texture_features.
FeatureMask ref_draw_features(const SceneD& scene, const MeshD& mesh, FeatureMask lit_features);

}  // namespace fixshade::host
