// fixshade/mesh.hpp — meshes readable from flash, and per-vertex normal estimation.
//
// A Mesh only points at const arrays (which a firmware build keeps in flash): positions
// in model space (Q16.16), optional per-vertex unit normals (Q2.14), and uint16 indices,
// three per triangle, counter-clockwise seen from the front. One material per mesh.
#pragma once

#include <cstdint>

#include "fixshade/config.hpp"
#include "fixshade/light.hpp"
#include "fixshade/status.hpp"
#include "fixshade/vec.hpp"

namespace fixshade {

struct Mesh {
  const Vec3q* positions = nullptr;
  const Vec3u* normals = nullptr;  // nullptr: the draw uses face normals (flat look)
  const uint16_t* indices = nullptr;
  uint16_t vertex_count = 0;
  uint16_t triangle_count = 0;
  Material material{};

  // kBadMesh for null arrays (normals may be null), zero counts, or an index ≥ vertex_count.
  // Reads every index once: call it when the mesh is created, not per frame.
  [[nodiscard]] Status validate() const;
};

enum class NormalWeighting : uint8_t {
  kArea,   // each face's normal weighted by its area (the un-normalised cross product)
  kAngle,  // weighted by the face's angle at the vertex (Thürmer–Wüthrich); needs acos,
           // done with an integer atan2 (error ≤ 0.002 rad)
};

// Per-vertex normals from the adjacent faces (lecture slide 54) into out[vertex_count].
// A vertex no face uses, or whose weighted sum cancels to zero, gets (0, 0, 1).
// Degenerate (zero-area) faces contribute nothing. kBadMesh as Mesh::validate, and
// kOutOfRange when a face's edge vectors exceed ±16384 units (the cross product would
// overflow). Output components are within 2^-13 of the exact normalised sum.
[[nodiscard]] Status estimate_normals(const Vec3q* positions, uint16_t vertex_count,
                                      const uint16_t* indices, uint16_t triangle_count,
                                      NormalWeighting weighting, Vec3u* out);

}  // namespace fixshade
