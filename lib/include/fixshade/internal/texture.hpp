// SPDX-License-Identifier: MIT
// fixshade/internal/texture.hpp — texture sampling: the per-draw set-up, texel addressing,
// filtering and the combination with the lit colour (conventions: texture.hpp).
//
// Formats of the values involved:
//   u, v slots     level-0 texel coordinates ·2^kTexFrac, per source triangle shifted by whole
//                  texture periods on repeat axes (so repeating far from the origin loses
//                  nothing), saturated to ±kTexLimit (a triangle spanning more than 2^15 texels
//                  of one axis is drawn with its coordinates saturated there: a documented limit)
//   perspective    a u or v slot premultiplied by q/2^qshift (q = 2^28·w_min/w ∈ (0, 2^28]), the
//                  shift per triangle the smallest in [0, kTexQShift] that keeps |u·q/2^qshift|
//                  below 2^30 at its vertices: a triangle whose w varies 10^4-fold keeps ~16 bits
//                  of u at its far end instead of ~10 with the fixed kTexQShift
//   lit colour     c ∈ [0, 1] per channel ·2^16 (TexColor); replace uses c = 1 exactly
//   filtered texel RGB565 fields apart (Spread565) holding each channel ·2^kBilinearWeightBits
#pragma once

#include <cstdint>

#include "fixshade/features.hpp"
#include "fixshade/internal/imath.hpp"
#include "fixshade/internal/math.hpp"
#include "fixshade/texture.hpp"

