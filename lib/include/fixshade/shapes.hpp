// SPDX-License-Identifier: MIT
// fixshade/shapes.hpp — meshes generated into caller memory: UV sphere, torus, cube, plane.
//
// Each generator writes what a Mesh (mesh.hpp) points at: positions (Q16.16), outward unit
// normals (Q2.14), texture coordinates (TexCoord, texture.hpp: (s, t) in Q16.16, 1.0 = the whole
// texture, t upwards as in OBJ, so an image seen from outside is not mirrored) and uint16
// indices, three per triangle, counter-clockwise seen from outside. Every shape is centred on
// the origin. Nothing is allocated and nothing here uses floating point.
//
// Sizing: shape_counts(shape) gives the vertex and index counts (and kBadShape or kOutOfRange
// for parameters out of range) without writing anything, so a caller sizes static arrays from
// it. make_shape(shape, buffers) writes them: kBadArgument for null positions or indices,
// kBufferTooSmall when a capacity is below the counts, the counts' status for bad parameters;
// on any error nothing is written. Normals and texture coordinates are written only where their
// pointers are non-null.
//
// Everything is constexpr: a firmware can generate a mesh at compile time and keep it in flash
// (make_shape_data below), and nothing of it is linked unless a generator is called at run time.
//
// Accuracy, per component (tests/test_shapes.cpp checks every vertex of a sweep of shapes):
// vertex angles are binary angles (Angle, 65536 per turn), the one nearest each ideal angle
// (within π/65536 rad; exact when the tessellation divides 65536, as 32 × 16 does). At those
// angles, with s the Q2.30 sine and cosine of trig.hpp (error ≤ 2.04·2^-30), a direction's
// components are products of two of them rounded to Q2.30 (error ≤ 4.6·2^-30), positions are
// size × direction rounded once to Q16.16, normals the direction rounded once to Q2.14:
//   sphere: |position − r·d| ≤ 2^-17 + r·4.6·2^-30, |normal − d| ≤ 2^-15 + 4.6·2^-30
//   torus:  |position − (R·c + r·d)| ≤ 2^-17 + (R·2.1 + r·4.6)·2^-30, normal as the sphere's
//   cube, plane: positions exact to ½ LSB (2^-17) of ±size/2 and its even subdivisions
// with d the exact unit direction and c the exact tube centre at the vertex's binary angles.
// Texture coordinates are exact fractions rounded to Q16.16 (within 2^-17; exact for
// power-of-two tessellations). Normals are unit length within √3·2^-15 + 8·2^-30.
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/config.hpp"
#include "fixshade/fixed.hpp"
#include "fixshade/light.hpp"
#include "fixshade/mesh.hpp"
#include "fixshade/status.hpp"
#include "fixshade/texture.hpp"
#include "fixshade/vec.hpp"

