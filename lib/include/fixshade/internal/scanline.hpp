// SPDX-License-Identifier: MIT
// fixshade/internal/scanline.hpp — integer scanline rasterisation with the top-left fill rule.
//
// Coordinate system: frame pixels, origin at the top-left corner, x to the right, y down.
// Pixel (px, py) covers [px, px+1) × [py, py+1); its centre is (px + ½, py + ½).
// Vertices are in subpixels: kSubpixel = 2^kSubpixelBits units per pixel (256 in the default
// precision, precision.hpp), so the centre of pixel (px, py) is (kSubpixel·px + kHalf,
// kSubpixel·py + kHalf).
//
// Fill rule (top-left, as D3D10 and GL implementations): a pixel centre is covered when it
// lies inside the triangle, or exactly on a left edge or on a horizontal top edge; a centre
// on a right or bottom edge is not. In scanline form: rows whose centre y_c satisfies
// y_top ≤ y_c < y_bottom, and in each row the centres x_c with x_left(y_c) ≤ x_c < x_right(y_c).
// So two triangles sharing an edge cover each centre on it exactly once, and a closed mesh
// has neither holes nor double hits. Zero-area triangles cover nothing. Both windings are
// drawn (culling is the pipeline's job).
//
// Exactness: edge positions are never rounded. Each edge keeps its column as an integer
// quotient and remainder of the exact rational x(y_c) (Bresenham-style), so the rule above
// holds exactly for every representable input: no drift, no epsilon. An edge starts at its
// own first row (set-up in 32-bit arithmetic: two 32-bit divisions) and can jump any number
// of rows exactly (Edge::jump), so a band or a clipped top edge starts mid-triangle with the
// same columns a full walk would reach.
//
// Bounds: vertex coordinates must satisfy |x|, |y| ≤ kMaxCoord (4096 px in subpixels); the
// pipeline guarantees it by clipping against a guard band. Spans are clipped to
// [0, width) × [row_begin, row_end) before anyone sees them, so a caller that writes only the
// pixels it is given never writes outside its buffer.
#pragma once

#include <cstdint>

#include "fixshade/config.hpp"
#include "fixshade/precision.hpp"

namespace fixshade::scanline {

inline constexpr int kSubpixelBits = BuildPrecision::subpixel_bits;
inline constexpr int32_t kSubpixel = 1 << kSubpixelBits;
// Half a pixel in subpixels. With 0 subpixel bits vertices sit on pixel corners and the
// centre offset is rounded down (a half-pixel shift of the whole image).
inline constexpr int32_t kHalf = kSubpixel / 2;
inline constexpr int32_t kMaxCoord = 4096 << kSubpixelBits;
// Edge set-up products xf·dy and f·dx stay below 2^(14 + 2·kSubpixelBits) ≤ 2^30.
static_assert(kSubpixelBits <= 8, "32-bit edge set-up needs subpixel_bits ≤ 8");

// floor(n / kSubpixel), rounding towards −∞: an arithmetic shift (kSubpixel is a power of two).
// C++17 leaves >> of a negative value to the implementation; GCC and Clang, the compilers
// fixshade supports, shift arithmetically (C++20 requires it), and the assertion checks it.
static_assert((-3 >> 1) == -2, "signed >> must shift arithmetically");
constexpr int32_t floor_subpixel(int32_t n) {
  return n >> kSubpixelBits;
}
// The first pixel row whose centre lies at or below y: ceil((y − kHalf) / kSubpixel).
constexpr int32_t first_row(int32_t y) {
  return -floor_subpixel(kHalf - y);
}

// One edge from (x0, y0) to (x1, y1), y1 > y0, walked one pixel row at a time from its first
// row (first_row(y0)). q is the first pixel whose centre is at or right of the edge in the
// current row: q = ceil(N / D) with N = (x0 − kHalf)·dy + (y_c − y0)·dx and D = kSubpixel·dy,
// and r = q·D − N ∈ [0, D).
// Set by init() before anything reads it (no default values: a triangle's edges are set up once
// per triangle, and zeroing them first is a memset on some cores).
struct Edge {
  int32_t q, r;  // current column and remainder
  int32_t step;  // floor(dx / dy): columns per row
  int32_t rem;   // kSubpixel·(dx − step·dy) ∈ [0, D)
  int32_t den;   // D = kSubpixel·dy ≤ 2^29

