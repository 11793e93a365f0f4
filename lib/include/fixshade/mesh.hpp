// SPDX-License-Identifier: MIT
// fixshade/mesh.hpp — meshes readable from flash, and per-vertex normal estimation.
//
// A Mesh only points at const arrays (which a firmware build keeps in flash): positions
// in model space (Q16.16), optional per-vertex unit normals (Q2.14) and texture coordinates
// (texture.hpp), and uint16 indices, three per triangle, counter-clockwise seen from the front.
// One material per mesh.
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/config.hpp"
#include "fixshade/light.hpp"
#include "fixshade/status.hpp"
#include "fixshade/texture.hpp"
#include "fixshade/vec.hpp"

namespace fixshade {

struct Mesh {
  const Vec3q* positions = nullptr;
  const Vec3u* normals = nullptr;  // nullptr: the draw uses face normals (flat look)
  const uint16_t* indices = nullptr;
  uint16_t vertex_count = 0;
  uint16_t triangle_count = 0;
  Material material{};
  const TexCoord* texcoords = nullptr;  // per vertex; needed by textured draws only

  // kBadMesh for null arrays (normals may be null), zero counts, or an index ≥ vertex_count.
  // Reads every index once: call it when the mesh is created, not per frame.
  [[nodiscard]] Status validate() const;
};

// Per-vertex normals from the adjacent faces (the usual smooth-shading estimate): each vertex gets the
// normalised sum of the un-normalised cross products of its faces, i.e. the face normals
// weighted by face area. Written to out[vertex_count]; scratch[vertex_count] is caller
// memory for the int32 sums. A vertex no face uses, or whose sum cancels, gets (0, 0, 1).
// Degenerate faces contribute nothing. Precision: cross products are exact in 64 bits, then
// all scaled by one power of two so the largest fits both 2^20 and 2^31/v, v = the face count
// of the busiest vertex (no int32 sum can overflow) — faces below that scale of the largest
// face's area lose their weight (documented limit). kBadMesh as Mesh::validate; kOutOfRange
// when an edge exceeds ±2^24 raw (256 units) so the cross product could overflow.
[[nodiscard]] Status estimate_normals(const Vec3q* positions, uint16_t vertex_count, const uint16_t* indices,
                                      uint16_t triangle_count, Vec3<int32_t>* scratch, Vec3u* out);

}  // namespace fixshade
