// SPDX-License-Identifier: MIT
// Clipping in homogeneous space (internal/clip.hpp).
#include "fixshade/internal/clip.hpp"

#include "fixshade/fixed.hpp"
#include "fixshade/internal/imath.hpp"
#include "fixshade/internal/vertex.hpp"

namespace fixshade::internal {

namespace {
// a + (b − a)·t/2^30, rounded half up (t in Q30, 0 ≤ t ≤ 2^30). Armv6-M: one out-of-line copy for
// the coordinates and the weights (the parts with the least flash; clipped vertices only).
FIXSHADE_V6M_OUTLINE int32_t lerp30(int32_t a, int32_t b, int64_t t) {
  return static_cast<int32_t>(a + detail::shift_round((int64_t{b} - a) * t, 30));
}
}  // namespace

int clip_polygon(const ClipVertex* in, int n, ClipVertex* out, int axis, int32_t sign, int32_t k) {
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
      for (int j = 0; j < 4; ++j) v.c[j] = lerp30(a.c[j], b.c[j], t);
      int32_t s = 0;
      for (int j = 0; j < 2; ++j) {
        v.bary[j] = lerp30(a.bary[j], b.bary[j], t);
        s += v.bary[j];
      }
      v.bary[2] = (1 << 30) - s;  // weights sum to exactly 2^30
      out[m++] = v;
    }
  }
  return m;
}

int clip_triangle_planes(ClipVertex* a, ClipVertex* b, uint8_t oc_or, int32_t guard, ClipVertex** result) {
  struct Plane {
    uint8_t bit, axis;
    int8_t sign;
    bool guarded;
  };
  static constexpr Plane kPlanes[6] = {{kClipNear, 2, 1, false},  {kClipFar, 2, -1, false},  {kClipLeft, 0, 1, true},
                                       {kClipRight, 0, -1, true}, {kClipBottom, 1, 1, true}, {kClipTop, 1, -1, true}};
  int n = 3;
  ClipVertex* in = a;
  ClipVertex* out = b;
  for (const Plane& q : kPlanes) {
    if ((oc_or & q.bit) == 0) continue;
    n = clip_polygon(in, n, out, q.axis, q.sign, q.guarded ? guard : 1);
    ClipVertex* tmp = in;
    in = out;
    out = tmp;
    if (n < 3) break;
  }
  *result = in;
  return n;
}

}  // namespace fixshade::internal