  // Set up at row first_row(y0). With x0 − kHalf = S·xi + xf (xf ∈ [0, S)) and
  // f = y_c − y0 ∈ [0, S): q = xi + ceil((xf·dy + f·dx) / D), every term below 2^30.
  constexpr void init(int32_t x0, int32_t y0, int32_t x1, int32_t y1) {
    const int32_t dx = x1 - x0, dy = y1 - y0;
    den = dy * kSubpixel;
    const int32_t xi = floor_subpixel(x0 - kHalf);
    const int32_t xf = x0 - kHalf - xi * kSubpixel;
    const int32_t f = first_row(y0) * kSubpixel + kHalf - y0;
    const int32_t n = xf * dy + f * dx;
    int32_t t = n / den;
    int32_t m = n - t * den;  // (−D, D), the sign of n
    if (m > 0) {
      t += 1;
      m -= den;
    }
    q = xi + t;
    r = -m;
    int32_t s = dx / dy;
    int32_t sm = dx - s * dy;
    if (sm < 0) {
      s -= 1;
      sm += dy;
    }
    step = s;
    rem = sm * kSubpixel;
  }
  // One row down. Returns 1 when the column moved one further than step (a carry).
  constexpr int32_t advance() {
    q += step;
    r -= rem;
    if (r < 0) {
      r += den;
      q += 1;
      return 1;
    }
    return 0;
  }
  // k ≥ 0 rows down at once, exactly as k calls of advance(). Returns the number of carries c,
  // so the column moved by k·step + c.
  constexpr int32_t jump(int32_t k) {
    const int64_t rk = int64_t{r} - int64_t{k} * rem;  // > −2^13·2^29
    int32_t c = 0;
    if (rk < 0) c = static_cast<int32_t>((-rk + den - 1) / den);
    q += k * step + c;
    r = static_cast<int32_t>(rk + int64_t{c} * den);
    return c;
  }
};

// A triangle sorted by y and split at its middle vertex: rows [row_top, row_mid) lie between
// the long edge v0→v2 and the short edge v0→v1, rows [row_mid, row_bottom) between the long
// edge and v1→v2. long_left tells on which side the long edge is.
struct Triangle {
  int32_t x[3], y[3];  // sorted: y[0] ≤ y[1] ≤ y[2]
  int32_t row_top, row_mid, row_bottom;
  bool long_left;
};

// Sorts the vertices and finds the rows, given twice the signed area of (x, y) in its own
// order (area2 ≠ 0; zero-area triangles cover nothing and are never set up).
inline void sort_triangle_of(const int32_t x[3], const int32_t y[3], int64_t area2, Triangle* t) {
  int i0 = 0, i1 = 1, i2 = 2;
  bool odd = false;  // an odd permutation flips the sign of the area
  if (y[i1] < y[i0]) {
    const int s = i0;
    i0 = i1;
    i1 = s;
    odd = !odd;
  }
  if (y[i2] < y[i1]) {
    const int s = i1;
    i1 = i2;
    i2 = s;
    odd = !odd;
  }
  if (y[i1] < y[i0]) {
    const int s = i0;
    i0 = i1;
    i1 = s;
    odd = !odd;
  }
  t->x[0] = x[i0], t->x[1] = x[i1], t->x[2] = x[i2];
  t->y[0] = y[i0], t->y[1] = y[i1], t->y[2] = y[i2];
  FIXSHADE_ASSERT(t->x[0] >= -kMaxCoord && t->x[0] <= kMaxCoord && t->y[0] >= -kMaxCoord && t->y[2] <= kMaxCoord);
  FIXSHADE_ASSERT(t->x[1] >= -kMaxCoord && t->x[1] <= kMaxCoord && t->x[2] >= -kMaxCoord && t->x[2] <= kMaxCoord);
  // The sign of the sorted triangle's area tells on which side the middle vertex lies (y down):
  // > 0 means v1 is right of the long edge v0→v2, so the long edge is the left one.
  t->long_left = (area2 > 0) != odd;
  t->row_top = first_row(t->y[0]);
  t->row_mid = first_row(t->y[1]);
  t->row_bottom = first_row(t->y[2]);
}
// Armv6-M (kCompactCode): one out-of-line copy for the whole library (raster.cpp), instead of
// one per set-up (the parts with the least flash).
void sort_triangle_outline(const int32_t x[3], const int32_t y[3], int64_t area2, Triangle* t);
inline void sort_triangle(const int32_t x[3], const int32_t y[3], int64_t area2, Triangle* t) {
  if constexpr (kCompactCode) {
    sort_triangle_outline(x, y, area2, t);
    return;
  }
  sort_triangle_of(x, y, area2, t);
}

// Twice the signed area (x1 − x0)(y2 − y0) − (x2 − x0)(y1 − y0), exact.
inline int64_t area2_of(const int32_t x[3], const int32_t y[3]) {
  return int64_t{x[1] - x[0]} * (y[2] - y[0]) - int64_t{x[2] - x[0]} * (y[1] - y[0]);
}

// The edges of the current part of a triangle walk, positioned at row `row` (≥ the part's
// first row). Used by for_each_span and by the pipeline's row walkers, so that both cover the
// same pixels.
FIXSHADE_V6M_OUTLINE inline void start_edge(Edge& e, int32_t x0, int32_t y0, int32_t x1, int32_t y1, int32_t row) {
  e.init(x0, y0, x1, y1);
  const int32_t k = row - first_row(y0);
  if (k > 0) e.jump(k);
}

// Calls span(py, px_begin, px_end) for every row py in [row_begin, row_end) that the
// triangle covers, with the covered columns [px_begin, px_end) clipped to [0, width);
// empty spans are not reported. Rows are reported top to bottom.
template <typename SpanFn>
void for_each_span(const int32_t x[3], const int32_t y[3], int32_t width, int32_t row_begin, int32_t row_end,
                   SpanFn&& span) {
  const int64_t area2 = area2_of(x, y);
  if (area2 == 0) return;
  Triangle t;
  sort_triangle(x, y, area2, &t);
  const int32_t lo = t.row_top > row_begin ? t.row_top : row_begin;
  const int32_t hi = t.row_bottom < row_end ? t.row_bottom : row_end;
  if (lo >= hi) return;
  Edge long_edge, short_edge;
  start_edge(long_edge, t.x[0], t.y[0], t.x[2], t.y[2], lo);
  Edge& left = t.long_left ? long_edge : short_edge;
  Edge& right = t.long_left ? short_edge : long_edge;
  auto walk = [&](int32_t from, int32_t to) {
    for (int32_t py = from; py < to; ++py) {
      const int32_t xl = left.q < 0 ? 0 : left.q;
      const int32_t xr = right.q > width ? width : right.q;
      if (xl < xr) span(py, xl, xr);
      left.advance();
      right.advance();
    }
  };
  const int32_t mid = t.row_mid < lo ? lo : (t.row_mid > hi ? hi : t.row_mid);
  if (lo < mid) {
    start_edge(short_edge, t.x[0], t.y[0], t.x[1], t.y[1], lo);
    walk(lo, mid);
  }
  if (mid < hi) {
    start_edge(short_edge, t.x[1], t.y[1], t.x[2], t.y[2], mid);
    walk(mid, hi);
  }
}

}  // namespace fixshade::scanline
