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
void make_gradients(const int32_t x[3], const int32_t y[3], int64_t area2, TriangleGradients* g);

namespace setup_detail {
// round(v / 2^e) for e ≥ 1, or v·2^-e (wrapping) for e ≤ 0; tells whether it left int32.
// Armv6-M: one out-of-line copy of its variable 64-bit shifts for both steps of set_plane's
// rarer path (slivers and huge triangles).
FIXSHADE_V6M_OUTLINE inline int32_t scale_down(int64_t v, int e, bool* clamped) {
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
void set_plane(TriangleGradients& g, int32_t a0, int32_t a1, int32_t a2, Plane& pl);

// The same, as a value.
inline Plane make_plane(TriangleGradients& g, int32_t a0, int32_t a1, int32_t a2) {
  Plane pl;
  set_plane(g, a0, a1, a2, pl);
  return pl;
}

}  // namespace fixshade::internal
