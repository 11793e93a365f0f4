// SPDX-License-Identifier: MIT
// fixshade/internal/raster.hpp — the per-triangle pipeline and the span loops.
//
// Per triangle: trivial reject by outcodes; back-face culling and band rejection on the
// snapped screen vertices; lighting of the source triangle (flat: once, Gouraud: per vertex on
// first use, Phong: per pixel); clipping against near, far and the guard band in homogeneous
// space (Sutherland–Hodgman, weights kept as Q2.30 barycentrics of the source triangle) for
// triangles that cross them; set-up of exact edges (scanline.hpp) and of the varyings' planes
// (setup.hpp); then a walk down the rows that steps each varying along the left edge and
// across each span. Only the span passes and their set-up are compiled per shading mode
// (untextured colour, untextured Phong, textured colour, textured Phong); the triangle loop,
// clipping and lighting of the source triangle are shared, the mode chosen per draw.
//
// The varyings (their names and formats: varyings.hpp) are raw int32 values stepped with wrapping
// arithmetic. The packed Gouraud colour word (PackedColor) holds all three colour channels with
// their fractions, so a span steps them with one add per pixel.
#pragma once

#include <cstdint>

#include "fixshade/buffer.hpp"
#include "fixshade/internal/lighting.hpp"
#include "fixshade/internal/scanline.hpp"
#include "fixshade/internal/setup.hpp"
#include "fixshade/internal/texture.hpp"
#include "fixshade/internal/varyings.hpp"
#include "fixshade/internal/vertex.hpp"
#include "fixshade/precision.hpp"
#include "fixshade/render.hpp"

