// SPDX-License-Identifier: MIT
// fixshade/internal/pipeline.hpp — the per-triangle pipeline, templated on the effect set.
//
// raster_impl<M> is instantiated once per compiled effect set (effect_sets.cpp). Per
// triangle: trivial reject by outcodes; clipping against near, far and the guard band in
// homogeneous space (Sutherland–Hodgman, weights kept as Q2.30 barycentrics of the source
// triangle); culling by the snapped screen-space area; exact edges (raster.hpp); attribute
// gradients; spans shaded per the shading mode.
//
// Interpolants (all screen-linear, int32, wrapping arithmetic; a value at pixel (px, py) is
// A_ref + (px − px_ref)·Gx + (py − py_ref)·Gy, so rounding errors never accumulate across
// rows, and within a span they grow by at most ½ raw unit per pixel):
//   depth  depth·2^F + 2^(F−1) (F = kDepthFrac, so >> F rounds), in [2^(F−1), 65535.5·2^F]
//          ⊂ [0, 2^30]: the drift of ½ raw unit per pixel can never wrap it
//   colour (31·r + ½)·2^C for r and b, (63·g + ½)·2^C for g (C = kColorFrac): LSB units
//   normal Q2.14 components ·2^16 (Phong)
//   eye    Q16.16 raw (Phong)
// Gouraud spans use a packed colour word (see span_packed): one add per pixel for all three
// channels, restarted exactly from the wide values every kChunk pixels.
#pragma once

#include <cstdint>

#include "fixshade/buffer.hpp"
#include "fixshade/effects.hpp"
#include "fixshade/internal/imath.hpp"
#include "fixshade/lighting.hpp"
#include "fixshade/math.hpp"
#include "fixshade/precision.hpp"
#include "fixshade/raster.hpp"
#include "fixshade/render.hpp"

namespace fixshade::internal {

inline constexpr uint8_t kClipNear = 1, kClipFar = 2, kClipLeft = 4, kClipRight = 8, kClipBottom = 16, kClipTop = 32;

void project_vertex(const Prepared& p, PreparedVertex& v);
void compute_eye(const Prepared& p, PreparedVertex& v);
uint8_t outcode(const int32_t c[4], int32_t guard);
EffectMask derive_mask(const Prepared& p, const DrawOptions& o);
RasterFn find_instantiation(EffectMask want, EffectMask* chosen);

inline constexpr int kMaxAttr = 8;                          // depth + 6 Phong attributes + 1/w (perspective)
inline constexpr int kChunk = BuildPrecision::color_chunk;  // packed Gouraud restart interval, pixels
inline constexpr bool kPacked = BuildPrecision::color_packed;
inline constexpr int kDepthFrac = BuildPrecision::depth_frac_bits;
inline constexpr precision::Perspective kPersp = BuildPrecision::perspective;
inline constexpr bool kPerspOn = kPersp != precision::Perspective::kAffine;
inline constexpr int kPerspSpan = BuildPrecision::perspective_span;
inline constexpr int kQBits = 28;  // q = 2^28·w_min/w ∈ (0, 2^28] per triangle
static_assert(!(kPacked && kPerspOn), "perspective-correct colour needs the wide colour path");
inline constexpr int kColorFrac = BuildPrecision::color_frac_bits;
static_assert(!kPacked || kColorFrac == 16, "the packed colour word is derived from 16-bit fractions");

// 4×4 Bayer matrix, [py & 3][px & 3].
inline constexpr uint8_t kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

// A vertex of the (possibly clipped) polygon being drawn.
struct ClipVertex {
  int32_t c[4];     // clip coordinates, Q16.16
  int32_t bary[3];  // Q2.30 weights of the source triangle's vertices, sum 2^30
};

// v modulo 2^32 as int32, telling whether it did not fit. Interpolants are evaluated with
// wrapping arithmetic, so A_ref + Δx·Gx + Δy·Gy is exact modulo 2^32 even when a sliver's
// gradients exceed int32 — and the value at a covered pixel centre fits, so it is exact.
inline int32_t wrap32(int64_t v, bool* huge) {
  if (v > INT32_MAX || v < INT32_MIN) *huge = true;
  return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(v)));
}

// Linear colour in [0, 65536] → (k·c + ½)·2^C with k = 31 or 63 (LSB units, C = kColorFrac
// fraction bits; truncated when C < 16).
inline int32_t to_lsb_units(int32_t c, int32_t k) {
  return (c * k + (1 << 15)) >> (16 - kColorFrac);
}

// RGB565 from colour in LSB units (to_lsb_units): the integer parts.
inline uint16_t pack565_units(int32_t r, int32_t g, int32_t b) {
  return static_cast<uint16_t>(((static_cast<uint32_t>(r) >> kColorFrac) << 11) |
                               ((static_cast<uint32_t>(g) >> kColorFrac) << 5) |
                               (static_cast<uint32_t>(b) >> kColorFrac));
}

// RGB565 from linear Rgb [0, 1]: round(31·r) etc.
inline uint16_t pack565(Rgb c) {
  return pack565_units(to_lsb_units(c.r.raw(), 31), to_lsb_units(c.g.raw(), 63), to_lsb_units(c.b.raw(), 31));
}

// Dithered 565 from LSB units (see to_lsb_units): min(max, floor(k·c + (B + ½)/16)).
inline uint16_t pack565_dither(int32_t r, int32_t g, int32_t b, int32_t px, int32_t py) {
  // (B+½)/16 − ½ in units of 2^-C.
  const int32_t off = ((2 * kBayer[py & 3][px & 3] + 1) * 2048 - 32768) >> (16 - kColorFrac);
  auto q = [off](int32_t v, int32_t mx) {
    int32_t t = (v + off) >> kColorFrac;
    return t < 0 ? 0 : (t > mx ? mx : t);
  };
  return static_cast<uint16_t>((q(r, 31) << 11) | (q(g, 63) << 5) | q(b, 31));
}

