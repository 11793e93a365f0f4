// SPDX-License-Identifier: MIT
// host_sim/primitives.cpp — see primitives.hpp.
#include "primitives.hpp"

#include <algorithm>
#include <cmath>

#include "host_math.hpp"

namespace fixshade::host {

namespace {

uint32_t u32(int v) {
  return static_cast<uint32_t>(v);
}

void add_tri(MeshD* m, uint32_t a, uint32_t b, uint32_t c) {
  m->indices.push_back(a);
  m->indices.push_back(b);
  m->indices.push_back(c);
}

// Makes every triangle counter-clockwise seen from the side its vertex normals point to:
// the generators below emit a consistent order, this only guards the convention.
void orient_to_normals(MeshD* m) {
  for (size_t t = 0; t + 2 < m->indices.size(); t += 3) {
    const V3 a = m->positions[m->indices[t]], b = m->positions[m->indices[t + 1]], c = m->positions[m->indices[t + 2]];
    const V3 n = m->normals[m->indices[t]] + m->normals[m->indices[t + 1]] + m->normals[m->indices[t + 2]];
    if (dot(cross(b - a, c - a), n) < 0) std::swap(m->indices[t + 1], m->indices[t + 2]);
  }
}

}  // namespace

PrimitiveCounts sphere_counts(int slices, int stacks, bool textured) {
  const uint64_t s = static_cast<uint64_t>(slices), k = static_cast<uint64_t>(stacks);
  if (textured) return {(s + 1) * (k + 1), 2 * s * (k - 1)};
  return {s * (k - 1) + 2, 2 * s * (k - 1)};
}

MeshD make_sphere(double radius, int slices, int stacks, bool textured) {
  MeshD m;
  m.name = "sphere";
  if (textured) {
    // A grid of (slices + 1) × (stacks + 1) vertices: the seam (s = 0 and 1) and the poles (one
    // vertex per slice) repeated with their own texture coordinates; no degenerate triangles.
    for (int i = 0; i <= stacks; ++i) {
      const double theta = kPi * i / stacks;
      for (int j = 0; j <= slices; ++j) {
        const double phi = 2 * kPi * j / slices;
        const V3 n{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
        m.normals.push_back(n);
        m.positions.push_back(radius * n);
        m.texcoords.push_back({static_cast<double>(j) / slices, 1.0 - static_cast<double>(i) / stacks});
      }
    }
    auto at = [&](int i, int j) { return u32(i * (slices + 1) + j); };
    for (int i = 0; i < stacks; ++i)
      for (int j = 0; j < slices; ++j) {
        if (i > 0) add_tri(&m, at(i, j), at(i + 1, j), at(i + 1, j + 1));
        if (i + 1 < stacks) add_tri(&m, at(i, j), at(i + 1, j + 1), at(i, j + 1));
      }
    orient_to_normals(&m);
    return m;
  }
  auto add = [&](V3 n) {
    m.normals.push_back(n);
    m.positions.push_back(radius * n);
  };
  add({0, 1, 0});
  for (int i = 1; i < stacks; ++i) {
    const double theta = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2 * kPi * j / slices;
      add({std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)});
    }
  }
  add({0, -1, 0});
  const uint32_t south = u32(slices * (stacks - 1) + 1);
  auto ring = [&](int i, int j) { return u32(1 + (i - 1) * slices + (j % slices)); };  // i in 1..stacks-1
  for (int j = 0; j < slices; ++j) add_tri(&m, 0, ring(1, j), ring(1, j + 1));
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      add_tri(&m, ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
      add_tri(&m, ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    }
  for (int j = 0; j < slices; ++j) add_tri(&m, south, ring(stacks - 1, j + 1), ring(stacks - 1, j));
  orient_to_normals(&m);
  return m;
}

PrimitiveCounts torus_counts(int segments, int sides, bool textured) {
  const uint64_t n = static_cast<uint64_t>(segments) * static_cast<uint64_t>(sides);
  if (textured) return {(static_cast<uint64_t>(segments) + 1) * (static_cast<uint64_t>(sides) + 1), 2 * n};
  return {n, 2 * n};
}

MeshD make_torus(double major, double minor, int segments, int sides, bool textured) {
  MeshD m;
  m.name = "torus";
  // Textured: the seams repeated (segments + 1 rings of sides + 1 vertices), s around y, t around
  // the tube.
  const int ni = textured ? segments + 1 : segments, nj = textured ? sides + 1 : sides;
  for (int i = 0; i < ni; ++i) {
    const double phi = 2 * kPi * i / segments;
    const V3 c{major * std::cos(phi), 0, -major * std::sin(phi)};
    for (int j = 0; j < nj; ++j) {
      const double th = 2 * kPi * j / sides;
      const V3 n{std::cos(th) * std::cos(phi), std::sin(th), -std::cos(th) * std::sin(phi)};
      m.normals.push_back(n);
      m.positions.push_back(c + minor * n);
      if (textured) m.texcoords.push_back({static_cast<double>(i) / segments, static_cast<double>(j) / sides});
    }
  }
  auto at = [&](int i, int j) {
    return textured ? u32(i * (sides + 1) + j) : u32((i % segments) * sides + (j % sides));
  };
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < sides; ++j) {
      add_tri(&m, at(i, j), at(i + 1, j), at(i + 1, j + 1));
      add_tri(&m, at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  orient_to_normals(&m);
  return m;
}

PrimitiveCounts plane_counts(int subdivisions) {
  const uint64_t n = static_cast<uint64_t>(subdivisions);
  return {(n + 1) * (n + 1), 2 * n * n};
}

namespace {
// An n × n grid on the square centre + s·(u, v), s ∈ [−h, h]², all with normal nrm.
void add_grid(MeshD* m, V3 centre, V3 u, V3 v, V3 nrm, double h, int n) {
  const uint32_t base = static_cast<uint32_t>(m->positions.size());
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double a = -h + 2 * h * i / n, b = -h + 2 * h * j / n;
      m->positions.push_back(centre + a * u + b * v);
      m->normals.push_back(nrm);
      m->texcoords.push_back({static_cast<double>(i) / n, static_cast<double>(j) / n});
    }
  auto at = [&](int i, int j) { return base + u32(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      add_tri(m, at(i, j), at(i + 1, j), at(i + 1, j + 1));
      add_tri(m, at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
}
}  // namespace

MeshD make_plane(double size, int subdivisions) {
  MeshD m;
  m.name = "plane";
  add_grid(&m, {0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 0}, size / 2, subdivisions);
  orient_to_normals(&m);
  return m;
}

PrimitiveCounts cube_counts(int subdivisions) {
  const PrimitiveCounts f = plane_counts(subdivisions);
  return {6 * f.vertices, 6 * f.triangles};
}

MeshD make_cube(double size, int subdivisions) {
  MeshD m;
  m.name = "cube";
  const double h = size / 2;
  const V3 ax[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a) {
    const V3 n = ax[a], u = ax[(a + 1) % 3], v = ax[(a + 2) % 3];
    add_grid(&m, h * n, u, v, n, h, subdivisions);
    add_grid(&m, -h * n, u, v, -n, h, subdivisions);
  }
  orient_to_normals(&m);
  return m;
}

void estimate_normals_area(MeshD* mesh) {
  std::vector<V3> sum(mesh->positions.size());
  for (size_t t = 0; t + 2 < mesh->indices.size(); t += 3) {
    const uint32_t i0 = mesh->indices[t], i1 = mesh->indices[t + 1], i2 = mesh->indices[t + 2];
    const V3 a = mesh->positions[i0];
    const V3 fn = cross(mesh->positions[i1] - a, mesh->positions[i2] - a);  // |fn| = 2·area
    sum[i0] = sum[i0] + fn;
    sum[i1] = sum[i1] + fn;
    sum[i2] = sum[i2] + fn;
  }
  mesh->normals.resize(sum.size());
  for (size_t i = 0; i < sum.size(); ++i) {
    const double l = length(sum[i]);
    mesh->normals[i] = l > 0 && std::isfinite(l) ? (1.0 / l) * sum[i] : V3{0, 0, 1};
  }
  mesh->normals_estimated = true;
}

void triangulate_polygon(const V3* p, size_t n, std::vector<uint32_t>* out) {
  auto emit = [out](size_t a, size_t b, size_t c) {
    out->push_back(static_cast<uint32_t>(a));
    out->push_back(static_cast<uint32_t>(b));
    out->push_back(static_cast<uint32_t>(c));
  };
  if (n < 3) return;
  V3 normal{};
  for (size_t i = 0; i < n; ++i) {
    const V3 a = p[i] - p[0], b = p[(i + 1) % n] - p[0];  // relative to p[0], for precision
    normal = normal + V3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  const double nl = length(normal);
  if (n == 3 || !(nl > 0) || !std::isfinite(nl)) {
    for (size_t i = 1; i + 1 < n; ++i) emit(0, i, i + 1);
    return;
  }
  // An orthonormal basis (u, w) of the plane with u × w = the unit normal: the polygon winds
  // counter-clockwise (positive area) in (u, w) coordinates.
  const V3 nz = (1.0 / nl) * normal;
  const V3 axis = std::fabs(nz.x) <= std::fabs(nz.y) && std::fabs(nz.x) <= std::fabs(nz.z) ? V3{1, 0, 0}
                  : std::fabs(nz.y) <= std::fabs(nz.z)                                     ? V3{0, 1, 0}
                                                                                           : V3{0, 0, 1};
  const V3 u = normalize(cross(nz, axis)), w = cross(nz, u);
  struct P2 {
    double x, y;
  };
  std::vector<P2> q(n);
  for (size_t i = 0; i < n; ++i) q[i] = {dot(p[i] - p[0], u), dot(p[i] - p[0], w)};
  auto area2 = [&](size_t a, size_t b, size_t c) {
    return (q[b].x - q[a].x) * (q[c].y - q[a].y) - (q[b].y - q[a].y) * (q[c].x - q[a].x);
  };
  auto same = [&](size_t a, size_t b) { return q[a].x == q[b].x && q[a].y == q[b].y; };
  // Areas within eps of 0 count as 0 (collinear): the projection rounds, and a vertex on the
  // edge of a candidate ear (three vertices collinear in 3D) must block it like one inside.
  double extent = 0;
  for (const P2& v : q) extent = std::max(extent, std::max(std::fabs(v.x), std::fabs(v.y)));
  const double eps = 1e-12 * extent * extent;
  std::vector<size_t> prev(n), next(n);
  for (size_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  // An ear: a convex corner whose triangle holds no other remaining vertex (vertices at
  // the same point as one of its corners do not count).
  auto is_ear = [&](size_t i) {
    const size_t a = prev[i], c = next[i];
    if (!(area2(a, i, c) > eps)) return false;
    for (size_t j = next[c]; j != a; j = next[j]) {
      if (same(j, a) || same(j, i) || same(j, c)) continue;
      if (area2(a, i, j) >= -eps && area2(i, c, j) >= -eps && area2(c, a, j) >= -eps) return false;
    }
    return true;
  };
  std::vector<char> ear(n);
  for (size_t i = 0; i < n; ++i) ear[i] = is_ear(i) ? 1 : 0;
  size_t left = n, cur = 0;
  while (left > 3) {
    size_t pick = n;
    // Clipping updates the flags of the two neighbours only; a vertex the clipped tip was
    // blocking may have become an ear too, so before giving up, test them all again.
    for (int pass = 0; pass < 2 && pick == n; ++pass) {
      if (pass == 1)
        for (size_t k = 0, i = cur; k < left; ++k, i = next[i]) ear[i] = is_ear(i) ? 1 : 0;
      for (size_t k = 0, i = cur; k < left; ++k, i = next[i])
        if (ear[i]) {
          pick = i;
          break;
        }
    }
    if (pick == n) {  // not simple in the plane: clip the most convex corner
      double best = 0;
      for (size_t k = 0, i = cur; k < left; ++k, i = next[i]) {
        const double a2 = area2(prev[i], i, next[i]);
        if (pick == n || a2 > best) {
          pick = i;
          best = a2;
        }
      }
    }
    const size_t a = prev[pick], c = next[pick];
    emit(a, pick, c);
    next[a] = c;
    prev[c] = a;
    --left;
    ear[a] = is_ear(a) ? 1 : 0;
    ear[c] = is_ear(c) ? 1 : 0;
    cur = c;
  }
  emit(prev[cur], cur, next[cur]);
}

}  // namespace fixshade::host