namespace fixshade::internal {

inline constexpr int kDepthFrac = BuildPrecision::depth_frac_bits;
inline constexpr int kColorFrac = BuildPrecision::color_frac_bits;
inline constexpr int kChunk = BuildPrecision::color_chunk;
inline constexpr bool kPacked = BuildPrecision::color_packed;
inline constexpr precision::Perspective kPersp = BuildPrecision::perspective;
inline constexpr bool kPerspOn = kPersp != precision::Perspective::kAffine;
inline constexpr int kPerspSpan = BuildPrecision::perspective_span;
inline constexpr int kQBits = 28;  // q = 2^28·w_min/w ∈ (0, 2^28] per triangle

// ---- colour formats ------------------------------------------------------------------------

// 4×4 Bayer matrix, [py & 3][px & 3].
inline constexpr uint8_t kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

// A colour in LSB units with 16 fraction bits: (k·c + ½)·2^16, k = 31, 63, 31.
struct ColorUnits {
  int32_t r, g, b;
};
// From linear Rgb in [0, 1] (Q16.16, 0 .. 65536): exact.
constexpr ColorUnits to_units(Rgb c) {
  return {c.r.raw() * 31 + 32768, c.g.raw() * 63 + 32768, c.b.raw() * 31 + 32768};
}
// RGB565 of units: the integer parts, i.e. round(k·c).
constexpr uint16_t pack565(ColorUnits u) {
  return static_cast<uint16_t>(((static_cast<uint32_t>(u.r) >> 16) << 11) | ((static_cast<uint32_t>(u.g) >> 16) << 5) |
                               (static_cast<uint32_t>(u.b) >> 16));
}
// Dithered RGB565: min(k, floor(k·c + (B + ½)/16)), from units with `frac` fraction bits.
// Armv6-M: out of line, one copy for the span loops that dither (the parts with the least flash).
template <int kFrac>
FIXSHADE_V6M_OUTLINE constexpr uint16_t pack565_dither(int32_t r, int32_t g, int32_t b, int32_t px, int32_t py) {
  // (B + ½)/16 − ½ in units of 2^-frac.
  const int32_t off = ((2 * kBayer[py & 3][px & 3] + 1) * 2048 - 32768) >> (16 - kFrac);
  auto q = [off](int32_t v, int32_t mx) {
    const int32_t t = (v + off) >> kFrac;
    return t < 0 ? 0 : (t > mx ? mx : t);
  };
  return static_cast<uint16_t>((q(r, 31) << 11) | (q(g, 63) << 5) | q(b, 31));
}
// RGB565 of units with `frac` fraction bits (the integer parts).
template <int kFrac>
constexpr uint16_t pack565_frac(int32_t r, int32_t g, int32_t b) {
  return static_cast<uint16_t>(((static_cast<uint32_t>(r) >> kFrac) << 11) |
                               ((static_cast<uint32_t>(g) >> kFrac) << 5) | (static_cast<uint32_t>(b) >> kFrac));
}

// The packed colour word W: all three channels with their fractions,
//   bits 26..31 g (6 bits)  21..25 g fraction (5)
//   bits 16..20 r (5 bits)  10..15 r fraction (6)
//   bits  5..9  b (5 bits)   0..4  b fraction (5)
// so pixel = (Y >> 5) | (Y >> 21) with Y = W & kMask (pixel() below), and one 32-bit add steps all three.
// Each field holds k·c + ½ ∈ [½, k + ½] LSB, inside its [0, k + 1) capacity with ½ LSB margin on
// both sides; within a chunk of kChunk pixels the rounded steps drift by at most kChunk·2^-6 ≤
// ¼ LSB, so no field ever borrows or carries into its neighbour. Vertices keep their lit colour
// in this form (PreparedVertex::color): 1/64 (r) and 1/32 (g, b) LSB resolution.
struct PackedColor {
  static constexpr uint32_t kMask = 0xFC1F03E0u;
  static constexpr uint32_t pack(uint32_t r, uint32_t g, uint32_t b) {  // units, 16 fraction bits
    return ((g >> 11) << 21) + ((r >> 10) << 10) + (b >> 11);
  }
  static constexpr uint32_t pack(ColorUnits u) {
    return pack(static_cast<uint32_t>(u.r), static_cast<uint32_t>(u.g), static_cast<uint32_t>(u.b));
  }
  static constexpr ColorUnits units(uint32_t w) {  // back to 16 fraction bits
    return {static_cast<int32_t>(((w >> 10) & 0x7FFu) << 10), static_cast<int32_t>((w >> 21) << 11),
            static_cast<int32_t>((w & 0x3FFu) << 11)};
  }
  // y = (W >> 5) & (kMask >> 5) holds r at 11..15, b at 0..4 and g at 21..26, so the low half of
  // y | (y >> 16) is the pixel: two instructions on a core with shifted operands.
  static constexpr uint32_t kPixelMask = kMask >> 5;
  static constexpr uint16_t pixel(uint32_t w) {
    const uint32_t y = (w >> 5) & kPixelMask;
    return static_cast<uint16_t>(y | (y >> 16));
  }
};

// ---- the draw's destination ------------------------------------------------------------------

struct RowPointers {
  uint16_t* color;
  uint16_t* depth;
  intptr_t color_stride, depth_stride;
  int32_t band_y;
  uint16_t* color_row(int32_t row) const { return color + static_cast<intptr_t>(row - band_y) * color_stride; }
  uint16_t* depth_row(int32_t row) const { return depth + static_cast<intptr_t>(row - band_y) * depth_stride; }
};

// What every triangle of a raster() call shares.
struct RasterContext {
  const Prepared* p;
  RowPointers rows;
  int32_t width;
  int32_t row_begin, row_end;  // the band's rows
  bool depth_test, dither, cull;
  uint32_t covered = 0;
  uint32_t drawn = 0;
  // The flags as the compiled feature set allows them: constant where a feature is compiled
  // out, so that code for the other case is not linked.
  bool dithered() const { return compiled(feature::kDither) && dither; }
  bool tested() const { return !compiled(feature::kNoDepthTest) || depth_test; }
};

// ---- span loops --------------------------------------------------------------------------------

// One colour, depth from the plane (or none).
inline void span_constant(uint16_t* cp, uint16_t* zp, int32_t n, uint32_t z, uint32_t dz, uint16_t c, bool depth_test) {
  if (!compiled(feature::kNoDepthTest) || depth_test) {
    uint16_t* const ze = zp + n;
    uint16_t* const ce = cp + n;
    for (intptr_t k = -static_cast<intptr_t>(n); k != 0; ++k) {
      const uint32_t zv = z >> kDepthFrac;  // z < 2^30, so zv < 2^16
      if (zv < ze[k]) {
        ze[k] = static_cast<uint16_t>(zv);
        ce[k] = c;
      }
      z += dz;
    }
  } else {
    for (int32_t k = 0; k < n; ++k) cp[k] = c;
  }
}

// Packed Gouraud: the per-pixel steps of a triangle.
struct PackedSteps {
  uint32_t dz;                         // depth per pixel
  uint32_t dw;                         // the packed colour: each channel's step rounded to its field
  uint32_t r_chunk, g_chunk, b_chunk;  // the exact colour steps over kChunk pixels
};
inline PackedSteps make_packed_steps(int32_t dz, int32_t dr, int32_t dg, int32_t db) {
  PackedSteps s;
  s.dz = static_cast<uint32_t>(dz);
  s.dw = (static_cast<uint32_t>((dg + (1 << 10)) >> 11) << 21) + (static_cast<uint32_t>((dr + (1 << 9)) >> 10) << 10) +
         static_cast<uint32_t>((db + (1 << 10)) >> 11);
  s.r_chunk = static_cast<uint32_t>(dr) * kChunk;
  s.g_chunk = static_cast<uint32_t>(dg) * kChunk;
  s.b_chunk = static_cast<uint32_t>(db) * kChunk;
  return s;
}

// A packed Gouraud span of n ≥ 1 pixels from zp/cp on with the depth test (GL_LESS): depth z
// and r, g, b (16 fraction bits) at the first pixel, stepping by s.dz and s.dw; the packed word
// restarts from the exact r, g, b every kChunk pixels (truncated = round of k·c); z stays below
// 2^(16+kDepthFrac) over the span. room ≥ n pixels of the row lie from cp/zp on: the loop may
// read and rewrite, unchanged, those past the span (x86's SSE2 loop ends a span with a whole
// block of 8 where the row has them). Compiled once, out of line (raster.cpp): the loop then has
// every register of the core to itself. Not compiled for Armv6-M at -O1 and above (except -Os),
// whose rasterizer inlines its assembly loop and never calls it (only the host tests do).
void packed_span(uint16_t* cp, uint16_t* zp, int32_t n, int32_t room, uint32_t z, uint32_t r, uint32_t g, uint32_t b,
                 const PackedSteps& s);

// A packed Gouraud span, with or without the depth test.
inline void span_packed(uint16_t* cp, uint16_t* zp, int32_t n, uint32_t z, uint32_t r, uint32_t g, uint32_t b,
                        const PackedSteps& s, bool depth_test) {
  if (!compiled(feature::kNoDepthTest) || depth_test) {
    packed_span(cp, zp, n, n, z, r, g, b, s);
    return;
  }
  for (;;) {
    const int32_t c = n < kChunk ? n : kChunk;
    uint32_t w = PackedColor::pack(r, g, b);
    for (int32_t k = 0; k < c; ++k, w += s.dw) cp[k] = PackedColor::pixel(w);
    n -= c;
    if (n <= 0) return;
    cp += c;
    r += s.r_chunk, g += s.g_chunk, b += s.b_chunk;
  }
}

// ---- perspective correction ----------------------------------------------------------------

// a = (a·q)·2^28/q: the corrected value of a premultiplied varying.
inline int32_t perspective_correct(int32_t aq, int32_t q) {
  if (q <= 0) return aq;  // outside the triangle by rounding only; keep it finite
  return static_cast<int32_t>((int64_t{aq} << kQBits) / q);
}

// ---- row walking -------------------------------------------------------------------------------
//
// A triangle is drawn in two passes over batches of rows, so that each pass has few live values
// (a Cortex-M has 8 to 13 registers for them): the edge pass (RowWalker, compiled once) walks
// the two edges and records each row's covered columns; the span pass (per shading mode) draws
// them, each varying taken from its plane at the row's first covered pixel as
// base(row) + x0·dx, base stepping by dy per row — the plane's value exactly (mod 2^32), so a
// band started mid-triangle draws what a full-frame walk would.

inline constexpr int kRowBatch = 32;

// Rows [row0, row0 + n) of a triangle: row row0 + i covers columns [x0[i], x1[i]) (empty when
// x0[i] ≥ x1[i]), already clipped to [0, width).
struct RowBatch {
  int32_t row0 = 0;
  int n = 0;
  int16_t x0[kRowBatch], x1[kRowBatch];
};

// The edge pass over the rows of a screen triangle inside [row_begin, row_end).
class RowWalker {
 public:
  // False when the triangle covers no row of the band.
  bool start(const scanline::Triangle& t, int32_t row_begin, int32_t row_end, int32_t width);
  // The next batch of rows (false when none is left); adds its covered pixels to *covered.
  bool next(RowBatch* b, uint32_t* covered);
  // The same, not counting: defined only for Armv7-M's packed spans (they count their own).
  bool next(RowBatch* b);
  int32_t first_row() const { return lo_; }