// Per-triangle setup shared by all span kinds.
struct TriangleSetup {
  int32_t x[3], y[3];  // snapped screen vertices
  int32_t px_ref, py_ref;
  int n_attr = 0;
  int32_t a_ref[kMaxAttr];
  int32_t gx[kMaxAttr], gy[kMaxAttr];
  int32_t a_min[kMaxAttr], a_max[kMaxAttr];
  // Some gradient or reference value exceeded int32 (a sliver): the values are still exact
  // modulo 2^32, but the packed colour word cannot be derived, so spans take the wide path,
  // which also clamps every value to the vertices' range.
  bool clamped = false;

  // Packed Gouraud constants (span_packed), set by setup_packed().
  uint32_t dw = 0, dr_chunk = 0, dg_chunk = 0, db_chunk = 0;

  int32_t at(int i, int32_t px, int32_t py) const {
    return static_cast<int32_t>(static_cast<uint32_t>(a_ref[i]) +
                                static_cast<uint32_t>(px - px_ref) * static_cast<uint32_t>(gx[i]) +
                                static_cast<uint32_t>(py - py_ref) * static_cast<uint32_t>(gy[i]));
  }
  // The packed step: each channel's gradient rounded to its field's fraction (see
  // span_packed), and the wide steps over one chunk.
  void setup_packed() {
    dw = (static_cast<uint32_t>((gx[2] + (1 << 10)) >> 11) << 21) +
         (static_cast<uint32_t>((gx[1] + (1 << 9)) >> 10) << 10) + static_cast<uint32_t>((gx[3] + (1 << 10)) >> 11);
    dr_chunk = static_cast<uint32_t>(gx[1]) * kChunk;
    dg_chunk = static_cast<uint32_t>(gx[2]) * kChunk;
    db_chunk = static_cast<uint32_t>(gx[3]) * kChunk;
  }
  int32_t clamp_attr(int i, int32_t v) const { return v < a_min[i] ? a_min[i] : (v > a_max[i] ? a_max[i] : v); }
};

// Gradients of n attributes over the triangle (x, y in subpixels; area2 ≠ 0).
// range[k][i]: the values whose [min, max] bounds attribute i (the vertex values themselves,
// or for perspective-premultiplied attributes the uncorrected vertex values).
inline void setup_gradients(TriangleSetup& t, const int32_t attr[3][kMaxAttr], const int32_t range[3][kMaxAttr], int n,
                            int64_t area2) {
  t.n_attr = n;
  t.px_ref = static_cast<int32_t>(scanline::detail::floor_div(t.x[0], scanline::kSubpixel));
  t.py_ref = static_cast<int32_t>(scanline::detail::floor_div(t.y[0], scanline::kSubpixel));
  const int64_t ox = int64_t{t.px_ref} * scanline::kSubpixel + scanline::kHalf - t.x[0];  // (−8, 8]
  const int64_t oy = int64_t{t.py_ref} * scanline::kSubpixel + scanline::kHalf - t.y[0];
  const int64_t dx1 = t.x[1] - t.x[0], dy1 = t.y[1] - t.y[0];
  const int64_t dx2 = t.x[2] - t.x[0], dy2 = t.y[2] - t.y[0];
  t.clamped = false;
  const Divisor by_area(area2);  // one reciprocal for all 3n divisions (same results as div_round)
  for (int i = 0; i < n; ++i) {
    const int64_t a0 = attr[0][i];
    const int64_t da1 = int64_t{attr[1][i]} - a0, da2 = int64_t{attr[2][i]} - a0;
    // dA/dx and dA/dy per subpixel are (da1·dy2 − da2·dy1)/area2 and (da2·dx1 − da1·dx2)/area2.
    const int64_t nx = da1 * dy2 - da2 * dy1;
    const int64_t ny = da2 * dx1 - da1 * dx2;
    t.gx[i] = wrap32(by_area.div_round(nx * scanline::kSubpixel), &t.clamped);
    t.gy[i] = wrap32(by_area.div_round(ny * scanline::kSubpixel), &t.clamped);
    t.a_ref[i] = wrap32(a0 + by_area.div_round(nx * ox + ny * oy), &t.clamped);
    int32_t mn = range[0][i], mx = range[0][i];
    for (int k = 1; k < 3; ++k) {
      mn = range[k][i] < mn ? range[k][i] : mn;
      mx = range[k][i] > mx ? range[k][i] : mx;
    }
    t.a_min[i] = mn;
    t.a_max[i] = mx;
  }
}