namespace fixshade::internal {

inline constexpr int kTexFrac = 12;
inline constexpr int32_t kTexLimit = int32_t{1} << 27;  // |u|, |v| < 2^15 texels
inline constexpr int kTexQShift = 25;                   // |u·q| < 2^55, so |u·q/2^25| < 2^30
inline constexpr int kWeight = kBilinearWeightBits;     // 5: weights 0 .. 32
inline constexpr int kWeightOne = 1 << kWeight;

// ---- the per-draw set-up ----------------------------------------------------------------------

// One axis of one level: its size and how an integer texel index is wrapped onto it.
struct TexAxis {
  int32_t size;    // texels
  uint32_t mask;   // size − 1 when size is a power of two
  uint32_t recip;  // ceil(2^32/size): j mod size for 0 ≤ j < 2^18 by one product (wrap_index)
  int32_t bias;    // a multiple of size ≥ 2^16, added before the product so j ≥ 0
  bool pow2;
  Wrap wrap;
};

struct TexLevel {
  const uint8_t* texels;  // bytes (each format's reader casts)
  TexAxis s, t;
  int32_t row_bytes;  // bytes from one row to the next
  int32_t scale_s30;  // width_k·2^30/width_0, rounded: level-0 coordinates to this level's
  int32_t scale_t30;
  uint8_t log2_width;  // power-of-two widths (the fast loops): row of texel y at y << log2_width
  uint8_t index;       // k, this level's place in the chain
};

// Levels a prepared draw keeps: none without the texture feature, one without mipmaps (so a
// build that leaves them out does not pay their RAM in every Prepared).
inline constexpr int kStoredLevels =
    compiled(feature::kTexture) ? (compiled(feature::kMipmap) ? kMaxTextureLevels : 1) : 0;

struct TextureSetup {
  TexelFormat format = TexelFormat::kRgb565;
  TextureFilter filter = TextureFilter::kNearest;
  TextureFunction function = TextureFunction::kModulate;
  const uint16_t* palette = nullptr;
  uint8_t level_count = 0;
  bool fast = false;  // RGB565, powers of two, repeat on both axes: the masked span loops
  int32_t width0 = 0, height0 = 0;
  TexLevel levels[kStoredLevels > 0 ? kStoredLevels : 1] = {};
};

// Fills *out from a validated stage (stage.texture non-null, validate() == kOk).
void prepare_texture(const TextureStage& stage, TextureSetup* out);

// ---- addressing and texels --------------------------------------------------------------------

// Texel index i (any int32 in ±2^16) on axis a: clamped to [0, size) or wrapped modulo size.
// Exact: for 0 ≤ j < 2^18 and size ≤ 2^12, floor(j·recip/2^32) = floor(j/size).
inline int32_t wrap_index(const TexAxis& a, int32_t i) {
  if (a.wrap == Wrap::kClamp) return i < 0 ? 0 : (i >= a.size ? a.size - 1 : i);
  if (a.pow2) return static_cast<int32_t>(static_cast<uint32_t>(i) & a.mask);
  const uint32_t j = static_cast<uint32_t>(i + a.bias);
  const uint32_t quot = static_cast<uint32_t>(umul32x32(j, a.recip) >> 32);
  return static_cast<int32_t>(j - quot * static_cast<uint32_t>(a.size));
}

extern const uint16_t kGrey4Rgb565[16];  // grey4_rgb565 of 0..15 (texture_spans.cpp)

// The RGB565 colour of texel (x, y), both inside the level.
inline uint16_t texel(const TextureSetup& t, const TexLevel& l, int32_t x, int32_t y) {
  const uint8_t* row = l.texels + static_cast<intptr_t>(y) * l.row_bytes;
  switch (t.format) {
    case TexelFormat::kRgb565:
      return reinterpret_cast<const uint16_t*>(row)[x];
    case TexelFormat::kIndexed8:
      return t.palette[row[x]];
    case TexelFormat::kGrey4: {
      const uint8_t b = row[x >> 1];
      return kGrey4Rgb565[(x & 1) != 0 ? b >> 4 : b & 15];
    }
  }
  return 0;
}

// ---- filtering ----------------------------------------------------------------------------------

// RGB565 with its fields apart: g in bits 21..26, r in 11..15, b in 0..4. A field times a weight
// sum of 2^kWeight still fits below the next one (b·32 ≤ 992 < 2^11 − 2^10, r·32 < 2^10,
// g·32 < 2^11), so one 32-bit multiply weighs all three channels.
struct Spread565 {
  static constexpr uint32_t kMask = 0x07E0F81Fu;
  static constexpr uint32_t kHalf = (16u << 21) | (16u << 11) | 16u;  // ½ in each field ·32
  static constexpr uint32_t from(uint16_t c) { return (c | (uint32_t{c} << 16)) & kMask; }
};

// Bilinear weights of the point (uf, vf) (kWeight-bit fractions of a texel, 0 .. 31) over texels
// a (top left), b (right), c (below), d: each field is its channel ·32, exactly
//   round(round((a·(32 − uf) + b·uf)/32)·(32 − vf) + round((c·(32 − uf) + d·uf)/32)·vf)
// (the horizontal pairs rounded to whole LSB, the vertical blend kept with 5 fraction bits). Its
// error against the exact blend with the same quantised weights is ≤ ½ LSB per channel.
inline uint32_t bilinear(uint16_t a, uint16_t b, uint16_t c, uint16_t d, uint32_t uf, uint32_t vf) {
  const uint32_t top = Spread565::from(a) * (kWeightOne - uf) + Spread565::from(b) * uf;
  const uint32_t bot = Spread565::from(c) * (kWeightOne - uf) + Spread565::from(d) * uf;
  const uint32_t t = ((top + Spread565::kHalf) >> kWeight) & Spread565::kMask;
  const uint32_t o = ((bot + Spread565::kHalf) >> kWeight) & Spread565::kMask;
  return t * (kWeightOne - vf) + o * vf;
}

// Nearest: the texel's fields ·32, as bilinear returns them.
constexpr uint32_t nearest_spread(uint16_t c) {
  return Spread565::from(c) << kWeight;
}

// The lit colour of a textured pixel, each channel c ∈ [0, 1]·2^16 (0 .. 65536).
struct TexColor {
  uint32_t r, g, b;
};

// RGB565 of filtered texel f (fields ·32) times lit colour c: each channel
// round(t·c) for t = field/32 in LSB, exactly (products below 2^27).
inline uint16_t modulate(uint32_t f, const TexColor& c) {
  const uint32_t fb = f & 0x3FFu, fr = (f >> 11) & 0x3FFu, fg = f >> 21;
  constexpr uint32_t kRound = 1u << (16 + kWeight - 1);
  const uint32_t r = (fr * c.r + kRound) >> (16 + kWeight);
  const uint32_t g = (fg * c.g + kRound) >> (16 + kWeight);
  const uint32_t b = (fb * c.b + kRound) >> (16 + kWeight);
  return static_cast<uint16_t>((r << 11) | (g << 5) | b);
}

// The same value as LSB units with 16 fraction bits plus ½ ((k·c + ½)·2^16, the input of the
// ordered dither).
struct ModulatedUnits {
  int32_t r, g, b;
};
inline ModulatedUnits modulate_units(uint32_t f, const TexColor& c) {
  const uint32_t fb = f & 0x3FFu, fr = (f >> 11) & 0x3FFu, fg = f >> 21;
  constexpr uint32_t kHalf = 1u << 15;
  const auto u = [](uint32_t t, uint32_t cc) { return static_cast<int32_t>(((t * cc) >> kWeight) + kHalf); };
  return {u(fr, c.r), u(fg, c.g), u(fb, c.b)};
}

// ---- sampling -----------------------------------------------------------------------------------

// A point in one level, in that level's texels ·2^kTexFrac (bilinear: already moved by −½ texel).
// The filtered texel there (fields ·32), for any format, size and wrap.
uint32_t sample(const TextureSetup& t, const TexLevel& l, int32_t u, int32_t v);

// Level-0 coordinate a on axis scale (scale30 = size_k·2^30/size_0) → level k, and the −½ texel
// of bilinear. Error ≤ |a|·2^-31 + ½ raw unit.
inline int32_t to_level(int32_t a, int32_t scale30, bool bilinear_filter) {
  const int64_t p = mul64_setup(a, scale30);  // Armv6-M: the product's one out-of-line copy
  const int32_t k = static_cast<int32_t>((p + (int64_t{1} << 29)) >> 30);
  return bilinear_filter ? k - (1 << (kTexFrac - 1)) : k;
}

// ---- perspective --------------------------------------------------------------------------------

// 1/q for q in [1, 2^31): a corrected slot, premultiplied by q/2^qshift (qshift in [0,
// kTexQShift], per triangle), is a = A·2^qshift/q = round(A·r / 2^shift).
struct QRecip {
  uint32_t r;  // 2^62/(q·2^z), z = clz(q): in (2^30, 2^31)
  int shift;   // 62 − qshift − z, in [6, 62]
};
inline QRecip q_recip(int32_t q, int qshift = kTexQShift) {
  const uint32_t uq = q < 1 ? 1u : static_cast<uint32_t>(q);  // q ≤ 0 only by rounding outside
  const int z = math_detail::clz32(uq);
  return {recip62(uq << z), 62 - qshift - z};
}
// A·2^qshift/q, rounded, saturated to ±kTexLimit. Error ≤ |a|·2^-30 + ½ raw unit (recip62 is
// within 2 units of 2^62/(q·2^z)).
inline int32_t q_correct(int32_t a, QRecip r) {
  // r < 2^31 (recip62), |a| < 2^30. Armv6-M: mul64_setup's one out-of-line copy of the product.
  const int64_t p = mul64_setup(a, static_cast<int32_t>(r.r));
  const int64_t v = (p + (int64_t{1} << (r.shift - 1))) >> r.shift;
  return v > kTexLimit ? kTexLimit : (v < -kTexLimit ? -kTexLimit : static_cast<int32_t>(v));
}

}  // namespace fixshade::internal
