// SPDX-License-Identifier: MIT
#include "fixshade/mesh.hpp"

#include "fixshade/internal/imath.hpp"
#include "fixshade/internal/math.hpp"

namespace fixshade {

Status Mesh::validate() const {
  if (positions == nullptr || indices == nullptr || vertex_count == 0 || triangle_count == 0) return Status::kBadMesh;
  // A triangle's three indices per iteration (a third of the loop's branches).
  for (uint32_t t = 0; t < triangle_count; ++t) {
    const uint16_t* idx = indices + 3 * t;
    if (idx[0] >= vertex_count || idx[1] >= vertex_count || idx[2] >= vertex_count) return Status::kBadMesh;
  }
  return fixshade::validate(material);
}

namespace {
// (b − a) × (c − a) of the face idx, exact; false when an edge component exceeds 2^24 raw.
bool face_cross(const Vec3q* p, const uint16_t* idx, int64_t out[3]) {
  constexpr int64_t kLim = int64_t{1} << 24;
  if constexpr (kCompactCode) {
    // Armv6-M (the parts with the least flash; per mesh): the same edges and bound, one
    // component and one edge per step of a loop; |d| ≤ 2^24 as one unsigned compare.
    int32_t e[2][3];
    for (int m = 0; m < 2; ++m)
      for (int i = 0; i < 3; ++i) {
        const auto comp = [i](const Vec3q& v) { return i == 0 ? v.x.raw() : (i == 1 ? v.y.raw() : v.z.raw()); };
        const int64_t d = int64_t{comp(p[idx[m + 1]])} - comp(p[idx[0]]);
        if (static_cast<uint64_t>(d + kLim) > static_cast<uint64_t>(2 * kLim)) return false;
        e[m][i] = static_cast<int32_t>(d);
      }
    detail::cross_exact(e[0], e[1], out);  // the library's one copy
    return true;
  }
  const Vec3q a = p[idx[0]], b = p[idx[1]], c = p[idx[2]];
  const int64_t e1[3] = {int64_t{b.x.raw()} - a.x.raw(), int64_t{b.y.raw()} - a.y.raw(),
                         int64_t{b.z.raw()} - a.z.raw()};
  const int64_t e2[3] = {int64_t{c.x.raw()} - a.x.raw(), int64_t{c.y.raw()} - a.y.raw(),
                         int64_t{c.z.raw()} - a.z.raw()};
  for (int i = 0; i < 3; ++i)
    if (internal::abs64(e1[i]) > kLim || internal::abs64(e2[i]) > kLim) return false;
  // Each edge component within ±2^24 fits int32, so the products are mul64_setup's.
  for (int i = 0; i < 3; ++i) {
    const int j = i == 2 ? 0 : i + 1, k = 3 - i - j;  // (i + 1) mod 3, (i + 2) mod 3
    out[i] = internal::mul64_setup(static_cast<int32_t>(e1[j]), static_cast<int32_t>(e2[k])) -
             internal::mul64_setup(static_cast<int32_t>(e1[k]), static_cast<int32_t>(e2[j]));
  }
  return true;
}
// v·2^-s rounded down, narrowed (the caller bounds it to int32). Armv6-M: one out-of-line copy
// of the 64-bit shift (the parts with the least flash).
FIXSHADE_V6M_OUTLINE int32_t scaled(int64_t v, int s) {
  return static_cast<int32_t>(v >> s);
}
}  // namespace

FIXSHADE_V6M_COLD Status estimate_normals(const Vec3q* positions, uint16_t vertex_count, const uint16_t* indices,
                                          uint16_t triangle_count, Vec3<int32_t>* scratch, Vec3u* out) {
  if (positions == nullptr || indices == nullptr || scratch == nullptr || out == nullptr || vertex_count == 0)
    return Status::kBadMesh;
  for (uint32_t i = 0; i < uint32_t{triangle_count} * 3; ++i)
    if (indices[i] >= vertex_count) return Status::kBadMesh;
  // Pass 1: the largest cross-product component sets one common scale.
  int64_t mx = 0;
  for (uint32_t t = 0; t < triangle_count; ++t) {
    int64_t c[3];
    if (!face_cross(positions, indices + 3 * t, c)) return Status::kOutOfRange;
    for (const int64_t v : c) mx = internal::abs64(v) > mx ? internal::abs64(v) : mx;
  }
  // The busiest vertex bounds the per-vertex sum: with v faces each term must stay below
  // 2^31/v (a vertex may have up to 65535 faces), so no int32 sum can overflow.
  for (uint32_t i = 0; i < vertex_count; ++i) scratch[i] = {0, 0, 0};
  int32_t valence = 1;
  for (uint32_t i = 0; i < uint32_t{triangle_count} * 3; ++i) {
    const int32_t n = ++scratch[indices[i]].x;
    valence = n > valence ? n : valence;
  }
  const int64_t term_max = INT32_MAX / valence;
  int shift = 0;
  while ((mx >> shift) > (int64_t{1} << 20) || (mx >> shift) > term_max) ++shift;
  for (uint32_t i = 0; i < vertex_count; ++i) scratch[i] = {0, 0, 0};
  // Pass 2: sum the scaled face vectors per vertex (each ≤ min(2^20, 2^31/valence)).
  for (uint32_t t = 0; t < triangle_count; ++t) {
    int64_t c[3];
    (void)face_cross(positions, indices + 3 * t, c);
    const int32_t cx = scaled(c[0], shift), cy = scaled(c[1], shift), cz = scaled(c[2], shift);
    for (uint32_t k = 0; k < 3; ++k) {
      Vec3<int32_t>& s = scratch[indices[3 * t + k]];
      s.x += cx;
      s.y += cy;
      s.z += cz;
    }
  }
  for (uint32_t i = 0; i < vertex_count; ++i) {
    Vec3u n;
    if (normalize(scratch[i].x, scratch[i].y, scratch[i].z, &n))
      out[i] = n;
    else
      out[i] = raw3u(0, 0, 16384);
  }
  return Status::kOk;
}

}  // namespace fixshade