// Sutherland–Hodgman against one plane: keeps points with dist(v) ≥ 0.
// dist is linear in the clip coordinates: d = s·c[axis] + w·k (k = 1 or guard).
inline int clip_polygon(const ClipVertex* in, int n, ClipVertex* out, int axis, int32_t sign, int32_t k) {
  auto dist = [&](const ClipVertex& v) { return int64_t{sign} * v.c[axis] + int64_t{k} * v.c[3]; };
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % n];
    const int64_t da = dist(a), db = dist(b);
    if (da >= 0) out[m++] = a;
    if ((da >= 0) != (db >= 0)) {
      // t = da / (da − db) in Q30; the new point lies on the plane up to rounding. |da| may
      // reach (guard + 1)·2^31, so both terms are scaled down until da·2^30 fits int64
      // (|da − db| < 2^33 keeps ≥ 32 bits in the denominator).
      int64_t num = da, den = da - db;
      while (den >= (int64_t{1} << 33) || den <= -(int64_t{1} << 33)) {
        num /= 2;
        den /= 2;
      }
      const int64_t t = div_round(num * (int64_t{1} << 30), den);
      ClipVertex v;
      for (int j = 0; j < 4; ++j)
        v.c[j] = static_cast<int32_t>(a.c[j] + detail::shift_round((int64_t{b.c[j]} - a.c[j]) * t, 30));
      int32_t s = 0;
      for (int j = 0; j < 2; ++j) {
        v.bary[j] = static_cast<int32_t>(a.bary[j] + detail::shift_round((int64_t{b.bary[j]} - a.bary[j]) * t, 30));
        s += v.bary[j];
      }
      v.bary[2] = (1 << 30) - s;  // weights sum to exactly 2^30
      out[m++] = v;
    }
  }
  return m;
}

// Consecutive pixel values of attributes [1, n) of a span, perspective-corrected when the
// build asks for it: attributes 1..n−2 then hold a·q and attribute n−1 holds q (screen-linear),
// and a = (a·q)·2^28/q exactly per pixel (kExact), or exactly every kPerspSpan pixels with
// linear steps between (kEveryN). Affine: plain screen-linear stepping.
struct AttrStream {
  const TriangleSetup* t;
  int n;
  int32_t py;
  int32_t x_end;
  int32_t raw[kMaxAttr];   // screen-linear values at the current pixel
  int32_t val[kMaxAttr];   // corrected values at the current pixel
  int32_t step[kMaxAttr];  // kEveryN: per-pixel step within the chunk
  int32_t left = 0;        // kEveryN: pixels left in the chunk

  static int32_t correct(int32_t aq, int32_t q) {
    if (q <= 0) return aq;  // outside the triangle by rounding only; keep it finite
    return static_cast<int32_t>((int64_t{aq} << kQBits) / q);
  }
  void start(const TriangleSetup& ts, int32_t x, int32_t row, int32_t x1) {
    t = &ts;
    n = ts.n_attr;
    py = row;
    x_end = x1;
    for (int i = 1; i < n; ++i) raw[i] = ts.at(i, x, py);
    if constexpr (!kPerspOn) {
      for (int i = 1; i < n; ++i) val[i] = raw[i];
    } else if constexpr (kPersp == precision::Perspective::kExact) {
      for (int i = 1; i + 1 < n; ++i) val[i] = correct(raw[i], raw[n - 1]);
    } else {
      chunk(x);
    }
  }
  void chunk(int32_t x) {  // kEveryN: exact here and at the chunk's last pixel
    int32_t len = x_end - x;
    len = len < kPerspSpan ? len : kPerspSpan;
    left = len;
    const int32_t q0 = raw[n - 1];
    const int32_t q1 = t->at(n - 1, x + len - 1, py);
    for (int i = 1; i + 1 < n; ++i) {
      val[i] = correct(raw[i], q0);
      const int32_t end = correct(t->at(i, x + len - 1, py), q1);
      step[i] = len > 1 ? static_cast<int32_t>((int64_t{end} - val[i]) / (len - 1)) : 0;
    }
  }
  void next(int32_t x_next) {
    for (int i = 1; i < n; ++i)
      raw[i] = static_cast<int32_t>(static_cast<uint32_t>(raw[i]) + static_cast<uint32_t>(t->gx[i]));
    if constexpr (!kPerspOn) {
      for (int i = 1; i < n; ++i) val[i] = raw[i];
    } else if constexpr (kPersp == precision::Perspective::kExact) {
      for (int i = 1; i + 1 < n; ++i) val[i] = correct(raw[i], raw[n - 1]);
    } else {
      if (--left > 0) {
        for (int i = 1; i + 1 < n; ++i) val[i] += step[i];
      } else if (x_next < x_end) {
        chunk(x_next);
      }
    }
  }
};

// Everything a span loop needs about the current triangle.
struct SpanContext {
  const Prepared* p;
  const Target* target;
  const TriangleSetup* t;
  uint16_t flat565;   // flat colour (constant-colour spans)
  Vec3u face_normal;  // Phong fallback when the interpolated normal vanishes
  bool depth_test;
  bool dither;
  uint8_t* counts;  // coverage counters (frame coordinates) or null
};

template <EffectMask M>
struct Pipeline {
  using E = Effects<M>;

  static bool depth_on(const Prepared& p) { return E::general ? p.depth_test : E::depth_test; }
  static bool dither_on(const Prepared& p) { return E::general ? p.dither : E::dither; }
  static bool cull_on(const Prepared& p) { return E::general ? p.cull_back : E::cull_back; }

  static Rgb light(const Prepared& p, Vec3q pos, Vec3u n) { return shade<M>(p.lighting, pos, n); }

  static void ensure_eye(const Prepared& p, PreparedVertex& v) {
    if ((v.state & kHasEye) == 0) compute_eye(p, v);
  }
  // Lights a vertex on its first use (Gouraud with per-vertex normals).
  static void ensure_lit(const Prepared& p, PreparedVertex& v) {
    if ((v.state & kLit) == 0) {
      ensure_eye(p, v);
      v.color = light(p, v.eye, v.normal);
      v.state |= kLit;
    }
  }

  // ---- spans ---------------------------------------------------------------------------

  static void count(const SpanContext& s, int32_t py, int32_t x0, int32_t x1) {
    uint8_t* row = s.counts + static_cast<intptr_t>(py) * s.p->frame_width;
    for (int32_t x = x0; x < x1; ++x)
      if (row[x] != 255) ++row[x];
  }

