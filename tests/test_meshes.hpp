// SPDX-License-Identifier: MIT
// tests/test_meshes.hpp — small meshes for pipeline tests, generated in double and
// quantised to the library's formats (host-side test code).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "fixshade/mesh.hpp"

namespace fixshade::testing {

struct OwnedMesh {
  std::vector<Vec3q> positions;
  std::vector<Vec3u> normals;
  std::vector<uint16_t> indices;
  Mesh mesh() const {
    Mesh m;
    m.positions = positions.data();
    m.normals = normals.empty() ? nullptr : normals.data();
    m.indices = indices.data();
    m.vertex_count = static_cast<uint16_t>(positions.size());
    m.triangle_count = static_cast<uint16_t>(indices.size() / 3);
    return m;
  }
};

inline Q16_16 q16(double v) {
  return Q16_16::from_raw(static_cast<int32_t>(std::lround(v * 65536.0)));
}
inline Q2_14 q14(double v) {
  return Q2_14::from_raw(static_cast<int16_t>(std::lround(v * 16384.0)));
}

// UV sphere: single pole vertices, counter-clockwise seen from outside.
inline OwnedMesh uv_sphere(double r, int slices, int stacks) {
  OwnedMesh m;
  auto add = [&](double x, double y, double z) {
    m.positions.push_back({q16(r * x), q16(r * y), q16(r * z)});
    m.normals.push_back({q14(x), q14(y), q14(z)});
  };
  const double pi = 3.14159265358979323846;
  add(0, 1, 0);
  for (int i = 1; i < stacks; ++i) {
    const double phi = pi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double th = 2 * pi * j / slices;
      add(std::sin(phi) * std::cos(th), std::cos(phi), -std::sin(phi) * std::sin(th));
    }
  }
  add(0, -1, 0);
  const int south = static_cast<int>(m.positions.size()) - 1;
  auto ring = [&](int i, int j) { return static_cast<uint16_t>(1 + (i - 1) * slices + (j % slices)); };
  auto tri = [&](int a, int b, int c) {
    m.indices.push_back(static_cast<uint16_t>(a));
    m.indices.push_back(static_cast<uint16_t>(b));
    m.indices.push_back(static_cast<uint16_t>(c));
  };
  for (int j = 0; j < slices; ++j) tri(0, ring(1, j), ring(1, j + 1));
  for (int i = 1; i < stacks - 1; ++i)
    for (int j = 0; j < slices; ++j) {
      tri(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
      tri(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    }
  for (int j = 0; j < slices; ++j) tri(south, ring(stacks - 1, j + 1), ring(stacks - 1, j));
  return m;
}

}  // namespace fixshade::testing
