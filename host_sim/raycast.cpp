// SPDX-License-Identifier: MIT
// host_sim/raycast.cpp — see raycast.hpp.
#include "raycast.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "host_math.hpp"

namespace fixshade::host {

namespace {

double axis(V3 v, int a) {
  return a == 0 ? v.x : (a == 1 ? v.y : v.z);
}
V3 vmin(V3 a, V3 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
V3 vmax(V3 a, V3 b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}

}  // namespace

Occluders::Occluders(std::vector<std::array<V3, 3>> triangles) : tris_(std::move(triangles)) {
  nodes_.reserve(2 * tris_.size() + 1);
  if (!tris_.empty()) build(0, static_cast<uint32_t>(tris_.size()));
}

uint32_t Occluders::build(uint32_t first, uint32_t count) {
  const uint32_t id = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back({});
  V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (uint32_t i = first; i < first + count; ++i)
    for (const V3& v : tris_[i]) lo = vmin(lo, v), hi = vmax(hi, v);
  if (count <= 4) {
    nodes_[id] = {lo, hi, first, count};
    return id;
  }
  const V3 ext = hi - lo;
  const int a = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
  const auto centre = [a](const std::array<V3, 3>& t) { return axis(t[0], a) + axis(t[1], a) + axis(t[2], a); };
  const auto mid = tris_.begin() + first + count / 2;
  std::nth_element(tris_.begin() + first, mid, tris_.begin() + first + count,
                   [&](const std::array<V3, 3>& x, const std::array<V3, 3>& y) { return centre(x) < centre(y); });
  const uint32_t left = build(first, count / 2);
  build(first + count / 2, count - count / 2);
  nodes_[id] = {lo, hi, left, 0};
  return id;
}

bool Occluders::blocked(V3 o, V3 d, double t_max) const {
  if (nodes_.empty()) return false;
  const double eps = 1e-6 * (1 + (std::isfinite(t_max) ? t_max : 0));
  const double t_hi = std::isfinite(t_max) ? t_max - eps : std::numeric_limits<double>::infinity();
  const V3 inv{1 / d.x, 1 / d.y, 1 / d.z};
  uint32_t stack[128];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const Node& nd = nodes_[stack[--sp]];
    // Slab test.
    double t0 = eps, t1 = t_hi;
    bool miss = false;
    for (int a = 0; a < 3 && !miss; ++a) {
      const double oa = axis(o, a), ia = axis(inv, a);
      double ta = (axis(nd.lo, a) - oa) * ia, tb = (axis(nd.hi, a) - oa) * ia;
      if (std::isnan(ta) || std::isnan(tb)) {  // d_a = 0 and o on a slab face
        if (oa < axis(nd.lo, a) || oa > axis(nd.hi, a)) miss = true;
        continue;
      }
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta), t1 = std::min(t1, tb);
      miss = t0 > t1;
    }
    if (miss) continue;
    if (nd.count == 0) {
      if (sp + 2 > 128) return false;
      stack[sp++] = nd.first;
      stack[sp++] = nd.first + 1;
      continue;
    }
    for (uint32_t i = nd.first; i < nd.first + nd.count; ++i) {
      const std::array<V3, 3>& t = tris_[i];
      const V3 e1 = t[1] - t[0], e2 = t[2] - t[0];
      const V3 pv = cross(d, e2);
      const double det = dot(e1, pv);
      if (std::fabs(det) < 1e-300) continue;
      const double id = 1 / det;
      const V3 tv = o - t[0];
      const double u = dot(tv, pv) * id;
      if (u < 0 || u > 1) continue;
      const V3 qv = cross(tv, e1);
      const double v = dot(d, qv) * id;
      if (v < 0 || u + v > 1) continue;
      const double tt = dot(e2, qv) * id;
      if (tt > eps && tt < t_hi) return true;
    }
  }
  return false;
}

}  // namespace fixshade::host
