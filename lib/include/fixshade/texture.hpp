// SPDX-License-Identifier: MIT
// fixshade/texture.hpp — textures that stay in flash, and the texture stage of a draw.
//
// Conventions (those of OpenGL 1.x):
//   Texture coordinates (s, t) are per mesh vertex (Mesh::texcoords), Q16.16, in units of the
//   whole texture: s = 0 is the left edge of texel column 0, s = 1 the right edge of column
//   width − 1; t = 0 is the first row in memory (an image file whose first row is its top is
//   flipped when loaded for OBJ's bottom-up v, as the host tools do). Texel (i, j) covers
//   [i, i + 1) × [j, j + 1) in texel units u = s·width, v = t·height; its centre is (i + ½, j + ½).
//   Nearest picks the texel containing (u, v); bilinear weighs the four texels around
//   (u − ½, v − ½) by the fraction of that point, quantised to 1/32 texel (kBilinearWeightBits).
//   Wrap per axis: repeat (the texture tiles the plane) or clamp (clamp to edge: GL's
//   CLAMP_TO_EDGE, the edge texels extend outward).
//   Mipmaps: level k is max(1, floor(width/2^k)) × max(1, floor(height/2^k)) texels, at most
//   kMaxTextureLevels levels. The level is chosen per span, from the screen-space derivatives of
//   (u, v) at the span's first pixel: ρ = max(|∂u/∂x|, |∂u/∂y|, |∂v/∂x|, |∂v/∂y|) in level-0
//   texels per pixel, λ = log2 ρ, level = 0 for λ ≤ ½, else ceil(λ + ½) − 1, at most the last
//   (GL's NEAREST_MIPMAP_NEAREST and LINEAR_MIPMAP_NEAREST). Per span rather than per triangle,
//   because one large floor triangle in steep perspective spans many levels; per span and not
//   per pixel, because the level then costs nothing in the pixel loop.
//   Combination with the lit colour (TextureFunction): modulate (lit colour × texel, each channel
//   in [0, 1]) or replace (the texel; for these opaque formats GL's decal is the same).
//
// Formats (the texel arrays are const and never copied, so they stay in flash):
//   kRgb565    one uint16 per texel, the framebuffer's format
//   kIndexed8  one uint8 per texel, an index into `palette` (256 RGB565 entries, so every byte is a
//              valid index: unused entries are padding)
//   kGrey4     two texels per byte, the first in the low nibble; rows start on a byte; grey level
//              g in 0..15 is the RGB565 colour (round(31g/15), round(63g/15), round(31g/15))
// A texture may have any size from 1×1 to kMaxTextureDim per side; a power-of-two size on both
// axes with repeat on both takes the fast path (a mask instead of a wrap).
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/config.hpp"
#include "fixshade/fixed.hpp"
#include "fixshade/status.hpp"

namespace fixshade {

inline constexpr int kMaxTextureDim = 4096;
inline constexpr int kMaxTextureLevels = 13;  // 4096 → 1
inline constexpr int kBilinearWeightBits = 5;

enum class TexelFormat : uint8_t { kRgb565, kIndexed8, kGrey4 };
enum class Wrap : uint8_t { kRepeat, kClamp };
enum class TextureFilter : uint8_t { kNearest, kBilinear };
enum class TextureFunction : uint8_t { kModulate, kReplace };

// Texture coordinates of a vertex, Q16.16 in units of the whole texture.
struct TexCoord {
  Q16_16 s, t;
};

// One level of a texture: width × height texels, rows packed one after another.
struct TextureLevel {
  const void* texels = nullptr;
  uint16_t width = 0;
  uint16_t height = 0;
};

struct Texture {
  TexelFormat format = TexelFormat::kRgb565;
  const TextureLevel* levels = nullptr;  // level_count levels, level 0 first
  uint8_t level_count = 1;               // 1: no mipmaps
  const uint16_t* palette = nullptr;     // kIndexed8: 256 RGB565 entries
  Wrap wrap_s = Wrap::kRepeat;
  Wrap wrap_t = Wrap::kRepeat;
  TextureFilter filter = TextureFilter::kBilinear;

  // kBadTexture for null arrays, a level of the wrong size (see the chain above), sizes outside
  // [1, kMaxTextureDim], more than kMaxTextureLevels levels, a kIndexed8 texture without a
  // palette, an unknown format, wrap or filter. Reads no texel (prepare() calls it per draw).
  [[nodiscard]] Status validate() const;
};

// The texture stage of a draw: no texture (the default) or one texture and how it combines with
// the lit colour.
struct TextureStage {
  const Texture* texture = nullptr;
  TextureFunction function = TextureFunction::kModulate;
};

// RGB565 of grey level g in 0..15 (kGrey4).
constexpr uint16_t grey4_rgb565(uint32_t g) {
  const uint32_t r = (31 * g + 7) / 15, gg = (63 * g + 7) / 15;
  return static_cast<uint16_t>((r << 11) | (gg << 5) | r);
}

}  // namespace fixshade