  // One colour for the whole span; depth interpolated (attribute 0).
  static void span_flat(const SpanContext& s, int32_t py, int32_t x0, int32_t x1) {
    const int32_t band_row = py - s.target->band_y;
    uint16_t* cp = s.target->color.row(band_row) + x0;
    uint16_t* zp = s.target->depth.row(band_row) + x0;
    const TriangleSetup& t = *s.t;
    const uint16_t c = s.flat565;
    int32_t n = x1 - x0;
    if (s.dither) {
      span_wide(s, py, x0, x1);
      return;
    }
    if (!s.depth_test) {
      while (n-- > 0) *cp++ = c;
      return;
    }
    uint32_t z = static_cast<uint32_t>(t.at(0, x0, py));
    const uint32_t dz = static_cast<uint32_t>(t.gx[0]);
    if (t.clamped) {
      for (int32_t x = x0; x < x1; ++x, ++cp, ++zp, z += dz) {
        const uint16_t zv = static_cast<uint16_t>(t.clamp_attr(0, static_cast<int32_t>(z)) >> kDepthFrac);
        if (zv < *zp) {
          *zp = zv;
          *cp = c;
        }
      }
      return;
    }
    while (n-- > 0) {
      const uint16_t zv = static_cast<uint16_t>(z >> kDepthFrac);
      if (zv < *zp) {
        *zp = zv;
        *cp = c;
      }
      ++cp;
      ++zp;
      z += dz;
    }
  }

  // Packed Gouraud. The word W holds the three channels with their fractions:
  //   bits 26..31 g (6 bits)  21..25 g fraction (5)
  //   bits 16..20 r (5 bits)  10..15 r fraction (6)
  //   bits  5..9  b (5 bits)   0..4  b fraction (5)
  // so pixel = (Y >> 5) | (Y >> 21) with Y = W & 0xFC1F03E0, and one 32-bit add steps all
  // three. Each field holds k·c + ½ ∈ [½, k + ½] LSB, inside its [0, k + 1) capacity with ½ LSB
  // margin on both sides; within a chunk of kChunk pixels the rounded steps drift by at most
  // kChunk·2^-6 = 1/8 LSB, so no field ever borrows or carries into its neighbour. Each chunk
  // restarts from the exact wide values (truncated, which equals what the flat path computes
  // for a constant colour: bit-identical).
  // Everything the packed Gouraud span needs, copied out of the triangle so the span loop
  // keeps it in registers: value(i, x, py) = base[i] + x·gx[i] + py·gy[i] (mod 2^32).
  struct PackedSpan {
    uint16_t* color;
    uint16_t* depth;
    intptr_t color_stride, depth_stride;
    int32_t band_y;
    uint32_t base[4], gx[4], gy[4];
    uint32_t dw, dr_chunk, dg_chunk, db_chunk;
    bool depth_test;
  };

  static PackedSpan make_packed_span(const SpanContext& s, const TriangleSetup& t) {
    PackedSpan ps{};
    ps.color = s.target->color.data;
    ps.depth = s.target->depth.data;
    ps.color_stride = s.target->color.stride;
    ps.depth_stride = s.target->depth.stride;
    ps.band_y = s.target->band_y;
    for (int i = 0; i < 4; ++i) {
      ps.gx[i] = static_cast<uint32_t>(t.gx[i]);
      ps.gy[i] = static_cast<uint32_t>(t.gy[i]);
      ps.base[i] = static_cast<uint32_t>(t.a_ref[i]) - static_cast<uint32_t>(t.px_ref) * ps.gx[i] -
                   static_cast<uint32_t>(t.py_ref) * ps.gy[i];
    }
    ps.dw = t.dw;
    ps.dr_chunk = t.dr_chunk;
    ps.dg_chunk = t.dg_chunk;
    ps.db_chunk = t.db_chunk;
    ps.depth_test = E::general ? s.depth_test : E::depth_test;
    return ps;
  }

  static void span_packed(const PackedSpan& ps, int32_t py, int32_t x0, int32_t x1) {
    const intptr_t row = py - ps.band_y;
    uint16_t* cp = ps.color + row * ps.color_stride + x0;
    uint16_t* zp = ps.depth + row * ps.depth_stride + x0;
    const uint32_t ux = static_cast<uint32_t>(x0), uy = static_cast<uint32_t>(py);
    uint32_t z = ps.base[0] + ux * ps.gx[0] + uy * ps.gy[0];
    uint32_t r = ps.base[1] + ux * ps.gx[1] + uy * ps.gy[1];
    uint32_t g = ps.base[2] + ux * ps.gx[2] + uy * ps.gy[2];
    uint32_t b = ps.base[3] + ux * ps.gx[3] + uy * ps.gy[3];
    const uint32_t dz = ps.gx[0];
    const uint32_t dw = ps.dw;
    constexpr uint32_t kMask = 0xFC1F03E0u;
    int32_t n = x1 - x0;
    for (;;) {
      const int32_t c = n < kChunk ? n : kChunk;
      uint32_t w = ((g >> 11) << 21) + ((r >> 10) << 10) + (b >> 11);
      // Index from −c up to 0 against end pointers: the loop counter doubles as the index.
      uint16_t* const ze = zp + c;
      uint16_t* const ce = cp + c;
      if (ps.depth_test) {
        for (intptr_t k = -c; k != 0; ++k) {
          // z < 2^30 (pipeline.hpp header), so zv < 2^16 without a mask.
          const uint32_t zv = z >> kDepthFrac;
          if (zv < ze[k]) {
            ze[k] = static_cast<uint16_t>(zv);
            const uint32_t y = w & kMask;
            ce[k] = static_cast<uint16_t>((y >> 5) | (y >> 21));
          }
          z += dz;
          w += dw;
        }
      } else {
        for (intptr_t k = -c; k != 0; ++k) {
          const uint32_t y = w & kMask;
          ce[k] = static_cast<uint16_t>((y >> 5) | (y >> 21));
          w += dw;
        }
      }
      n -= c;
      if (n <= 0) break;
      zp = ze;
      cp = ce;
      r += ps.dr_chunk;
      g += ps.dg_chunk;
      b += ps.db_chunk;
    }
  }

