// SPDX-License-Identifier: MIT
// fixshade/internal/clip.hpp — clipping in homogeneous space.
#pragma once

#include <cstdint>

namespace fixshade::internal {

// A vertex of the (possibly clipped) polygon being drawn.
struct ClipVertex {
  int32_t c[4];     // clip coordinates, Q16.16
  int32_t bary[3];  // Q2.30 weights of the source triangle's vertices, sum 2^30
};

// Sutherland–Hodgman against one plane: keeps the part of the convex polygon in[0 .. n) where
// dist(v) = sign·c[axis] + k·w ≥ 0 (k = 1 for near and far, the guard band for the sides) and
// writes it to out (room for n + 1 vertices); returns its vertex count. A new vertex lies on the
// plane up to the rounding of its coordinates (|dist| ≤ 4·k raw units, for any representable
// input: the interpolation parameter is formed with both distances scaled below 2^33), and its
// weights are those of the interpolation, summing to exactly 2^30.
int clip_polygon(const ClipVertex* in, int n, ClipVertex* out, int axis, int32_t sign, int32_t k);

// A triangle (a[0..3)) clipped against every plane that oc_or, the or of its vertices' outcodes,
// names (near, far, and the sides of the guard band, whose planes scale w by guard): clip_polygon
// per plane, alternating between a and b (12 vertices each). Returns the polygon's vertex count
// (< 3: nothing is left) and sets *result to the buffer that holds it.
int clip_triangle_planes(ClipVertex* a, ClipVertex* b, uint8_t oc_or, int32_t guard, ClipVertex** result);

}  // namespace fixshade::internal
