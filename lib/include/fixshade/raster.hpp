// SPDX-License-Identifier: MIT
// fixshade/raster.hpp — integer scanline rasterisation with the top-left fill rule.
//
// Coordinate system: frame pixels, origin at the top-left corner, x to the right, y down.
// Pixel (px, py) covers [px, px+1) × [py, py+1); its centre is (px + ½, py + ½).
// Vertices are in subpixels: kSubpixel = 2^kSubpixelBits units per pixel (16 in the
// default precision, precision.hpp), so the centre of pixel (px, py) is
// (kSubpixel·px + kHalf, kSubpixel·py + kHalf).
//
// Fill rule (top-left, as D3D10 and GL implementations): a pixel centre is covered when it
// lies inside the triangle, or exactly on a left edge or on a horizontal top edge; a centre
// on a right or bottom edge is not. In scanline form: rows whose centre y_c satisfies
// y_top ≤ y_c < y_bottom, and in each row the centres x_c with x_left(y_c) ≤ x_c < x_right(y_c).
// So two triangles sharing an edge cover each centre on it exactly once, and a closed mesh
// has neither holes nor double hits. Zero-area triangles cover nothing. Both windings are
// drawn (culling is the pipeline's job).
//
// Exactness: edge positions are never rounded. Each edge keeps x_left as an integer
// quotient and remainder of the exact rational x(y_c) (Bresenham-style), so the rule above
// holds exactly for every representable input: no drift, no epsilon.
//
// Bounds: vertex coordinates must satisfy |x|, |y| ≤ kMaxCoord (4096 px in subpixels);
// the pipeline guarantees it by clipping against a guard band. Spans are clipped to
// [0, width) × [row_begin, row_end) before the callback sees them, so a caller that writes
// only the pixels it is given never writes outside its buffer.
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

namespace detail {

// floor(n / d) and ceil(n / d) for d > 0, using 32-bit division when the operands fit
// (a 64-bit divide is a slow library call on Cortex-M).
constexpr int64_t floor_div(int64_t n, int64_t d) {
  int64_t q = 0;
  if (n >= INT32_MIN && n <= INT32_MAX && d <= INT32_MAX)
    q = static_cast<int32_t>(n) / static_cast<int32_t>(d);
  else
    q = n / d;
  return (q * d > n) ? q - 1 : q;
}
constexpr int64_t ceil_div(int64_t n, int64_t d) {
  return -floor_div(-n, d);
}

// One edge from (x0, y0) to (x1, y1), y1 > y0, walked one pixel row at a time.
// q = first pixel whose centre is at or right of the edge in the current row:
// q = ceil(N / D) with N = (x0 − kHalf)·dy + (y_c − y0)·dx, D = kSubpixel·dy; r = q·D − N ∈ [0, D).
struct Edge {
  int32_t q = 0, r = 0;  // current column and remainder
  int32_t step = 0;      // floor(dx / dy): columns per row
  int32_t rem = 0;       // kSubpixel·(dx − step·dy) ∈ [0, D)
  int32_t den = 0;       // D = kSubpixel·dy ≤ 2^26

  constexpr void init(int32_t x0, int32_t y0, int32_t x1, int32_t y1, int32_t row) {
    const int32_t dx = x1 - x0, dy = y1 - y0;
    den = dy * kSubpixel;
    const int64_t n = int64_t{x0 - kHalf} * dy + int64_t{row * kSubpixel + kHalf - y0} * dx;
    const int64_t qq = ceil_div(n, den);
    q = static_cast<int32_t>(qq);
    r = static_cast<int32_t>(qq * den - n);
    step = static_cast<int32_t>(floor_div(dx, dy));
    rem = (dx - step * dy) * kSubpixel;
  }
  constexpr void advance() {
    q += step;
    r -= rem;
    if (r < 0) {
      r += den;
      q += 1;
    }
  }
};

}  // namespace detail

// Calls span(py, px_begin, px_end) for every row py in [row_begin, row_end) that the
// triangle covers, with the covered columns [px_begin, px_end) clipped to [0, width);
// empty spans are not reported. Rows are reported top to bottom.
template <typename SpanFn>
void for_each_span(const int32_t x[3], const int32_t y[3], int32_t width, int32_t row_begin, int32_t row_end,
                   SpanFn&& span) {
  // Sort the vertices by y.
  int i0 = 0, i1 = 1, i2 = 2;
  if (y[i1] < y[i0]) {
    int t = i0;
    i0 = i1;
    i1 = t;
  }
  if (y[i2] < y[i1]) {
    int t = i1;
    i1 = i2;
    i2 = t;
  }
  if (y[i1] < y[i0]) {
    int t = i0;
    i0 = i1;
    i1 = t;
  }
  const int32_t x0 = x[i0], y0 = y[i0], x1 = x[i1], y1 = y[i1], x2 = x[i2], y2 = y[i2];
  FIXSHADE_ASSERT(x0 >= -kMaxCoord && x0 <= kMaxCoord && y0 >= -kMaxCoord && y2 <= kMaxCoord);
  FIXSHADE_ASSERT(x1 >= -kMaxCoord && x1 <= kMaxCoord && x2 >= -kMaxCoord && x2 <= kMaxCoord);
  // Sign of the area tells on which side the middle vertex lies (y down): > 0 means v1 is
  // right of the long edge v0→v2, so the long edge is the left one.
  const int64_t area2 = int64_t{x1 - x0} * (y2 - y0) - int64_t{x2 - x0} * (y1 - y0);
  if (area2 == 0) return;
  const bool long_left = area2 > 0;

  // Rows whose centre lies in [y_top, y_bottom): py from ceil((y − kHalf)/kSubpixel).
  auto first_row = [](int32_t yy) { return static_cast<int32_t>(detail::ceil_div(int64_t{yy} - kHalf, kSubpixel)); };
  const int32_t r0 = first_row(y0), r1 = first_row(y1), r2 = first_row(y2);
  const int32_t lo = r0 > row_begin ? r0 : row_begin;
  const int32_t hi = r2 < row_end ? r2 : row_end;
  if (lo >= hi) return;

  // Two parts, each a plain loop with fixed left and right edges: rows [lo, r1) between the
  // long edge and v0→v1, rows [r1, hi) between the long edge and v1→v2.
  detail::Edge long_edge;
  long_edge.init(x0, y0, x2, y2, lo);
  auto walk = [&](detail::Edge& left, detail::Edge& right, int32_t from, int32_t to) {
    for (int32_t py = from; py < to; ++py) {
      const int32_t xl = left.q < 0 ? 0 : left.q;
      const int32_t xr = right.q > width ? width : right.q;
      if (xl < xr) span(py, xl, xr);
      left.advance();
      right.advance();
    }
  };
  detail::Edge short_edge;
  detail::Edge& left = long_left ? long_edge : short_edge;
  detail::Edge& right = long_left ? short_edge : long_edge;
  const int32_t mid = r1 < lo ? lo : (r1 > hi ? hi : r1);
  if (lo < mid) {
    short_edge.init(x0, y0, x1, y1, lo);
    walk(left, right, lo, mid);
  }
  if (mid < hi) {
    short_edge.init(x1, y1, x2, y2, mid);
    walk(left, right, mid, hi);
  }
}

}  // namespace fixshade::scanline
