// SPDX-License-Identifier: MIT
// The span pass of textured triangles (internal/raster.hpp, TexturedTriangle).
//
// Each span is cut into segments of kTexSegment pixels. At both ends of a segment the texture
// coordinates (and the colours) are computed exactly from their planes — divided by q where they
// are perspective-correct — and moved to the span's mipmap level; inside, they step linearly. The
// colours step by the truncated quotient, so they never leave the range between their ends.
#include "fixshade/internal/raster.hpp"

namespace fixshade::internal {

namespace {

inline uint32_t at(const TexturedTriangle::Linear& l, uint32_t x, uint32_t row) {
  return l.a + x * l.dx + row * l.dy;
}

inline int32_t clamp_range(int32_t v, TexturedTriangle::Range r) {
  return v < r.lo ? r.lo : (v > r.hi ? r.hi : v);
}

// The exact point at pixel (x, row) of level lv.
TexPoint endpoint_of(const TexturedTriangle& t, const TexLevel& lv, int32_t x, int32_t row) {
  const uint32_t ux = static_cast<uint32_t>(x), ur = static_cast<uint32_t>(row);
  int32_t u = static_cast<int32_t>(at(t.u, ux, ur)), v = static_cast<int32_t>(at(t.v, ux, ur));
  int32_t r = static_cast<int32_t>(at(t.r, ux, ur)), g = static_cast<int32_t>(at(t.g, ux, ur)),
          b = static_cast<int32_t>(at(t.b, ux, ur));
  if (t.perspective) {
    const QRecip rq = q_recip(static_cast<int32_t>(at(t.q, ux, ur)));
    u = q_correct(u, rq);
    v = q_correct(v, rq);
    if (t.color_perspective) r = q_correct(r, rq), g = q_correct(g, rq), b = q_correct(b, rq);
  }
  if (t.clamped) u = clamp_range(u, t.ru), v = clamp_range(v, t.rv);
  const auto unit = [](int32_t c) { return c < 0 ? 0 : (c > 65536 ? 65536 : c); };
  const bool bil = t.tex->filter == TextureFilter::kBilinear;
  return {to_level(u, lv.scale_s30, bil), to_level(v, lv.scale_t30, bil), unit(r), unit(g), unit(b)};
}

// |∂a/∂x| for a premultiplied slot A (value a = A·2^kTexQShift/q) with steps dA, dq: exactly
// (dA·2^kTexQShift − a·dq)/q, saturated.
uint32_t derivative(int32_t a, int32_t dA, int32_t dq, QRecip rq) {
  const int64_t num = (int64_t{dA} * (int64_t{1} << kTexQShift)) - mul64(a, dq);
  int64_t n = num >> kTexQShift;
  n = n > INT32_MAX / 2 ? INT32_MAX / 2 : (n < -(INT32_MAX / 2) ? -(INT32_MAX / 2) : n);
  const int32_t d = q_correct(static_cast<int32_t>(n), rq);
  return static_cast<uint32_t>(d < 0 ? -d : d);
}

// The mipmap level of the span starting at (x, row): from ρ there (texture.hpp).
int span_level_of(const TexturedTriangle& t, int32_t x, int32_t row) {
  const uint32_t ux = static_cast<uint32_t>(x), ur = static_cast<uint32_t>(row);
  const int32_t U = static_cast<int32_t>(at(t.u, ux, ur)), V = static_cast<int32_t>(at(t.v, ux, ur));
  const QRecip rq = q_recip(static_cast<int32_t>(at(t.q, ux, ur)));
  const int32_t u = q_correct(U, rq), v = q_correct(V, rq);
  const int32_t dqx = static_cast<int32_t>(t.q.dx), dqy = static_cast<int32_t>(t.q.dy);
  uint32_t rho = derivative(u, static_cast<int32_t>(t.u.dx), dqx, rq);
  const uint32_t d[3] = {derivative(u, static_cast<int32_t>(t.u.dy), dqy, rq),
                         derivative(v, static_cast<int32_t>(t.v.dx), dqx, rq),
                         derivative(v, static_cast<int32_t>(t.v.dy), dqy, rq)};
  for (const uint32_t e : d) rho = e > rho ? e : rho;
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

// n pixels from (cp, zp) on: depth z, the point p, stepping by s.
template <TexLoop L>
void pixels(const TexturedTriangle& t, const TexLevel& lv, uint16_t* cp, uint16_t* zp, int32_t n, uint32_t z,
            TexPoint p, const Steps& s, int32_t x, int32_t row) {
  const bool depth_test = !compiled(feature::kNoDepthTest) || t.depth_test;
  for (int32_t k = 0; k < n; ++k) {
    const uint32_t zv = z >> kDepthFrac;
    if (!depth_test || zv < zp[k]) {
      if (depth_test) zp[k] = static_cast<uint16_t>(zv);
      const TexColor c{static_cast<uint32_t>(p.r), static_cast<uint32_t>(p.g), static_cast<uint32_t>(p.b)};
      if constexpr (L == TexLoop::kGeneric) {
        const uint32_t f = sample(*t.tex, lv, p.u, p.v);
        if (compiled(feature::kDither) && t.dither) {
          const ModulatedUnits m = modulate_units(f, c);
          cp[k] = pack565_dither<16>(m.r, m.g, m.b, x + k, row);
        } else {
          cp[k] = modulate(f, c);
        }
      } else {
        const uint16_t* tex = reinterpret_cast<const uint16_t*>(lv.texels);
        const uint32_t wm = lv.s.mask, hm = lv.t.mask;
        const int lw = lv.log2_width;
        const uint32_t iu = static_cast<uint32_t>(p.u >> kTexFrac), iv = static_cast<uint32_t>(p.v >> kTexFrac);
        if constexpr (L == TexLoop::kFastNearest) {
          cp[k] = modulate(nearest_spread(tex[((iv & hm) << lw) + (iu & wm)]), c);
        } else {
          const uint32_t uf = static_cast<uint32_t>(p.u >> (kTexFrac - kWeight)) & (kWeightOne - 1);
          const uint32_t vf = static_cast<uint32_t>(p.v >> (kTexFrac - kWeight)) & (kWeightOne - 1);
          const uint16_t* r0 = tex + ((iv & hm) << lw);
          const uint16_t* r1 = tex + (((iv + 1) & hm) << lw);
          const uint32_t x0 = iu & wm, x1 = (iu + 1) & wm;
          cp[k] = modulate(bilinear(r0[x0], r0[x1], r1[x0], r1[x1], uf, vf), c);
        }
      }
    }
    z += s.dz;
    p.u += s.du, p.v += s.dv, p.r += s.dr, p.g += s.dg, p.b += s.db;
  }
}

}  // namespace

template <TexLoop L>
void textured_rows(const TexturedTriangle& t, const RowBatch& batch) {
  uint16_t* crow = t.color + static_cast<intptr_t>(batch.row0 - t.band_y) * t.color_stride;
  uint16_t* zrow = t.depth + static_cast<intptr_t>(batch.row0 - t.band_y) * t.depth_stride;
  int32_t row = batch.row0;
  for (int i = 0; i < batch.n; ++i, ++row, crow += t.color_stride, zrow += t.depth_stride) {
    const int32_t x0 = batch.x0[i], x1 = batch.x1[i];
    if (x0 >= x1) continue;
    const TexLevel& lv = t.tex->levels[t.level >= 0 ? t.level : span_level_of(t, x0, row)];
    uint32_t z = at(t.z, static_cast<uint32_t>(x0), static_cast<uint32_t>(row));
    TexPoint a = endpoint_of(t, lv, x0, row);
    for (int32_t x = x0; x < x1;) {
      const int32_t n = x1 - x < kTexSegment ? x1 - x : kTexSegment;
      Steps s{0, 0, 0, 0, 0, t.z.dx};
      TexPoint b = a;
      if (n > 1 || kTexSegment == 1) {
        b = endpoint_of(t, lv, x + n, row);
        s.du = step_of(a.u, b.u, n), s.dv = step_of(a.v, b.v, n);
        s.dr = step_of(a.r, b.r, n), s.dg = step_of(a.g, b.g, n), s.db = step_of(a.b, b.b, n);
      }
      pixels<L>(t, lv, crow + x, zrow + x, n, z, a, s, x, row);
      z += static_cast<uint32_t>(n) * t.z.dx;
      a = b;
      x += n;
    }
  }
}

TexPoint textured_point(const TexturedTriangle& t, const TexLevel& lv, int32_t x, int32_t row) {
  return endpoint_of(t, lv, x, row);
}
int textured_span_level(const TexturedTriangle& t, int32_t x, int32_t row) {
  return span_level_of(t, x, row);
}

template void textured_rows<TexLoop::kFastNearest>(const TexturedTriangle&, const RowBatch&);
template void textured_rows<TexLoop::kFastBilinear>(const TexturedTriangle&, const RowBatch&);
template void textured_rows<TexLoop::kGeneric>(const TexturedTriangle&, const RowBatch&);

}  // namespace fixshade::internal