  // For a caller that walks the rows itself (a fused edge and span loop): the edges at
  // first_row(), which stay valid up to split(); at split() (if it is before end()) the short
  // edge changes, and switch_short() sets it up there.
  scanline::Edge& left() { return left_; }
  scanline::Edge& right() { return right_; }
  int32_t end() const { return hi_; }
  int32_t split() const { return lo_ < t_->row_mid && t_->row_mid < hi_ ? t_->row_mid : hi_; }
  void switch_short() {
    scanline::start_edge(t_->long_left ? right_ : left_, t_->x[1], t_->y[1], t_->x[2], t_->y[2], t_->row_mid);
  }

 private:
  template <bool kCount>
  bool next_rows(RowBatch* b, uint32_t* covered);
  scanline::Edge left_, right_;
  const scanline::Triangle* t_ = nullptr;
  int32_t row_ = 0, lo_ = 0, hi_ = 0, width_ = 0;
};

// A varying's value at column 0 of the current row: base + x·dx is its value at column x.
struct RowValue {
  uint32_t base, dx, dy;
  void start(const Plane& pl, const TriangleGradients& g, int32_t row) {
    dx = static_cast<uint32_t>(pl.dx);
    dy = static_cast<uint32_t>(pl.dy);
    base = static_cast<uint32_t>(pl.at(0, row, g.px_ref, g.py_ref));
  }
  uint32_t at(int32_t x) const { return base + static_cast<uint32_t>(x) * dx; }
};

// Draws the rows of triangle t with shader sh: sh.start(first_row) once, then sh.rows(batch)
// for each batch. Returns the covered pixels.
template <typename Shader>
uint32_t walk_rows(const scanline::Triangle& t, const RasterContext& ctx, Shader& sh) {
  RowWalker w;
  if (!w.start(t, ctx.row_begin, ctx.row_end, ctx.width)) return 0;
  sh.start(w.first_row());
  uint32_t covered = 0;
  RowBatch b;
  while (w.next(&b, &covered)) sh.rows(b);
  return covered;
}

// Packed Gouraud: everything the span pass of one triangle reads. A varying's value at pixel
// (x, row) is a + x·dx + row·dy (modulo 2^32: the plane's value exactly).
struct PackedTriangle {
  struct Linear {
    uint32_t a, dx, dy;
  } v[4];           // depth, r, g, b (in this order, so a core with load-multiple reads each in one go)
  uint16_t* color;  // the band's first row
  uint16_t* depth;
  intptr_t color_stride, depth_stride;
  int32_t band_y;  // the frame row of the band's first row
  PackedSteps steps;
  bool depth_test;
};

// The span pass of a packed Gouraud triangle over one batch of rows (RowWalker, on cores whose
// span loop needs every register: raster.cpp).
// Returns the pixels the batch covers.
uint32_t packed_rows(const PackedTriangle& t, const RowBatch& batch);

struct PackedShader {
  PackedTriangle tri;
  // constant ≠ nullptr (Armv6-M's constant colour; other cores never pass it): a constant colour,
  // its units (16 fraction bits, as color_packed requires) with zero steps, so the packed word is
  // pack565(*constant) at every pixel; pl's colour planes are not read.
  PackedShader(const RasterContext& ctx, const TriangleGradients& g, const Slots<Plane>& pl,
               [[maybe_unused]] const ColorUnits* constant = nullptr) {
    if constexpr (kCompactCode) {
      const auto linear = [&g](const Plane& p) {
        return PackedTriangle::Linear{static_cast<uint32_t>(p.at(0, 0, g.px_ref, g.py_ref)),
                                      static_cast<uint32_t>(p.dx), static_cast<uint32_t>(p.dy)};
      };
      tri.v[0] = linear(pl.depth);
      if (constant != nullptr) {
        tri.v[1] = {static_cast<uint32_t>(constant->r), 0, 0};
        tri.v[2] = {static_cast<uint32_t>(constant->g), 0, 0};
        tri.v[3] = {static_cast<uint32_t>(constant->b), 0, 0};
        tri.steps = make_packed_steps(pl.depth.dx, 0, 0, 0);
      } else {
        tri.v[1] = linear(pl.r);
        tri.v[2] = linear(pl.g);
        tri.v[3] = linear(pl.b);
        tri.steps = make_packed_steps(pl.depth.dx, pl.r.dx, pl.g.dx, pl.b.dx);
      }
    } else {
      const Plane* const src[4] = {&pl.depth, &pl.r, &pl.g, &pl.b};
      for (int i = 0; i < 4; ++i)
        tri.v[i] = {static_cast<uint32_t>(src[i]->at(0, 0, g.px_ref, g.py_ref)), static_cast<uint32_t>(src[i]->dx),
                    static_cast<uint32_t>(src[i]->dy)};
    }
    tri.color = ctx.rows.color;
    tri.depth = ctx.rows.depth;
    tri.band_y = ctx.rows.band_y;
    tri.color_stride = ctx.rows.color_stride;
    tri.depth_stride = ctx.rows.depth_stride;
    if constexpr (!kCompactCode) tri.steps = make_packed_steps(pl.depth.dx, pl.r.dx, pl.g.dx, pl.b.dx);
    tri.depth_test = ctx.depth_test;
  }
};

// ---- textured spans ------------------------------------------------------------------------------

inline constexpr precision::Perspective kTexPersp = BuildPrecision::texture_perspective;
// Pixels between two exactly computed texture coordinates (linear in between).
inline constexpr int kTexSegment =
    kTexPersp == precision::Perspective::kExact ? 1 : BuildPrecision::texture_perspective_span;

// Everything the span pass of a textured triangle reads. A value at pixel (x, row) is
// a + x·dx + row·dy (modulo 2^32). u, v: texture coordinates (varyings.hpp), premultiplied by
// q/2^q_shift when `perspective`; r, g, b: the lit colour, TexColor units, premultiplied the same
// way when `color_perspective`.
struct TexturedTriangle {
  using Linear = PackedTriangle::Linear;
  struct Range {
    int32_t lo, hi;
  };
  Linear z, u, v, q, r, g, b;
  Range ru, rv;  // the vertices' u, v: a covered pixel's exact value lies inside (slivers clamp to it)
  uint16_t* color;
  uint16_t* depth;
  intptr_t color_stride, depth_stride;
  int32_t band_y;
  const TextureSetup* tex;
  int level;    // the mipmap level of the whole triangle, or −1: chosen per span
  int q_shift;  // the premultiplication's shift (internal/texture.hpp), in [0, kTexQShift]
  bool perspective, color_perspective;
  bool depth_test, dither, clamped;
};

// The span loops: RGB565 powers of two repeating on both axes, nearest or bilinear (no dither, no
// slivers), and one loop for everything else. Compiled once each, out of line (texture_spans.cpp).
enum class TexLoop : uint8_t { kFastNearest, kFastBilinear, kGeneric };
template <TexLoop L>
void textured_rows(const TexturedTriangle& t, const RowBatch& batch);

// The values a textured span interpolates, at one pixel: u, v in the level's texels ·2^kTexFrac
// (moved by −½ texel for bilinear), the lit colour in TexColor units (0 .. 65536).
struct TexPoint {
  int32_t u, v;
  int32_t r, g, b;
};
// The exact point at pixel (x, row) on level lv (for per-pixel shading: Phong).
TexPoint textured_point(const TexturedTriangle& t, const TexLevel& lv, int32_t x, int32_t row);
// The mipmap level of the span starting at pixel (x, row), from the derivatives there.
int textured_span_level(const TexturedTriangle& t, int32_t x, int32_t row);

// The mipmap level for derivatives rho (level-0 texels per pixel ·2^kTexFrac, ≥ 0): 0 for
// ρ ≤ √2, else ceil(log2 ρ + ½) − 1 (texture.hpp), at most count − 1. Exact (integer compare of ρ²).
inline int mip_level(uint32_t rho, int count) {
  if (rho <= (1u << kTexFrac)) return 0;
  const int m = 31 - math_detail::clz32(rho);  // 2^m ≤ ρ < 2^(m+1)
  int d = m - kTexFrac;
  if (uint64_t{rho} * rho > (uint64_t{1} << (2 * m + 1))) ++d;
  return d < count - 1 ? d : count - 1;
}

}  // namespace fixshade::internal
