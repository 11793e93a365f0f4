// SPDX-License-Identifier: MIT
// fixshade/internal/vertex.hpp — the vertex stage: model space → clip space → screen.
//
// Per vertex: clip = MVP·(p, 1), the outcode against near, far and the guard band, and for a
// vertex inside all of them the screen position in subpixels and the depth. Eye-space
// positions and normals (model-view, normal matrix) are formed only where lighting needs them.
//
// Arithmetic (all integer, the same on every target, so frames are bit-identical):
//   - clip and eye coordinates: round(Σ m·p / 2^16) + t in Q16.16, exact (dot3_q16_wrap) when
//     the vertex is inside the range where no coordinate can leave int32 (VertexTransform::
//     fast_limit, from the matrix, checked per vertex); otherwise saturating (transform_point).
//   - 1/w: a table first guess refined by one Newton step in 64 bits: within 2 units of 2^-31
//     relative. x/w and y/w in Q(ratio_bits) (≥ 17 fraction bits, enough for ±(guard + 2)),
//     z/w in Q1.30; screen coordinates rounded to subpixels: error ≤ ½ subpixel + 2^-9.
//   - depth = (z/w + 1)/2 · 65535 in UQ16.(depth_frac_bits) plus half a unit (so >> F rounds).
#pragma once

#include <cstdint>

#include "fixshade/mat.hpp"
#include "fixshade/vec.hpp"

namespace fixshade::internal {

inline constexpr uint8_t kClipNear = 1, kClipFar = 2, kClipLeft = 4, kClipRight = 8, kClipBottom = 16, kClipTop = 32;

// A matrix row for the exact wrapping sums: the three linear entries split in 16-bit halves
// (high signed, low unsigned) for cores without a long multiply, and the translation.
struct TransformRow {
  int32_t m[3];    // raw Q16.16
  int16_t hi[3];   // m >> 16
  uint16_t lo[3];  // m & 0xFFFF
  int32_t t;       // translation, raw Q16.16
};

struct VertexTransform {
  TransformRow mvp[4];  // model → clip
  TransformRow mv[3];   // model → eye
  int16_t nm[3][3];     // model → eye for normals: the cofactors of mv's 3×3 scaled so the largest entry is
                        // in [2^13, 2^14) (Q1.14; renormalised after use, only the direction counts)
  bool nm_valid;        // false for a singular model-view (no normal can be transformed)
  uint32_t fast_limit;  // a vertex with every |coordinate| (raw) ≤ this takes the exact wrapping sums
  int32_t guard;        // |x|, |y| ≤ guard·w in clip space keeps the screen within ±4096 px
  int32_t guard_w_max;  // INT32_MAX / guard: for larger |w|, guard·w passes every int32 coordinate
  int32_t frame_width, frame_height;
  int ratio_bits;  // fraction bits of x/w and y/w in project()
};

// Fills *out for the model-view matrix mv and the projection proj, for a frame of w × h pixels.
void make_vertex_transform(const Mat4& mv, const Mat4& proj, int32_t width, int32_t height, VertexTransform* out);

// Clip coordinates of the model-space point p.
void clip_coords(const VertexTransform& t, Vec3q p, int32_t c[4]);
// Eye-space position of p.
Vec3q eye_position(const VertexTransform& t, Vec3q p);
// Eye-space unit normal of the model-space normal n; false (zero vector) if it vanishes.
bool eye_normal(const VertexTransform& t, Vec3u n, Vec3u* out);
// Eye-space unit normal of the model-space triangle (a, b, c) (counter-clockwise = front);
// false if it is degenerate.
bool eye_face_normal(const VertexTransform& t, Vec3q a, Vec3q b, Vec3q c, Vec3u* out);

// Bit per clip plane the point is outside of (a vertex with w ≤ 0 is outside the near plane).
inline uint8_t outcode(const VertexTransform& t, const int32_t c[4]) {
  const int32_t x = c[0], y = c[1], z = c[2], w = c[3];
  uint8_t oc = 0;
  if (w <= 0 || z < -w) oc |= kClipNear;  // w = 0 with x = y = z = 0 passes every plane test
  if (z > w) oc |= kClipFar;
  // The side planes x ≥ −g·w, x ≤ g·w (likewise y) in 32 bits: where |g·w| > 2^31 − 1 ≥ |x|,
  // the sign of w decides (inside both, or outside both).
  if (w > t.guard_w_max) return oc;
  if (w < -t.guard_w_max) return oc | kClipLeft | kClipRight | kClipBottom | kClipTop;
  const int32_t gw = w * t.guard;
  if (x < -gw) oc |= kClipLeft;
  if (x > gw) oc |= kClipRight;
  if (y < -gw) oc |= kClipBottom;
  if (y > gw) oc |= kClipTop;
  return oc;
}

struct ScreenVertex {
  int32_t x, y;  // subpixels, |x|, |y| ≤ scanline::kMaxCoord
  uint32_t z;    // depth·2^F + 2^(F−1), F = depth_frac_bits
};
// Screen position and depth of a point inside the near plane and the guard band (w > 0).
ScreenVertex project(const VertexTransform& t, const int32_t c[4]);

}  // namespace fixshade::internal