  // Wide path: every channel in its own accumulator, clamped per pixel to the triangle's
  // range (slivers whose gradients saturated) and optionally dithered. Also used for
  // constant-colour dithered spans.
  static void span_wide(const SpanContext& s, int32_t py, int32_t x0, int32_t x1) {
    const TriangleSetup& t = *s.t;
    const int32_t band_row = py - s.target->band_y;
    uint16_t* cp = s.target->color.row(band_row);
    uint16_t* zp = s.target->depth.row(band_row);
    const bool colour_attrs = t.n_attr >= 4;
    AttrStream a;
    a.start(t, x0, py, x1);
    for (int32_t x = x0; x < x1; ++x, a.next(x)) {
      if (s.depth_test) {
        const uint16_t zv = static_cast<uint16_t>(t.clamp_attr(0, t.at(0, x, py)) >> kDepthFrac);
        if (zv >= zp[x]) continue;
        zp[x] = zv;
      }
      if (colour_attrs) {
        const int32_t r = t.clamp_attr(1, a.val[1]);
        const int32_t g = t.clamp_attr(2, a.val[2]);
        const int32_t b = t.clamp_attr(3, a.val[3]);
        cp[x] = s.dither ? pack565_dither(r, g, b, x, py) : pack565_units(r, g, b);
      } else {
        cp[x] = s.flat565;
      }
    }
  }

  // Phong shading: normal (attributes 1..3) and eye position (4..6) per pixel.
  static void span_phong(const SpanContext& s, int32_t py, int32_t x0, int32_t x1) {
    const TriangleSetup& t = *s.t;
    const int32_t band_row = py - s.target->band_y;
    uint16_t* cp = s.target->color.row(band_row);
    uint16_t* zp = s.target->depth.row(band_row);
    int32_t z = t.at(0, x0, py);
    AttrStream a;
    a.start(t, x0, py, x1);
    for (int32_t x = x0; x < x1;
         ++x, a.next(x), z = static_cast<int32_t>(static_cast<uint32_t>(z) + static_cast<uint32_t>(t.gx[0]))) {
      if (s.depth_test) {
        const int32_t zz = t.clamped ? t.clamp_attr(0, z) : z;
        const uint16_t zv = static_cast<uint16_t>(zz >> kDepthFrac);
        if (zv >= zp[x]) continue;
        zp[x] = zv;
      }
      int32_t v[7];
      for (int i = 1; i < 7; ++i) v[i] = t.clamped ? t.clamp_attr(i, a.val[i]) : a.val[i];
      Vec3u n = s.face_normal;
      // Interpolated normals shrink (numerics §5); renormalise, falling back to the face
      // normal when the length is below 1/100 of unit (squared < 1e-4).
      const int64_t l2 = int64_t{v[1] >> 14} * (v[1] >> 14) + int64_t{v[2] >> 14} * (v[2] >> 14) +
                         int64_t{v[3] >> 14} * (v[3] >> 14);  // unit ↦ 2^32
      if (l2 > (int64_t{1} << 32) / 10000) {
        Vec3u nn;
        if (normalize(v[1] >> 2, v[2] >> 2, v[3] >> 2, &nn)) n = nn;
      }
      const Vec3q pos{Q16_16::from_raw(v[4]), Q16_16::from_raw(v[5]), Q16_16::from_raw(v[6])};
      const Rgb c = light(*s.p, pos, n);
      cp[x] = s.dither ? pack565_dither(to_lsb_units(c.r.raw(), 31), to_lsb_units(c.g.raw(), 63),
                                        to_lsb_units(c.b.raw(), 31), x, py)
                       : pack565(c);
    }
  }

  // ---- triangles -------------------------------------------------------------------------

