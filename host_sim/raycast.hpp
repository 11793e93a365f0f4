// SPDX-License-Identifier: MIT
// host_sim/raycast.hpp — exact segment visibility against a triangle soup (host only), for the
// ideal reference's shadows: a bounding-volume hierarchy (median split on the longest axis) and
// Möller–Trumbore intersection in double.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "scene.hpp"

namespace fixshade::host {

class Occluders {
 public:
  // Triangles in one space (the reference uses eye space). Builds the hierarchy.
  explicit Occluders(std::vector<std::array<V3, 3>> triangles);
  // True when some triangle crosses the open segment from + t·dir, t in (eps, t_max − eps),
  // eps = 1e-6·(1 + t_max) (so a point on a surface does not shadow itself); t_max may be
  // infinite (a directional light).
  bool blocked(V3 from, V3 dir, double t_max) const;
  size_t size() const { return tris_.size(); }

 private:
  struct Node {
    V3 lo, hi;
    uint32_t first, count;  // leaf: triangles [first, first + count); inner: count = 0, children first, first + 1
  };
  std::vector<std::array<V3, 3>> tris_;
  std::vector<Node> nodes_;
  uint32_t build(uint32_t first, uint32_t count);
};

}  // namespace fixshade::host
