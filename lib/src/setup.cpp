// SPDX-License-Identifier: MIT
// Triangle set-up (internal/setup.hpp): the gradients of a screen triangle and the plane of each
// varying, once per triangle. Out of line: one copy for the raster and the shadow-map passes.
#include "fixshade/internal/setup.hpp"

namespace fixshade::internal {

void make_gradients(const int32_t x[3], const int32_t y[3], int64_t area2, TriangleGradients* g) {
  constexpr int kB = scanline::kSubpixelBits;
  g->x0 = x[0];
  g->y0 = y[0];
  g->px_ref = scanline::floor_subpixel(x[0]);
  g->py_ref = scanline::floor_subpixel(y[0]);
  g->ox = g->px_ref * scanline::kSubpixel + scanline::kHalf - x[0];
  g->oy = g->py_ref * scanline::kSubpixel + scanline::kHalf - y[0];
  g->clamped = false;
  // λ1 = (dy2·X − dx2·Y)/A, λ2 = (dx1·Y − dy1·X)/A for subpixel offsets (X, Y) from vertex 0.
  const int32_t dx1 = x[1] - x[0], dy1 = y[1] - y[0], dx2 = x[2] - x[0], dy2 = y[2] - y[0];
  const bool neg = area2 < 0;
  const uint64_t a = neg ? 0 - static_cast<uint64_t>(area2) : static_cast<uint64_t>(area2);  // < 2^44
  // a = an·2^k with an in [2^31, 2^32) (truncated: relative error < 2^-31); y = 2^62/an, so
  // 1/|A| = y·2^-(62 + k).
  const int k = 32 - math_detail::clz64(a);
  const uint32_t an = static_cast<uint32_t>(k >= 0 ? a >> k : a << -k);
  const int32_t inv = static_cast<int32_t>(recip62(an));  // < 2^31
  const int32_t d[4] = {neg ? -dy2 : dy2, neg ? dy1 : -dy1, neg ? dx2 : -dx2, neg ? -dx1 : dx1};
  int64_t p[4];
  uint64_t m = 0;
  for (int i = 0; i < 4; ++i) {
    p[i] = mul64_setup(d[i], inv);  // |p| < 2^52
    m |= math_detail::abs_u64(p[i]);
  }
  // Per pixel (× S = 2^B): L = p·2^(B − 62 − k) = M·2^-e with M = p·2^(e + B − 62 − k), |M| < 2^30
  // (the largest at least 2^29 unless e is capped at 32, where the mantissas may be smaller).
  const int need = m == 0 ? 0 : 64 - math_detail::clz64(m) - 30;  // p >> need has ≤ 30 bits
  int sh = 62 + k - kB - 32;                                      // right shift of p for e = 32
  if (sh < need) sh = need;                                       // a sliver: |L| ≥ ½, e < 32
  g->e = 62 + k - kB - sh;
  if (g->e > 62) {  // steps far below one raw unit (a huge triangle): keep the shift within range
    sh += g->e - 62;
    g->e = 62;
  }
  // Armv6-M: one out-of-line copy of the variable 64-bit shift (the parts with the least flash).
  const auto take = [sh](int64_t v) FIXSHADE_V6M_OUTLINE {
    return static_cast<int32_t>(sh >= 0 ? v >> (sh > 63 ? 63 : sh) : v * (int64_t{1} << -sh));
  };
  g->mx1 = take(p[0]);
  g->mx2 = take(p[1]);
  g->my1 = take(p[2]);
  g->my2 = take(p[3]);
}

void set_plane(TriangleGradients& g, int32_t a0, int32_t a1, int32_t a2, Plane& pl) {
  using setup_detail::scale_down;
  // The differences in 32 bits where they fit (a subtraction and an overflow test each).
  int32_t e1, e2;
  const bool fits = !__builtin_sub_overflow(a1, a0, &e1) && !__builtin_sub_overflow(a2, a0, &e2);
  // The common case: each step is the high word of a rounded 64-bit sum (modulo 2^64; the true
  // sum is below 2^62 in magnitude).
  constexpr int64_t half = int64_t{1} << 31;
  if (!kCompactCode && g.e == 32 && fits) {
    pl.dx = static_cast<int32_t>((half + mul64_setup(e1, g.mx1) + mul64_setup(e2, g.mx2)) >>
                                 32);  // arithmetic shift: floor
    pl.dy = static_cast<int32_t>((half + mul64_setup(e1, g.my1) + mul64_setup(e2, g.my2)) >> 32);
  } else {
    int64_t sx, sy;
    if (fits) {
      sx = mul64_setup(e1, g.mx1) + mul64_setup(e2, g.mx2);  // each < 2^61
      sy = mul64_setup(e1, g.my1) + mul64_setup(e2, g.my2);
    } else {
      const int64_t d1 = int64_t{a1} - a0, d2 = int64_t{a2} - a0;
      // Differences up to 2^32: the products are split so no sum passes int64 (a rare path).
      const int32_t h1 = static_cast<int32_t>(d1 >> 1), h2 = static_cast<int32_t>(d2 >> 1);
      const int32_t l1 = static_cast<int32_t>(d1 & 1), l2 = static_cast<int32_t>(d2 & 1);
      sx = (mul64_setup(h1, g.mx1) + mul64_setup(h2, g.mx2)) * 2 + l1 * int64_t{g.mx1} + l2 * int64_t{g.mx2};
      sy = (mul64_setup(h1, g.my1) + mul64_setup(h2, g.my2)) * 2 + l1 * int64_t{g.my1} + l2 * int64_t{g.my2};
    }
    if (kCompactCode && g.e == 32 && fits) {
      // Armv6-M: the common case from the same sums (one copy of the products: the parts with
      // the least flash).
      pl.dx = static_cast<int32_t>((half + sx) >> 32);
      pl.dy = static_cast<int32_t>((half + sy) >> 32);
    } else {
      pl.dx = scale_down(sx, g.e, &g.clamped);
      pl.dy = scale_down(sy, g.e, &g.clamped);
    }
  }
  // Reference value: a0 + (ox·dx + oy·dy)/S, rounded. Without a long multiply: |ox|, |oy| ≤ S/2
  // ≤ 2^7, so with each step split into its high and low 16 bits every product fits 32 bits,
  //   ox·dx + oy·dy = (ox·dx_hi + oy·dy_hi)·2^16 + (ox·dx_lo + oy·dy_lo), dx_lo ∈ [0, 2^16),
  // and S ≤ 2^16 divides 2^16, so the division splits the same way (exact, the same value).
  int64_t off;
  if constexpr (kNoLongMultiply) {
    const int32_t off_hi = g.ox * (pl.dx >> 16) + g.oy * (pl.dy >> 16);  // |.| < 2^23
    const int32_t off_lo = g.ox * (pl.dx & 0xFFFF) + g.oy * (pl.dy & 0xFFFF) + (scanline::kSubpixel >> 1);  // < 2^24
    off = int64_t{off_hi} * (int64_t{1} << (16 - scanline::kSubpixelBits)) + (off_lo >> scanline::kSubpixelBits);
  } else {
    off = (mul64_setup(g.ox, pl.dx) + mul64_setup(g.oy, pl.dy) + (scanline::kSubpixel >> 1)) >> scanline::kSubpixelBits;
  }
  const int64_t ref = a0 + off;
  if (ref > INT32_MAX || ref < INT32_MIN) g.clamped = true;
  pl.at_ref = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(ref)));
  int32_t lo = a0, hi = a0;
  lo = a1 < lo ? a1 : lo, hi = a1 > hi ? a1 : hi;
  lo = a2 < lo ? a2 : lo, hi = a2 > hi ? a2 : hi;
  pl.lo = lo;
  pl.hi = hi;
}

}  // namespace fixshade::internal