  // Draws one screen triangle (vertices already projected) with per-vertex attributes.
  // kind: 0 flat (attr 0 = depth), 1 Gouraud (depth, r, g, b), 2 Phong (depth, n, eye).
  static void draw_screen_triangle(const SpanContext& base, TriangleSetup& t, const int32_t attr[3][kMaxAttr],
                                   const int32_t range[3][kMaxAttr], int n_attr, int64_t area2, DrawStats* stats) {
    setup_gradients(t, attr, range, n_attr, area2);
    SpanContext s = base;
    s.t = &t;
    const Target& tg = *s.target;
    const int32_t row_begin = tg.band_y;
    const int32_t row_end = tg.band_y + tg.color.height;
    bool constant = false;
    if constexpr (E::gouraud) {
      if (!E::has_varying_color ||
          (range[0][1] == range[1][1] && range[0][1] == range[2][1] && range[0][2] == range[1][2] &&
           range[0][2] == range[2][2] && range[0][3] == range[1][3] && range[0][3] == range[2][3])) {
        constant = true;
        s.flat565 = pack565_units(range[0][1], range[0][2], range[0][3]);
      }
    }
    if constexpr (E::phong && !E::has_varying_color) {
      // Nothing the lighting reads varies over the triangle (no diffuse, specular or
      // positional light): one evaluation gives every pixel's colour, exactly what per-pixel
      // shading would compute. Dithered spans still shade per pixel (they need the units).
      if (!s.dither) {
        constant = true;
        s.flat565 = pack565(light(*s.p, {}, s.face_normal));
      }
    }
    // One span kind per triangle, chosen here rather than per span.
    const bool packed = kPacked && !t.clamped && !s.dither;
    if constexpr (E::gouraud) {
      if (packed && !constant) t.setup_packed();
    }
    // Coverage diagnostics walk the triangle separately, so the drawing loop below has no
    // byte stores that could alias its state.
    if (s.counts != nullptr)
      scanline::for_each_span(t.x, t.y, tg.frame_width, row_begin, row_end,
                              [&](int32_t py, int32_t x0, int32_t x1) { count(s, py, x0, x1); });
    uint32_t covered = 0;
    if constexpr (E::gouraud) {
      if (packed && !constant) {
        const PackedSpan ps = make_packed_span(s, t);
        scanline::for_each_span(t.x, t.y, tg.frame_width, row_begin, row_end,
                                [&covered, ps](int32_t py, int32_t x0, int32_t x1) {
                                  covered += static_cast<uint32_t>(x1 - x0);
                                  span_packed(ps, py, x0, x1);
                                });
        if (stats != nullptr) {
          stats->pixels_covered += covered;
          ++stats->triangles_drawn;
        }
        return;
      }
    }
    scanline::for_each_span(t.x, t.y, tg.frame_width, row_begin, row_end, [&](int32_t py, int32_t x0, int32_t x1) {
      covered += static_cast<uint32_t>(x1 - x0);
      if constexpr (E::flat) {
        span_flat(s, py, x0, x1);
      } else if constexpr (E::gouraud) {
        if (constant)
          span_flat(s, py, x0, x1);
        else
          span_wide(s, py, x0, x1);
      } else {
        if (constant)
          span_flat(s, py, x0, x1);
        else
          span_phong(s, py, x0, x1);
      }
    });
    if (stats != nullptr) {
      stats->pixels_covered += covered;
      ++stats->triangles_drawn;
    }
  }

