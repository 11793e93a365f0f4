// SPDX-License-Identifier: MIT
// fixshade/internal/setup.hpp — triangle set-up: the plane of each varying over the screen.
//
// A varying (depth, a colour channel, a normal or eye-position component, 1/w, …) has one raw
// int32 value per vertex; its plane is its value at the centre of a reference pixel and its
// steps per pixel in x and y. The value at pixel (px, py) is
//     at_ref + (px − px_ref)·dx + (py − py_ref)·dy      (modulo 2^32)
// evaluated exactly in wrapping 32-bit arithmetic, so stepping along a row or an edge gives the
// same value as evaluating it directly: rounding errors never accumulate, and a band started
// mid-triangle sees the values a full-frame walk would.
//
// Steps come from the barycentric gradients of the triangle, formed once per triangle:
// λ1 and λ2 (the weights of vertices 1 and 2) change by Lx_i per pixel in x and Ly_i in y,
// held as 32-bit mantissas M with one exponent e (L = M·2^-e), e = 32 whenever every |L| < ½
// (any triangle wider than two pixels across). A varying's step is then
//     dx = round(((a1 − a0)·Mx1 + (a2 − a0)·Mx2) / 2^e)      (likewise dy)
// two 32×32 → 64-bit products and, for e = 32, the high word of their sum: no division and no
// shift (one reciprocal, of the area, serves every varying of the triangle). Error of a step:
// ≤ ½ raw unit + (|Δa1| + |Δa2|)·2^-(e+1) + 2^-30·|true step| (the mantissas' rounding and the
// reciprocal's), so a value anywhere in the triangle is within a few raw units of the exact
// plane. A step or reference value beyond int32 (a sliver, or a huge range) sets `clamped`: the
// values are still exact modulo 2^32 for covered pixels whose true value fits, and span code
// clamps each value to the vertices' range.
#pragma once

#include <cstdint>

#include "fixshade/internal/imath.hpp"
#include "fixshade/internal/scanline.hpp"

namespace fixshade::internal {

// The plane of one varying (raw units of its format).
struct Plane {
  int32_t at_ref;  // value at the centre of the reference pixel
  int32_t dx, dy;  // per pixel
  int32_t lo, hi;  // the vertices' range: a covered pixel's exact value lies in it

  // Value at pixel (px, py) given the triangle's reference pixel (wrapping).
  int32_t at(int32_t px, int32_t py, int32_t px_ref, int32_t py_ref) const {
    return static_cast<int32_t>(static_cast<uint32_t>(at_ref) +
                                static_cast<uint32_t>(px - px_ref) * static_cast<uint32_t>(dx) +
                                static_cast<uint32_t>(py - py_ref) * static_cast<uint32_t>(dy));
  }
  int32_t clamp(int32_t v) const { return v < lo ? lo : (v > hi ? hi : v); }
};

// Per-triangle geometry shared by all its varyings.
struct TriangleGradients {
  int32_t x0, y0;              // vertex 0 in subpixels
  int32_t px_ref, py_ref;      // the pixel containing vertex 0
  int32_t ox, oy;              // from vertex 0 to that pixel's centre, subpixels, in (−S/2, S/2]
  int32_t mx1, mx2, my1, my2;  // λ1, λ2 per pixel in x and y, mantissas below 2^30
  int e = 0;                   // their exponent: L = M·2^-e
  bool clamped = false;        // some varying's step or reference value did not fit int32
};

// Sets up the gradients of the screen triangle x, y (subpixels) with twice its signed area
// area2 ≠ 0 (as cross2 of its edges).
inline void make_gradients(const int32_t x[3], const int32_t y[3], int64_t area2, TriangleGradients* g) {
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
  const auto take = [sh](int64_t v) {
    return static_cast<int32_t>(sh >= 0 ? v >> (sh > 63 ? 63 : sh) : v * (int64_t{1} << -sh));
  };
  g->mx1 = take(p[0]);
  g->mx2 = take(p[1]);
  g->my1 = take(p[2]);
  g->my2 = take(p[3]);
}

namespace setup_detail {
// round(v / 2^e) for e ≥ 1, or v·2^-e (wrapping) for e ≤ 0; tells whether it left int32.
inline int32_t scale_down(int64_t v, int e, bool* clamped) {
  int64_t r;
  if (e >= 1) {
    r = (v + (int64_t{1} << (e - 1))) >> e;
  } else {
    r = static_cast<int64_t>(static_cast<uint64_t>(v) << (-e > 62 ? 62 : -e));
    *clamped = true;
  }
  if (r > INT32_MAX || r < INT32_MIN) *clamped = true;
  return static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(r)));
}
}  // namespace setup_detail

// Sets pl to the plane of a varying with vertex values a0, a1, a2 (raw int32) over the
// triangle g (written in place: a triangle's planes are set up without copies).
inline void set_plane(TriangleGradients& g, int32_t a0, int32_t a1, int32_t a2, Plane& pl) {
  using setup_detail::scale_down;
  // The differences in 32 bits where they fit (a subtraction and an overflow test each).
  int32_t e1, e2;
  const bool fits = !__builtin_sub_overflow(a1, a0, &e1) && !__builtin_sub_overflow(a2, a0, &e2);
  if (g.e == 32 && fits) {
    // The common case: each step is the high word of a rounded 64-bit sum (modulo 2^64; the true
    // sum is below 2^62 in magnitude).
    const int64_t half = int64_t{1} << 31;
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
    pl.dx = scale_down(sx, g.e, &g.clamped);
    pl.dy = scale_down(sy, g.e, &g.clamped);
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

// The same, as a value.
inline Plane make_plane(TriangleGradients& g, int32_t a0, int32_t a1, int32_t a2) {
  Plane pl;
  set_plane(g, a0, a1, a2, pl);
  return pl;
}

}  // namespace fixshade::internal
