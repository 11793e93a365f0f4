// SPDX-License-Identifier: MIT
// fixshade/internal/shapes.hpp — the generators of shapes.hpp (constexpr, so in the header).
#pragma once

#include <cstdint>

#include "fixshade/fixed.hpp"
#include "fixshade/internal/imath.hpp"
#include "fixshade/vec.hpp"

namespace fixshade::internal::shapes {

template <uint32_t N, bool Present>
struct TexcoordStore {
  TexCoord texcoords[N];
  constexpr TexCoord* texcoord_data() { return texcoords; }
  constexpr const TexCoord* texcoord_data() const { return texcoords; }
};
template <uint32_t N>
struct TexcoordStore<N, false> {
  constexpr TexCoord* texcoord_data() { return nullptr; }
  constexpr const TexCoord* texcoord_data() const { return nullptr; }
};

inline constexpr int64_t kOne30 = int64_t{1} << 30;

// round(2^16·num/den) for 0 ≤ num ≤ den ≤ 65535, in 32-bit arithmetic (no 64-bit division on
// cores without one): (num·2^16 + ⌊den/2⌋)/den, ties up, at most 2^32 − 2^16 + 2^15.
constexpr uint32_t ratio16(uint32_t num, uint32_t den) {
  return ((num << 16) + den / 2) / den;
}

// The binary angle nearest to num/den of a whole turn (num = den: the whole turn, which wraps to
// 0, so a split seam's last column has the first one's positions exactly).
constexpr uint16_t binary_angle(uint32_t num, uint32_t den) {
  return static_cast<uint16_t>(ratio16(num, den) & 0xFFFFu);
}

// (s_num/s_den, t_num/t_den) rounded to Q16.16.
constexpr TexCoord texcoord(uint32_t s_num, uint32_t s_den, uint32_t t_num, uint32_t t_den) {
  return {Q16_16::from_raw(static_cast<int32_t>(ratio16(s_num, s_den))),
          Q16_16::from_raw(static_cast<int32_t>(ratio16(t_num, t_den)))};
}

// a·b of two Q2.30 values rounded half up to Q2.30.
constexpr int64_t mul30(int64_t a, int64_t b) {
  return detail::shift_round(a * b, 30);
}

// size (Q16.16 raw) × q (Q2.30) rounded half up to Q16.16 raw; |size| < 2^31, |q| ≤ 2^30.
constexpr int32_t scale30(int64_t size, int64_t q) {
  return static_cast<int32_t>(detail::shift_round(size * q, 30));
}

// A unit direction in Q2.30 to Q2.14, rounded half up.
constexpr Vec3u normal_of(int64_t x30, int64_t y30, int64_t z30) {
  return raw3u(static_cast<int16_t>(detail::shift_round(x30, 16)), static_cast<int16_t>(detail::shift_round(y30, 16)),
               static_cast<int16_t>(detail::shift_round(z30, 16)));
}

// The checks every generator makes before writing.
constexpr Status check_buffers(const ShapeCounts& n, const ShapeBuffers& out) {
  if (n.status != Status::kOk) return n.status;
  if (out.positions == nullptr || out.indices == nullptr) return Status::kBadArgument;
  if (out.vertex_capacity < n.vertices || out.index_capacity < n.indices) return Status::kBufferTooSmall;
  return Status::kOk;
}

constexpr ShapeCounts counts_of(uint64_t vertices, uint64_t triangles) {
  if (vertices > kMaxVertices || triangles > 65535u) return {0, 0, Status::kBadShape};
  return {static_cast<uint32_t>(vertices), static_cast<uint32_t>(3 * triangles), Status::kOk};
}

// Appends triangles to out.indices.
struct IndexWriter {
  uint16_t* out;
  uint32_t n = 0;
  constexpr void tri(uint32_t a, uint32_t b, uint32_t c) {
    out[n++] = static_cast<uint16_t>(a);
    out[n++] = static_cast<uint16_t>(b);
    out[n++] = static_cast<uint16_t>(c);
  }
};

// Writes vertex v of a generated mesh; texture coordinates are computed only when asked for.
struct VertexWriter {
  const ShapeBuffers& out;
  constexpr void put(uint32_t v, Vec3q p, Vec3u n) const {
    out.positions[v] = p;
    if (out.normals != nullptr) out.normals[v] = n;
  }
  template <typename F>
  constexpr void tex(uint32_t v, F&& coords) const {
    if (out.texcoords != nullptr) out.texcoords[v] = coords();
  }
};

// The cube's faces in order: the outward normal, then the directions of s and of t seen from
// outside (right × up = normal); and a face's corners (s, t), counter-clockwise.
struct CubeFace {
  int8_t n[3], right[3], up[3];
};
inline constexpr CubeFace kCubeFaces[6] = {
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
};
inline constexpr int8_t kCubeCorners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

}  // namespace fixshade::internal::shapes

