// SPDX-License-Identifier: MIT
// The span pass of textured triangles (internal/raster.hpp, TexturedTriangle).
//
// Each span is cut into segments of kTexSegment pixels. At both ends of a segment the texture
// coordinates (and the colours) are computed exactly from their planes — divided by q where they
// are perspective-correct — and moved to the span's mipmap level; inside, they step linearly. The
// colours step by the truncated quotient, so they never leave the range between their ends.
#include "fixshade/internal/raster.hpp"

namespace fixshade::internal {

// The grey4 palette and sample() (internal/texture.hpp) are defined here, beside the span loops
// that call sample() per pixel: in the same object the compiler knows which registers it uses.
constexpr uint16_t kGrey4Rgb565[16] = {grey4_rgb565(0),  grey4_rgb565(1),  grey4_rgb565(2),  grey4_rgb565(3),
                                       grey4_rgb565(4),  grey4_rgb565(5),  grey4_rgb565(6),  grey4_rgb565(7),
                                       grey4_rgb565(8),  grey4_rgb565(9),  grey4_rgb565(10), grey4_rgb565(11),
                                       grey4_rgb565(12), grey4_rgb565(13), grey4_rgb565(14), grey4_rgb565(15)};

namespace {

// Texels i and i + 1 of axis a, each as wrap_index places it, from one look at the wrap: i + 1
// repeats onto (i mod size) + 1, or 0 past the last texel. Repeating powers of two inline, the
// rest in one out-of-line copy returning both indices (< 2^12) in one word.
struct TexelPair {
  int32_t first, next;
};
[[gnu::noinline]] uint32_t wrap_pair_general(const TexAxis& a, int32_t i) {
  int32_t first = 0, next = 0;
  if (a.wrap == Wrap::kClamp) {
    first = wrap_index(a, i), next = wrap_index(a, i + 1);
  } else {
    first = wrap_index(a, i);
    next = first + 1 == a.size ? 0 : first + 1;
  }
  return static_cast<uint32_t>(first) | (static_cast<uint32_t>(next) << 16);
}
inline TexelPair wrap_pair(const TexAxis& a, int32_t i) {
  if (a.wrap != Wrap::kClamp && a.pow2) return {wrap_index(a, i), wrap_index(a, i + 1)};
  const uint32_t w = wrap_pair_general(a, i);
  return {static_cast<int32_t>(w & 0xFFFFu), static_cast<int32_t>(w >> 16)};
}
// wrap_index(a, i), the same way.
inline int32_t wrap_first(const TexAxis& a, int32_t i) {
  if (a.wrap != Wrap::kClamp && a.pow2) return wrap_index(a, i);
  return static_cast<int32_t>(wrap_pair_general(a, i) & 0xFFFFu);
}

// Texels (x.first, y.first), (x.next, y.first), (x.first, y.next), (x.next, y.next) as texel()
// reads them, the format chosen once.
void texel_quad(const TextureSetup& t, const TexLevel& l, TexelPair x, TexelPair y, uint16_t out[4]) {
  const uint8_t* r0 = l.texels + static_cast<intptr_t>(y.first) * l.row_bytes;
  const uint8_t* r1 = l.texels + static_cast<intptr_t>(y.next) * l.row_bytes;
  switch (t.format) {
    case TexelFormat::kRgb565: {
      const uint16_t* a = reinterpret_cast<const uint16_t*>(r0);
      const uint16_t* b = reinterpret_cast<const uint16_t*>(r1);
      out[0] = a[x.first], out[1] = a[x.next], out[2] = b[x.first], out[3] = b[x.next];
      return;
    }
    case TexelFormat::kIndexed8:
      out[0] = t.palette[r0[x.first]], out[1] = t.palette[r0[x.next]];
      out[2] = t.palette[r1[x.first]], out[3] = t.palette[r1[x.next]];
      return;
    case TexelFormat::kGrey4: {
      const auto g = [](const uint8_t* row, int32_t i) {
        const uint8_t b = row[i >> 1];
        return kGrey4Rgb565[(i & 1) != 0 ? b >> 4 : b & 15];
      };
      out[0] = g(r0, x.first), out[1] = g(r0, x.next), out[2] = g(r1, x.first), out[3] = g(r1, x.next);
      return;
    }
  }
  out[0] = out[1] = out[2] = out[3] = 0;
}

}  // namespace

uint32_t sample(const TextureSetup& t, const TexLevel& l, int32_t u, int32_t v) {
  const int32_t iu = u >> kTexFrac, iv = v >> kTexFrac;  // floor
  if constexpr (kCompactCode) {
    // Armv6-M (the parts with the least flash): each axis wrapped once for both neighbours, the
    // format chosen once for the four texels. The same texels as below, so the same value.
    if (t.filter == TextureFilter::kNearest)
      return nearest_spread(texel(t, l, wrap_first(l.s, iu), wrap_first(l.t, iv)));
    const TexelPair x = wrap_pair(l.s, iu), y = wrap_pair(l.t, iv);
    uint16_t c[4];
    texel_quad(t, l, x, y, c);
    const uint32_t uf = static_cast<uint32_t>(u >> (kTexFrac - kWeight)) & (kWeightOne - 1);
    const uint32_t vf = static_cast<uint32_t>(v >> (kTexFrac - kWeight)) & (kWeightOne - 1);
    return bilinear(c[0], c[1], c[2], c[3], uf, vf);
  }
  if (t.filter == TextureFilter::kNearest) return nearest_spread(texel(t, l, wrap_index(l.s, iu), wrap_index(l.t, iv)));
  const uint32_t uf = static_cast<uint32_t>(u >> (kTexFrac - kWeight)) & (kWeightOne - 1);
  const uint32_t vf = static_cast<uint32_t>(v >> (kTexFrac - kWeight)) & (kWeightOne - 1);
  const int32_t x0 = wrap_index(l.s, iu), x1 = wrap_index(l.s, iu + 1);
  const int32_t y0 = wrap_index(l.t, iv), y1 = wrap_index(l.t, iv + 1);
  return bilinear(texel(t, l, x0, y0), texel(t, l, x1, y0), texel(t, l, x0, y1), texel(t, l, x1, y1), uf, vf);
}

namespace {

inline uint32_t at(const TexturedTriangle::Linear& l, uint32_t x, uint32_t row) {
  return l.a + x * l.dx + row * l.dy;
}

inline int32_t clamp_range(int32_t v, TexturedTriangle::Range r) {
  return v < r.lo ? r.lo : (v > r.hi ? r.hi : v);
}

int32_t corrected(int32_t a, QRecip rq);

// The exact point at pixel (x, row) of level lv. `fast`: the fast loops' triangles (no slivers,
// powers of two), where moving to level k is a rounding shift.
TexPoint endpoint_of(const TexturedTriangle& t, const TexLevel& lv, int32_t x, int32_t row, bool fast) {
  const uint32_t ux = static_cast<uint32_t>(x), ur = static_cast<uint32_t>(row);
  int32_t u = static_cast<int32_t>(at(t.u, ux, ur)), v = static_cast<int32_t>(at(t.v, ux, ur));
  int32_t r = static_cast<int32_t>(at(t.r, ux, ur)), g = static_cast<int32_t>(at(t.g, ux, ur)),
          b = static_cast<int32_t>(at(t.b, ux, ur));
  if (kTexPersp != precision::Perspective::kAffine && t.perspective) {
    const QRecip rq = q_recip(static_cast<int32_t>(at(t.q, ux, ur)), t.q_shift);
    if constexpr (kCompactCode) {
      // Armv6-M: q_correct's one out-of-line copy (the parts with the least flash).
      u = corrected(u, rq);
      v = corrected(v, rq);
      if (kPerspOn && t.color_perspective) r = corrected(r, rq), g = corrected(g, rq), b = corrected(b, rq);
    } else {
      u = q_correct(u, rq);
      v = q_correct(v, rq);
      if (kPerspOn && t.color_perspective) r = q_correct(r, rq), g = q_correct(g, rq), b = q_correct(b, rq);
    }
  }
  if (!fast && t.clamped) u = clamp_range(u, t.ru), v = clamp_range(v, t.rv);
  const auto unit = [](int32_t c) { return c < 0 ? 0 : (c > 65536 ? 65536 : c); };
  const bool bil = t.tex->filter == TextureFilter::kBilinear;
  if (fast) {
    // Powers of two: level k's scale is exactly 2^-k, so to_level is a rounding shift.
    const int k = lv.index;
    const int32_t half = bil ? 1 << (kTexFrac - 1) : 0;
    const auto down = [k, half](int32_t a) { return (k == 0 ? a : (a + (1 << (k - 1))) >> k) - half; };
    return {down(u), down(v), unit(r), unit(g), unit(b)};
  } else {
    return {to_level(u, lv.scale_s30, bil), to_level(v, lv.scale_t30, bil), unit(r), unit(g), unit(b)};
  }
}

// q_correct, one copy for the per-span level choice below (the segment ends keep it inline,
// except on Armv6-M).
[[gnu::noinline]] int32_t corrected(int32_t a, QRecip rq) {
  return q_correct(a, rq);
}

// |∂a/∂x| for a premultiplied slot A (value a = A·2^qshift/q) with steps dA, dq: exactly
// (dA·2^qshift − a·dq)/q, saturated. Armv6-M: one out-of-line copy, with mul64_setup's product
// (the parts with the least flash).
FIXSHADE_V6M_OUTLINE uint32_t derivative(int32_t a, int32_t dA, int32_t dq, QRecip rq, int qshift) {
  const int64_t num = (int64_t{dA} * (int64_t{1} << qshift)) - mul64_setup(a, dq);
  int64_t n = num >> qshift;
  n = n > INT32_MAX / 2 ? INT32_MAX / 2 : (n < -(INT32_MAX / 2) ? -(INT32_MAX / 2) : n);
  const int32_t d = corrected(static_cast<int32_t>(n), rq);
  return static_cast<uint32_t>(d < 0 ? -d : d);
}

// The mipmap level of the span starting at (x, row): from ρ there (texture.hpp).
int span_level_of(const TexturedTriangle& t, int32_t x, int32_t row) {
  const uint32_t ux = static_cast<uint32_t>(x), ur = static_cast<uint32_t>(row);
  const QRecip rq = q_recip(static_cast<int32_t>(at(t.q, ux, ur)), t.q_shift);
  const int32_t dqx = static_cast<int32_t>(t.q.dx), dqy = static_cast<int32_t>(t.q.dy);
  uint32_t rho = 0;  // the largest of |∂u/∂x|, |∂u/∂y|, |∂v/∂x|, |∂v/∂y|
  const TexturedTriangle::Linear* const coords[2] = {&t.u, &t.v};
  for (const TexturedTriangle::Linear* c : coords) {
    const int32_t a = corrected(static_cast<int32_t>(at(*c, ux, ur)), rq);
    const uint32_t d[2] = {derivative(a, static_cast<int32_t>(c->dx), dqx, rq, t.q_shift),
                           derivative(a, static_cast<int32_t>(c->dy), dqy, rq, t.q_shift)};
    for (const uint32_t e : d) rho = e > rho ? e : rho;
  }
  return mip_level(rho, t.tex->level_count);
}

// Step from a to b over n pixels: the truncated quotient (|a + k·step − a| ≤ |b − a| for k ≤ n).
inline int32_t step_of(int32_t a, int32_t b, int32_t n) {
  return n == kTexSegment ? (b - a) / kTexSegment : (b - a) / n;
}

struct Steps {
  int32_t du, dv, dr, dg, db;
  uint32_t dz;
};

// n pixels from (cp, zp) on, the general loop: depth z, the point p, stepping by s.
void generic_pixels(const TexturedTriangle& t, const TexLevel& lv, uint16_t* cp, uint16_t* zp, int32_t n, uint32_t z,
                    TexPoint p, const Steps& s, int32_t x, int32_t row) {
  const bool depth_test = !compiled(feature::kNoDepthTest) || t.depth_test;
  const bool dither = compiled(feature::kDither) && t.dither;
  for (int32_t k = 0; k < n; ++k) {
    const uint32_t zv = z >> kDepthFrac;
    if (!depth_test || zv < zp[k]) {
      if (depth_test) zp[k] = static_cast<uint16_t>(zv);
      const TexColor c{static_cast<uint32_t>(p.r), static_cast<uint32_t>(p.g), static_cast<uint32_t>(p.b)};
      const uint32_t f = sample(*t.tex, lv, p.u, p.v);
      if (dither) {
        const ModulatedUnits m = modulate_units(f, c);
        cp[k] = pack565_dither<16>(m.r, m.g, m.b, x + k, row);
      } else {
        cp[k] = modulate(f, c);
      }
    }
    z += s.dz;
    p.u += s.du, p.v += s.dv, p.r += s.dr, p.g += s.dg, p.b += s.db;
  }
}

// What the fast loops read of a level: RGB565, both sizes powers of two, repeat on both axes.
struct FastLevel {
  const uint16_t* texels;
  uint32_t wm, hm;  // size − 1
  uint32_t lw;      // log2 width
};

// How the lit colour enters the fast loops: stepped per pixel (Gouraud, modulate), one colour
// for the segment (flat, or lighting that does not vary), or 1 (replace: the texel itself).
enum class Lit : uint8_t { kVarying, kConstant, kOne };

// n pixels with the depth test, the fast loops: the same values as generic_pixels.
template <bool kBilinear, Lit kLit>
void fast_pixels(uint16_t* cp, uint16_t* zp, int32_t n, uint32_t z, uint32_t dz, const TexPoint& p, const Steps& s,
                 FastLevel fl) {
  const uint16_t* const tex = fl.texels;
  const uint32_t wm = fl.wm, hm = fl.hm, lw = fl.lw;
  uint32_t u = static_cast<uint32_t>(p.u), v = static_cast<uint32_t>(p.v);
  const uint32_t du = static_cast<uint32_t>(s.du), dv = static_cast<uint32_t>(s.dv);
  uint32_t cr = static_cast<uint32_t>(p.r), cg = static_cast<uint32_t>(p.g), cb = static_cast<uint32_t>(p.b);
  const uint32_t dr = static_cast<uint32_t>(s.dr), dg = static_cast<uint32_t>(s.dg), db = static_cast<uint32_t>(s.db);
  for (int32_t k = 0; k < n; ++k) {
    const uint32_t zv = z >> kDepthFrac;
    if (zv < zp[k]) {
      zp[k] = static_cast<uint16_t>(zv);
      // Arithmetic shifts of the (possibly negative) coordinates, then the masks: floor, wrapped.
      const uint32_t iu = static_cast<uint32_t>(static_cast<int32_t>(u) >> kTexFrac);
      const uint32_t iv = static_cast<uint32_t>(static_cast<int32_t>(v) >> kTexFrac);
      if constexpr (!kBilinear) {
        const uint32_t t = tex[((iv & hm) << lw) + (iu & wm)];
        if constexpr (kLit == Lit::kOne) {
          cp[k] = static_cast<uint16_t>(t);
        } else {
          constexpr uint32_t kHalf = 1u << 15;
          const uint32_t r = ((t >> 11) * cr + kHalf) >> 16, g = (((t >> 5) & 63) * cg + kHalf) >> 16,
                         b = ((t & 31) * cb + kHalf) >> 16;
          cp[k] = static_cast<uint16_t>((r << 11) | (g << 5) | b);
        }
      } else {
        const uint32_t uf = (u >> (kTexFrac - kWeight)) & (kWeightOne - 1);
        const uint32_t vf = (v >> (kTexFrac - kWeight)) & (kWeightOne - 1);
        const uint16_t* r0 = tex + ((iv & hm) << lw);
        const uint16_t* r1 = tex + (((iv + 1) & hm) << lw);
        const uint32_t x0 = iu & wm, x1 = (iu + 1) & wm;
        const uint32_t f = bilinear(r0[x0], r0[x1], r1[x0], r1[x1], uf, vf);
        if constexpr (kLit == Lit::kOne) {
          const uint32_t q = ((f + Spread565::kHalf) >> kWeight) & Spread565::kMask;  // round(field/32)
          cp[k] = static_cast<uint16_t>(q | (q >> 16));
        } else {
          cp[k] = modulate(f, {cr, cg, cb});
        }
      }
    }
    z += dz;
    u += du, v += dv;
    if constexpr (kLit == Lit::kVarying) cr += dr, cg += dg, cb += db;
  }
}

template <bool kBilinear>
void fast_segment(uint16_t* cp, uint16_t* zp, int32_t n, uint32_t z, uint32_t dz, const TexPoint& p, const Steps& s,
                  FastLevel fl) {
  if constexpr (kCompactCode) {
    // Armv6-M: one loop per filter (the parts with the least flash). A constant lit colour is the
    // varying one with zero steps; and the colour 1 (65536 per channel) modulates each channel
    // to itself: nearest, (t_c·2^16 + 2^15) >> 16 = t_c; bilinear, (f_c·2^16 + 2^20) >> 21 =
    // (f_c + 16) >> 5, the rounding kOne takes (f_c + 16 < 2^11 carries into no other field).
    fast_pixels<kBilinear, Lit::kVarying>(cp, zp, n, z, dz, p, s, fl);
    return;
  }
  if (s.dr != 0 || s.dg != 0 || s.db != 0)
    fast_pixels<kBilinear, Lit::kVarying>(cp, zp, n, z, dz, p, s, fl);
  else if (p.r == 65536 && p.g == 65536 && p.b == 65536)
    fast_pixels<kBilinear, Lit::kOne>(cp, zp, n, z, dz, p, s, fl);
  else
    fast_pixels<kBilinear, Lit::kConstant>(cp, zp, n, z, dz, p, s, fl);
}

// textured_rows' row loop. kAnyLoop: the span loop is `loop`, chosen per segment at run time;
// otherwise it is L.
template <TexLoop L, bool kAnyLoop>
[[gnu::always_inline]] inline void rows_loop(const TexturedTriangle& t, const RowBatch& batch, TexLoop loop) {
  uint16_t* crow = t.color + static_cast<intptr_t>(batch.row0 - t.band_y) * t.color_stride;
  uint16_t* zrow = t.depth + static_cast<intptr_t>(batch.row0 - t.band_y) * t.depth_stride;
  int32_t row = batch.row0;
  const bool fast = kAnyLoop ? loop != TexLoop::kGeneric : L != TexLoop::kGeneric;
  for (int i = 0; i < batch.n; ++i, ++row, crow += t.color_stride, zrow += t.depth_stride) {
    const int32_t x0 = batch.x0[i], x1 = batch.x1[i];
    if (x0 >= x1) continue;
    const TexLevel& lv = t.tex->levels[t.level >= 0 ? t.level : span_level_of(t, x0, row)];
    uint32_t z = at(t.z, static_cast<uint32_t>(x0), static_cast<uint32_t>(row));
    TexPoint a = endpoint_of(t, lv, x0, row, fast);
    const FastLevel fl{reinterpret_cast<const uint16_t*>(lv.texels), lv.s.mask, lv.t.mask, lv.log2_width};
    for (int32_t x = x0; x < x1;) {
      const int32_t n = x1 - x < kTexSegment ? x1 - x : kTexSegment;
      Steps s{0, 0, 0, 0, 0, t.z.dx};
      TexPoint b = a;
      if (n > 1 || kTexSegment == 1) {
        b = endpoint_of(t, lv, x + n, row, fast);
        s.du = step_of(a.u, b.u, n), s.dv = step_of(a.v, b.v, n);
        s.dr = step_of(a.r, b.r, n), s.dg = step_of(a.g, b.g, n), s.db = step_of(a.b, b.b, n);
      }
      if constexpr (kAnyLoop) {
        if (loop == TexLoop::kGeneric)
          generic_pixels(t, lv, crow + x, zrow + x, n, z, a, s, x, row);
        else if (loop == TexLoop::kFastBilinear)
          fast_segment<true>(crow + x, zrow + x, n, z, t.z.dx, a, s, fl);
        else
          fast_segment<false>(crow + x, zrow + x, n, z, t.z.dx, a, s, fl);
      } else if constexpr (L == TexLoop::kGeneric) {
        generic_pixels(t, lv, crow + x, zrow + x, n, z, a, s, x, row);
      } else {
        fast_segment<L == TexLoop::kFastBilinear>(crow + x, zrow + x, n, z, t.z.dx, a, s, fl);
      }
      z += static_cast<uint32_t>(n) * t.z.dx;
      a = b;
      x += n;
    }
  }
}

// Armv6-M: one copy of the row loop for the general and both fast span loops (the parts with the
// least flash): the same steps in the same order, so the same pixels.
[[maybe_unused]] [[gnu::noinline]] void shared_rows(const TexturedTriangle& t, const RowBatch& batch, TexLoop loop) {
  rows_loop<TexLoop::kGeneric, true>(t, batch, loop);
}

}  // namespace

template <TexLoop L>
void textured_rows(const TexturedTriangle& t, const RowBatch& batch) {
  if constexpr (kCompactCode)
    shared_rows(t, batch, L);
  else
    rows_loop<L, false>(t, batch, L);
}

TexPoint textured_point(const TexturedTriangle& t, const TexLevel& lv, int32_t x, int32_t row) {
  return endpoint_of(t, lv, x, row, false);
}
int textured_span_level(const TexturedTriangle& t, int32_t x, int32_t row) {
  return span_level_of(t, x, row);
}

template void textured_rows<TexLoop::kFastNearest>(const TexturedTriangle&, const RowBatch&);
template void textured_rows<TexLoop::kFastBilinear>(const TexturedTriangle&, const RowBatch&);
template void textured_rows<TexLoop::kGeneric>(const TexturedTriangle&, const RowBatch&);

}  // namespace fixshade::internal