namespace fixshade {

// How a sphere or a torus closes its seams (where the angle wraps from 360° back to 0).
enum class Seam : uint8_t {
  // Every point of the surface is one vertex (the sphere: one vertex per pole): the fewest
  // vertices. Texture coordinates cannot be continuous across the seam, so none are written
  // (non-null texcoords: kBadShape).
  kShared,
  // The seam's vertices twice, at s = 0 and at s = 1 (the torus: also its tube seam, at t = 0
  // and t = 1), and on the sphere one pole vertex per slice, at s = (j + ½)/slices: texture
  // coordinates without a jump. Same positions, so still watertight.
  kSplit,
};

// UV sphere of radius r, poles on ±y. Ring i (1 ≤ i < stacks) at polar angle 180°·i/stacks from
// +y, vertex j of a ring at azimuth φ = 360°·j/slices from +x towards −z: direction
// d = (sin θ cos φ, cos θ, −sin θ sin φ). Texture: s = j/slices (increasing with φ), t = 1 at the
// north pole to 0 at the south. Seam::kShared is the benchmark's sphere (scenes/benchmark.json's
// 32 × 16: 482 vertices, 960 triangles), in host_sim's vertex and triangle order.
struct SphereShape {
  Q16_16 radius = Q16_16::one();  // > 0
  uint16_t slices = 32;           // ≥ 3
  uint16_t stacks = 16;           // ≥ 2
  Seam seam = Seam::kShared;
};

// Torus around the y axis: the tube's centre circle of radius `major` in the xz plane, the tube
// of radius `minor`, 0 < minor < major, major + minor < 32768. Vertex (i, j) at φ = 360°·i/segments
// around y (from +x towards −z) and θ = 360°·j/sides around the tube (0 outermost, 90° on top):
// normal d = (cos θ cos φ, sin θ, −cos θ sin φ), position major·(cos φ, 0, −sin φ) + minor·d.
// Texture: s = i/segments, t = j/sides.
struct TorusShape {
  Q16_16 major = Q16_16::one();
  Q16_16 minor = Q16_16::from_ratio(1, 4);
  uint16_t segments = 32;  // around y, ≥ 3
  uint16_t sides = 16;     // around the tube, ≥ 3
  Seam seam = Seam::kShared;
};

// Axis-aligned cube of edge `size` (> 0), corners at ±size/2 (rounded half up to Q16.16): flat
// faces, each its own four vertices and normal (24 vertices, 12 triangles), in the order +x, −x,
// +y, −y, +z, −z; each face carries the whole texture, upright seen from outside (the sides with
// t towards +y, the top with t towards −z, the bottom with t towards +z).
struct CubeShape {
  Q16_16 size = Q16_16::one();
};

// Rectangle in the xz plane (y = 0) facing +y, size_x × size_z (each > 0), a grid of
// cells_x × cells_z quads (each ≥ 1). Vertex (i, k) at x = size_x·(i/cells_x − ½),
// z = size_z·(½ − k/cells_z), rows k = 0 .. cells_z one after another. Texture: s = i/cells_x,
// t = k/cells_z (seen from above with −z up, upright).
struct PlaneShape {
  Q16_16 size_x = Q16_16::one();
  Q16_16 size_z = Q16_16::one();
  uint16_t cells_x = 1;
  uint16_t cells_z = 1;
};

struct ShapeCounts {
  uint32_t vertices = 0;  // entries of each vertex array (≤ kMaxVertices)
  uint32_t indices = 0;   // uint16 indices, 3 per triangle (triangles ≤ 65535)
  Status status = Status::kOk;
  constexpr uint32_t triangles() const { return indices / 3; }
};

// Caller memory for a generated mesh.
struct ShapeBuffers {
  Vec3q* positions = nullptr;     // vertex_capacity entries; required
  Vec3u* normals = nullptr;       // vertex_capacity entries, or null: no normals written
  TexCoord* texcoords = nullptr;  // vertex_capacity entries, or null: no texture coordinates written
  uint16_t* indices = nullptr;    // index_capacity entries; required
  uint32_t vertex_capacity = 0;
  uint32_t index_capacity = 0;
};

// Vertex and index counts; on bad parameters status is set and both counts are 0.
//   sphere  kShared: slices·(stacks − 1) + 2 vertices; kSplit: (slices + 1)·(stacks − 1) + 2·slices;
//           2·slices·(stacks − 1) triangles. kBadShape: slices < 3, stacks < 2, radius ≤ 0.
//   torus   kShared: segments·sides vertices; kSplit: (segments + 1)·(sides + 1); 2·segments·sides
//           triangles. kBadShape: segments or sides < 3, minor ≤ 0, minor ≥ major;
//           kOutOfRange: major + minor ≥ 32768.
//   cube    24 vertices, 12 triangles. kBadShape: size ≤ 0.
//   plane   (cells_x + 1)·(cells_z + 1) vertices, 2·cells_x·cells_z triangles. kBadShape: a size
//           ≤ 0 or a cell count of 0.
// All: kBadShape when the vertices exceed kMaxVertices (65535) or the triangles 65535.
constexpr ShapeCounts shape_counts(const SphereShape& shape);
constexpr ShapeCounts shape_counts(const TorusShape& shape);
constexpr ShapeCounts shape_counts(const CubeShape& shape);
constexpr ShapeCounts shape_counts(const PlaneShape& shape);

// Writes the shape into out (see the top of this file for the statuses).
[[nodiscard]] constexpr Status make_shape(const SphereShape& shape, const ShapeBuffers& out);
[[nodiscard]] constexpr Status make_shape(const TorusShape& shape, const ShapeBuffers& out);
[[nodiscard]] constexpr Status make_shape(const CubeShape& shape, const ShapeBuffers& out);
[[nodiscard]] constexpr Status make_shape(const PlaneShape& shape, const ShapeBuffers& out);

}  // namespace fixshade

#include "fixshade/internal/shapes.hpp"

namespace fixshade {

// A generated mesh with its own fixed storage, for a constexpr variable a firmware keeps in flash:
//   constexpr SphereShape kShape{Q16_16::one(), 32, 16};
//   constexpr ShapeCounts kCounts = shape_counts(kShape);
//   constexpr auto kSphere = make_shape_data<kCounts.vertices, kCounts.indices>(kShape);
//   static_assert(kSphere.status == Status::kOk);
//   Mesh mesh = kSphere.mesh(material);
// Texcoords = true adds the texture coordinates (the sphere and the torus need Seam::kSplit).
// status is make_shape's; counts are the shape's (0 on error).
template <uint32_t Vertices, uint32_t Indices, bool Texcoords = false>
struct ShapeData : internal::shapes::TexcoordStore<Vertices, Texcoords> {
  static_assert(Vertices >= 1 && Vertices <= kMaxVertices && Indices >= 3 && Indices <= 3 * 65535u);
  Vec3q positions[Vertices];
  Vec3u normals[Vertices];
  uint16_t indices[Indices];
  ShapeCounts counts{};
  Status status = Status::kOk;

  constexpr ShapeBuffers buffers() { return {positions, normals, this->texcoord_data(), indices, Vertices, Indices}; }
  // A Mesh over this data, with the given material (nullptr texcoords without Texcoords).
  constexpr Mesh mesh(const Material& material) const {
    Mesh m{};
    m.positions = positions;
    m.normals = normals;
    m.indices = indices;
    m.vertex_count = static_cast<uint16_t>(counts.vertices);
    m.triangle_count = static_cast<uint16_t>(counts.triangles());
    m.material = material;
    m.texcoords = this->texcoord_data();
    return m;
  }
};

template <uint32_t Vertices, uint32_t Indices, bool Texcoords = false, typename Shape>
constexpr ShapeData<Vertices, Indices, Texcoords> make_shape_data(const Shape& shape) {
  ShapeData<Vertices, Indices, Texcoords> d{};
  d.status = make_shape(shape, d.buffers());
  if (d.status == Status::kOk) d.counts = shape_counts(shape);
  return d;
}

}  // namespace fixshade