namespace fixshade {

constexpr ShapeCounts shape_counts(const SphereShape& s) {
  if (s.slices < 3 || s.stacks < 2 || s.radius.raw() <= 0) return {0, 0, Status::kBadShape};
  const uint64_t sl = s.slices, st = s.stacks;
  if (s.seam != Seam::kShared && s.seam != Seam::kSplit) return {0, 0, Status::kBadShape};
  const uint64_t vertices = s.seam == Seam::kShared ? sl * (st - 1) + 2 : (sl + 1) * (st - 1) + 2 * sl;
  return internal::shapes::counts_of(vertices, 2 * sl * (st - 1));
}

constexpr ShapeCounts shape_counts(const TorusShape& s) {
  if (s.segments < 3 || s.sides < 3 || s.minor.raw() <= 0 || s.minor.raw() >= s.major.raw() ||
      (s.seam != Seam::kShared && s.seam != Seam::kSplit))
    return {0, 0, Status::kBadShape};
  if (int64_t{s.major.raw()} + s.minor.raw() > INT32_MAX) return {0, 0, Status::kOutOfRange};
  const uint64_t a = s.segments, b = s.sides;
  const uint64_t vertices = s.seam == Seam::kShared ? a * b : (a + 1) * (b + 1);
  return internal::shapes::counts_of(vertices, 2 * a * b);
}

constexpr ShapeCounts shape_counts(const CubeShape& s) {
  if (s.size.raw() <= 0) return {0, 0, Status::kBadShape};
  return internal::shapes::counts_of(24, 12);
}

constexpr ShapeCounts shape_counts(const PlaneShape& s) {
  if (s.size_x.raw() <= 0 || s.size_z.raw() <= 0 || s.cells_x < 1 || s.cells_z < 1) return {0, 0, Status::kBadShape};
  const uint64_t a = s.cells_x, b = s.cells_z;
  return internal::shapes::counts_of((a + 1) * (b + 1), 2 * a * b);
}

constexpr Status make_shape(const SphereShape& s, const ShapeBuffers& out) {
  namespace is = internal::shapes;
  const ShapeCounts n = shape_counts(s);
  if (const Status st = is::check_buffers(n, out); st != Status::kOk) return st;
  const bool split = s.seam == Seam::kSplit;
  if (!split && out.texcoords != nullptr) return Status::kBadShape;
  const uint32_t slices = s.slices, stacks = s.stacks;
  const int64_t r = s.radius.raw();
  const is::VertexWriter w{out};
  const uint32_t columns = split ? slices + 1 : slices;  // vertices per ring
  const uint32_t poles = split ? slices : 1;             // vertices per pole
  const uint32_t south = poles + (stacks - 1) * columns;
  // The poles: direction (0, ±1, 0), one vertex (kShared) or one per slice at its middle.
  for (uint32_t j = 0; j < poles; ++j) {
    w.put(j, raw3(0, static_cast<int32_t>(r), 0), raw3u(0, 16384, 0));
    w.put(south + j, raw3(0, static_cast<int32_t>(-r), 0), raw3u(0, -16384, 0));
    w.tex(j, [&] { return is::texcoord(2 * j + 1, 2 * slices, 1, 1); });
    w.tex(south + j, [&] { return is::texcoord(2 * j + 1, 2 * slices, 0, 1); });
  }
  for (uint32_t i = 1; i < stacks; ++i) {
    const internal::SinCos t = internal::sincos_binary(is::binary_angle(i, 2 * stacks));
    for (uint32_t j = 0; j < columns; ++j) {
      const internal::SinCos p = internal::sincos_binary(is::binary_angle(j, slices));
      const int64_t x = is::mul30(t.sin_q30, p.cos_q30), y = t.cos_q30, z = -is::mul30(t.sin_q30, p.sin_q30);
      const uint32_t v = poles + (i - 1) * columns + j;
      w.put(v, raw3(is::scale30(r, x), is::scale30(r, y), is::scale30(r, z)), is::normal_of(x, y, z));
      w.tex(v, [&] { return is::texcoord(j, slices, stacks - i, stacks); });
    }
  }
  // Triangles: the north cap, the bands between rings, the south cap.
  auto ring = [&](uint32_t i, uint32_t j) { return poles + (i - 1) * columns + (split ? j : j % slices); };
  is::IndexWriter ix{out.indices};
  for (uint32_t j = 0; j < slices; ++j) ix.tri(split ? j : 0, ring(1, j), ring(1, j + 1));
  for (uint32_t i = 1; i + 1 < stacks; ++i)
    for (uint32_t j = 0; j < slices; ++j) {
      ix.tri(ring(i, j), ring(i + 1, j), ring(i + 1, j + 1));
      ix.tri(ring(i, j), ring(i + 1, j + 1), ring(i, j + 1));
    }
  for (uint32_t j = 0; j < slices; ++j) ix.tri(south + (split ? j : 0), ring(stacks - 1, j + 1), ring(stacks - 1, j));
  return Status::kOk;
}

constexpr Status make_shape(const TorusShape& s, const ShapeBuffers& out) {
  namespace is = internal::shapes;
  const ShapeCounts n = shape_counts(s);
  if (const Status st = is::check_buffers(n, out); st != Status::kOk) return st;
  const bool split = s.seam == Seam::kSplit;
  if (!split && out.texcoords != nullptr) return Status::kBadShape;
  const uint32_t segments = s.segments, sides = s.sides;
  const uint32_t rows = split ? segments + 1 : segments, columns = split ? sides + 1 : sides;
  const int64_t big = s.major.raw(), small = s.minor.raw();
  const is::VertexWriter w{out};
  for (uint32_t i = 0; i < rows; ++i) {
    const internal::SinCos p = internal::sincos_binary(is::binary_angle(i, segments));
    for (uint32_t j = 0; j < columns; ++j) {
      const internal::SinCos t = internal::sincos_binary(is::binary_angle(j, sides));
      const int64_t x = is::mul30(t.cos_q30, p.cos_q30), y = t.sin_q30, z = -is::mul30(t.cos_q30, p.sin_q30);
      // major·c + minor·d summed exactly (each product < 2^61), rounded once.
      const int32_t px = static_cast<int32_t>(detail::shift_round(big * p.cos_q30 + small * x, 30));
      const int32_t pz = static_cast<int32_t>(detail::shift_round(-big * p.sin_q30 + small * z, 30));
      w.put(i * columns + j, raw3(px, is::scale30(small, y), pz), is::normal_of(x, y, z));
      w.tex(i * columns + j, [&] { return is::texcoord(i, segments, j, sides); });
    }
  }
  auto at = [&](uint32_t i, uint32_t j) { return split ? i * columns + j : (i % segments) * columns + (j % sides); };
  is::IndexWriter ix{out.indices};
  for (uint32_t i = 0; i < segments; ++i)
    for (uint32_t j = 0; j < sides; ++j) {
      ix.tri(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      ix.tri(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return Status::kOk;
}

constexpr Status make_shape(const CubeShape& s, const ShapeBuffers& out) {
  namespace is = internal::shapes;
  if (const Status st = is::check_buffers(shape_counts(s), out); st != Status::kOk) return st;
  const int32_t h = static_cast<int32_t>(detail::shift_round(s.size.raw(), 1));
  const is::VertexWriter w{out};
  is::IndexWriter ix{out.indices};
  for (uint32_t f = 0; f < 6; ++f) {
    const is::CubeFace& face = is::kCubeFaces[f];
    for (uint32_t c = 0; c < 4; ++c) {
      const int su = 2 * is::kCubeCorners[c][0] - 1, tu = 2 * is::kCubeCorners[c][1] - 1;
      int32_t p[3] = {};
      for (int k = 0; k < 3; ++k) p[k] = h * (face.n[k] + su * face.right[k] + tu * face.up[k]);
      w.put(4 * f + c, raw3(p[0], p[1], p[2]),
            raw3u(static_cast<int16_t>(16384 * face.n[0]), static_cast<int16_t>(16384 * face.n[1]),
                  static_cast<int16_t>(16384 * face.n[2])));
      w.tex(4 * f + c, [&] {
        return TexCoord{Q16_16::from_int(is::kCubeCorners[c][0]), Q16_16::from_int(is::kCubeCorners[c][1])};
      });
    }
    ix.tri(4 * f, 4 * f + 1, 4 * f + 2);
    ix.tri(4 * f, 4 * f + 2, 4 * f + 3);
  }
  return Status::kOk;
}

constexpr Status make_shape(const PlaneShape& s, const ShapeBuffers& out) {
  namespace is = internal::shapes;
  if (const Status st = is::check_buffers(shape_counts(s), out); st != Status::kOk) return st;
  const int64_t cx = s.cells_x, cz = s.cells_z;
  const is::VertexWriter w{out};
  for (int64_t k = 0; k <= cz; ++k)
    for (int64_t i = 0; i <= cx; ++i) {
      // ±size/2 and the grid between, nearest to the exact value (ties away from 0: symmetric).
      const int32_t x = static_cast<int32_t>(internal::div_round(s.size_x.raw() * (2 * i - cx), 2 * cx));
      const int32_t z = static_cast<int32_t>(internal::div_round(s.size_z.raw() * (cz - 2 * k), 2 * cz));
      const uint32_t v = static_cast<uint32_t>(k * (cx + 1) + i);
      w.put(v, raw3(x, 0, z), raw3u(0, 16384, 0));
      w.tex(v, [&] {
        return is::texcoord(static_cast<uint32_t>(i), static_cast<uint32_t>(cx), static_cast<uint32_t>(k),
                            static_cast<uint32_t>(cz));
      });
    }
  auto at = [&](int64_t i, int64_t k) { return static_cast<uint32_t>(k * (cx + 1) + i); };
  is::IndexWriter ix{out.indices};
  for (int64_t k = 0; k < cz; ++k)
    for (int64_t i = 0; i < cx; ++i) {
      ix.tri(at(i, k), at(i + 1, k), at(i + 1, k + 1));
      ix.tri(at(i, k), at(i + 1, k + 1), at(i, k + 1));
    }
  return Status::kOk;
}

}  // namespace fixshade