  // Face normal of the source triangle in eye space (zero if degenerate).
  static Vec3u face_normal(const PreparedVertex& a, const PreparedVertex& b, const PreparedVertex& c) {
    const int64_t e1[3] = {int64_t{b.eye.x.raw()} - a.eye.x.raw(), int64_t{b.eye.y.raw()} - a.eye.y.raw(),
                           int64_t{b.eye.z.raw()} - a.eye.z.raw()};
    const int64_t e2[3] = {int64_t{c.eye.x.raw()} - a.eye.x.raw(), int64_t{c.eye.y.raw()} - a.eye.y.raw(),
                           int64_t{c.eye.z.raw()} - a.eye.z.raw()};
    // Edges below 2^31 (|eye| < 16384): scale them to < 2^24 before the cross product.
    int64_t mx = 0;
    for (int i = 0; i < 3; ++i) {
      mx = abs64(e1[i]) > mx ? abs64(e1[i]) : mx;
      mx = abs64(e2[i]) > mx ? abs64(e2[i]) : mx;
    }
    int sh = 0;
    while ((mx >> sh) >= (int64_t{1} << 24)) ++sh;
    int64_t u[3], v[3];
    for (int i = 0; i < 3; ++i) {
      u[i] = e1[i] >> sh;
      v[i] = e2[i] >> sh;
    }
    int64_t cr[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    int64_t cm = 0;
    for (int64_t q : cr) cm = abs64(q) > cm ? abs64(q) : cm;
    int s2 = 0;
    while ((cm >> s2) >= (int64_t{1} << 29)) ++s2;
    Vec3u n{};
    if (!normalize(static_cast<int32_t>(cr[0] >> s2), static_cast<int32_t>(cr[1] >> s2),
                   static_cast<int32_t>(cr[2] >> s2), &n))
      n = {};
    return n;
  }

  static Status run(const Prepared& p, const Target& target, DrawStats* stats) {
    const Mesh& mesh = *p.mesh;
    PreparedVertex* vs = p.vertices;
    SpanContext base{};
    base.p = &p;
    base.target = &target;
    base.depth_test = depth_on(p);
    base.dither = dither_on(p);
    base.counts = p.coverage_counts;
    const bool cull = cull_on(p);
    const bool has_normals = mesh.normals != nullptr;
    TriangleSink* sink = static_cast<TriangleSink*>(const_cast<void*>(p.trace));
    const int32_t band_top = target.band_y * scanline::kSubpixel;
    const int32_t band_bottom = (target.band_y + target.color.height) * scanline::kSubpixel;
    if (stats != nullptr) stats->triangles_in += mesh.triangle_count;

    for (uint32_t tri = 0; tri < mesh.triangle_count; ++tri) {
      const uint16_t i0 = mesh.indices[3 * tri], i1 = mesh.indices[3 * tri + 1], i2 = mesh.indices[3 * tri + 2];
      PreparedVertex* v[3] = {&vs[i0], &vs[i1], &vs[i2]};
      const uint8_t oc_and = v[0]->outcode & v[1]->outcode & v[2]->outcode;
      const uint8_t oc_or = v[0]->outcode | v[1]->outcode | v[2]->outcode;
      if (oc_and != 0) {
        if (stats != nullptr) ++stats->triangles_culled;
        continue;
      }
      if (oc_or == 0) {
        // Whole triangle inside: cull and band-reject before any lighting.
        const int64_t area2 =
            cross2(v[1]->sx - v[0]->sx, v[2]->sy - v[0]->sy, v[2]->sx - v[0]->sx, v[1]->sy - v[0]->sy);
        // y down: a counter-clockwise (front) triangle in GL's y-up NDC has area2 < 0 here.
        if (area2 == 0 || (cull && area2 > 0)) {
          if (stats != nullptr) ++stats->triangles_culled;
          continue;
        }
        int32_t ymin = v[0]->sy, ymax = v[0]->sy;
        for (int k = 1; k < 3; ++k) {
          ymin = v[k]->sy < ymin ? v[k]->sy : ymin;
          ymax = v[k]->sy > ymax ? v[k]->sy : ymax;
        }
        if (ymax + scanline::kHalf <= band_top || ymin - scanline::kHalf >= band_bottom) continue;
      }
      TriangleState st;
      if (!shade_source_triangle(p, v, has_normals, st)) {
        if (stats != nullptr) ++stats->triangles_culled;
        continue;
      }
      if (oc_or == 0) {
        ClipVertex cv[3];
        for (int k = 0; k < 3; ++k) {
          for (int j = 0; j < 4; ++j) cv[k].c[j] = v[k]->clip[j];
          for (int j = 0; j < 3; ++j) cv[k].bary[j] = (j == k) ? (1 << 30) : 0;
        }
        emit_polygon(base, p, v, st, cv, 3, true, cull, tri, sink, stats);
      } else {
        if (stats != nullptr) ++stats->triangles_clipped;
        ClipVertex bufa[12], bufb[12];
        for (int k = 0; k < 3; ++k) {
          for (int j = 0; j < 4; ++j) bufa[k].c[j] = v[k]->clip[j];
          for (int j = 0; j < 3; ++j) bufa[k].bary[j] = (j == k) ? (1 << 30) : 0;
        }
        int n = 3;
        ClipVertex* in = bufa;
        ClipVertex* out = bufb;
        struct Plane {
          uint8_t bit;
          int axis;
          int32_t sign;
          int32_t k;
        };
        const Plane planes[6] = {{kClipNear, 2, 1, 1},         {kClipFar, 2, -1, 1},
                                 {kClipLeft, 0, 1, p.guard},   {kClipRight, 0, -1, p.guard},
                                 {kClipBottom, 1, 1, p.guard}, {kClipTop, 1, -1, p.guard}};
        for (const Plane& pl : planes) {
          if ((oc_or & pl.bit) == 0) continue;
          n = clip_polygon(in, n, out, pl.axis, pl.sign, pl.k);
          ClipVertex* tmp = in;
          in = out;
          out = tmp;
          if (n < 3) break;
        }
        if (n >= 3) emit_polygon(base, p, v, st, in, n, false, cull, tri, sink, stats);
      }
    }
    return Status::kOk;
  }

  // Per source triangle: lighting done once, before clipping splits it.
  struct TriangleState {
    Rgb vcolor[3];     // Gouraud vertex colours
    Vec3u normal[3];   // Phong vertex normals
    Vec3u face;        // face normal
    uint16_t flat565;  // flat colour
    int32_t flat_units[3];
  };

  static bool shade_source_triangle(const Prepared& p, PreparedVertex* v[3], bool has_normals, TriangleState& st) {
    if (!E::gouraud || !has_normals)
      for (int k = 0; k < 3; ++k) ensure_eye(p, *v[k]);
    if constexpr (E::flat) {
      st.face = face_normal(*v[0], *v[1], *v[2]);
      // Centroid of the three eye positions, rounded.
      auto avg = [](int32_t a, int32_t b, int32_t c) {
        return Q16_16::from_raw(static_cast<int32_t>(div_round(int64_t{a} + b + c, 3)));
      };
      const Vec3q centre{avg(v[0]->eye.x.raw(), v[1]->eye.x.raw(), v[2]->eye.x.raw()),
                         avg(v[0]->eye.y.raw(), v[1]->eye.y.raw(), v[2]->eye.y.raw()),
                         avg(v[0]->eye.z.raw(), v[1]->eye.z.raw(), v[2]->eye.z.raw())};
      const Rgb c = light(p, centre, st.face);
      st.flat565 = pack565(c);
      st.flat_units[0] = to_lsb_units(c.r.raw(), 31);
      st.flat_units[1] = to_lsb_units(c.g.raw(), 63);
      st.flat_units[2] = to_lsb_units(c.b.raw(), 31);
    } else if constexpr (E::gouraud) {
      if (has_normals) {
        for (int k = 0; k < 3; ++k) {
          ensure_lit(p, *v[k]);
          st.vcolor[k] = v[k]->color;
        }
      } else {
        st.face = face_normal(*v[0], *v[1], *v[2]);
        for (int k = 0; k < 3; ++k) st.vcolor[k] = light(p, v[k]->eye, st.face);
      }
    } else {
      st.face = face_normal(*v[0], *v[1], *v[2]);
      for (int k = 0; k < 3; ++k) st.normal[k] = has_normals ? v[k]->normal : st.face;
    }
    return true;
  }

  // Rasterise a convex polygon (clip-space vertices with source weights) as a fan.
  static void emit_polygon(const SpanContext& base, const Prepared& p, PreparedVertex* v[3], const TriangleState& st,
                           const ClipVertex* poly, int n, bool unclipped, bool cull, uint32_t tri, TriangleSink* sink,
                           DrawStats* stats) {
    // Screen positions and attributes for each polygon vertex.
    int32_t sx[12], sy[12];
    int32_t attr[12][kMaxAttr];
    int n_attr = 1;
    for (int k = 0; k < n; ++k) {
      const ClipVertex& cv = poly[k];
      if (unclipped) {
        sx[k] = v[k]->sx;
        sy[k] = v[k]->sy;
        attr[k][0] = v[k]->depth;
      } else {
        PreparedVertex tmp{};
        for (int j = 0; j < 4; ++j) tmp.clip[j] = cv.c[j];
        if (tmp.clip[3] <= 0) return;  // cannot happen after the near clip; be safe
        project_vertex(p, tmp);
        sx[k] = tmp.sx;
        sy[k] = tmp.sy;
        attr[k][0] = tmp.depth;
      }
      if constexpr (E::gouraud) {
        n_attr = 4;
        if (unclipped) {  // weights (2^30, 0, 0) up to order: the sums below reduce to the vertex's
          attr[k][1] = to_lsb_units(st.vcolor[k].r.raw(), 31);
          attr[k][2] = to_lsb_units(st.vcolor[k].g.raw(), 63);
          attr[k][3] = to_lsb_units(st.vcolor[k].b.raw(), 31);
          continue;
        }
        int64_t r = 0, g = 0, b = 0;
        for (int j = 0; j < 3; ++j) {
          r += int64_t{cv.bary[j]} * to_lsb_units(st.vcolor[j].r.raw(), 31);
          g += int64_t{cv.bary[j]} * to_lsb_units(st.vcolor[j].g.raw(), 63);
          b += int64_t{cv.bary[j]} * to_lsb_units(st.vcolor[j].b.raw(), 31);
        }
        attr[k][1] = static_cast<int32_t>(detail::shift_round(r, 30));
        attr[k][2] = static_cast<int32_t>(detail::shift_round(g, 30));
        attr[k][3] = static_cast<int32_t>(detail::shift_round(b, 30));
      } else if constexpr (E::phong) {
        n_attr = 7;
        int64_t acc[6] = {0, 0, 0, 0, 0, 0};
        for (int j = 0; j < 3; ++j) {
          const int64_t w = cv.bary[j];
          acc[0] += w * st.normal[j].x.raw();
          acc[1] += w * st.normal[j].y.raw();
          acc[2] += w * st.normal[j].z.raw();
          acc[3] += w * v[j]->eye.x.raw();
          acc[4] += w * v[j]->eye.y.raw();
          acc[5] += w * v[j]->eye.z.raw();
        }
        for (int i = 0; i < 3; ++i)
          attr[k][1 + i] = static_cast<int32_t>(detail::shift_round(acc[i], 14));  // Q2.14·2^16
        for (int i = 0; i < 3; ++i) attr[k][4 + i] = static_cast<int32_t>(detail::shift_round(acc[3 + i], 30));
      }
    }
    int32_t orig[12][kMaxAttr];
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < kMaxAttr; ++i) orig[k][i] = attr[k][i];
    if constexpr (kPerspOn && !E::flat) {
      // Premultiply by q = 2^28·w_min/w and add q as the last attribute.
      int32_t wmin = INT32_MAX;
      int32_t wv[12];
      for (int k = 0; k < n; ++k) {
        wv[k] = unclipped ? v[k]->clip[3] : poly[k].c[3];
        wmin = wv[k] < wmin ? wv[k] : wmin;
      }
      for (int k = 0; k < n; ++k) {
        const int64_t q = (int64_t{wmin} << kQBits) / wv[k];
        for (int i = 1; i < n_attr; ++i) attr[k][i] = static_cast<int32_t>((int64_t{attr[k][i]} * q) >> kQBits);
        attr[k][n_attr] = static_cast<int32_t>(q);
        orig[k][n_attr] = static_cast<int32_t>(q);
      }
      ++n_attr;
    }
    SpanContext s = base;
    s.face_normal = st.face;
    if constexpr (E::flat) s.flat565 = st.flat565;
    for (int k = 1; k + 1 < n; ++k) {
      const int idx[3] = {0, k, k + 1};
      TriangleSetup t;
      int32_t a3[3][kMaxAttr], r3[3][kMaxAttr];
      for (int j = 0; j < 3; ++j) {
        t.x[j] = sx[idx[j]];
        t.y[j] = sy[idx[j]];
        for (int i = 0; i < n_attr; ++i) {
          a3[j][i] = attr[idx[j]][i];
          r3[j][i] = orig[idx[j]][i];
        }
      }
      if (E::flat && base.dither) {
        // Dithered flat spans take the wide path: give it the exact colour units.
        n_attr = 4;
        for (int j = 0; j < 3; ++j)
          for (int i = 0; i < 3; ++i) a3[j][1 + i] = r3[j][1 + i] = st.flat_units[i];
      }
      const int64_t area2 = cross2(t.x[1] - t.x[0], t.y[2] - t.y[0], t.x[2] - t.x[0], t.y[1] - t.y[0]);
      if (area2 == 0 || (cull && area2 > 0)) continue;
      if (sink != nullptr) {
        TracedTriangle tt{};
        tt.source_triangle = tri;
        for (int j = 0; j < 3; ++j) {
          tt.source_vertex[j] = static_cast<uint16_t>(v[j] - p.vertices);
          tt.x[j] = t.x[j];
          tt.y[j] = t.y[j];
          for (int q = 0; q < 3; ++q) tt.bary_q30[j][q] = poly[idx[j]].bary[q];
        }
        sink->triangle(tt);
      }
      draw_screen_triangle(s, t, a3, r3, n_attr, area2, stats);
    }
  }
};

template <EffectMask M>
Status raster_impl(const Prepared& p, const Target& t, DrawStats* stats) {
  return Pipeline<M>::run(p, t, stats);
}

}  // namespace fixshade::internal
