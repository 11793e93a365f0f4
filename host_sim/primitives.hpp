// SPDX-License-Identifier: MIT
// host_sim/primitives.hpp — built-in meshes, generated in double precision.
//
// Every primitive is centred on the origin, has counter-clockwise front faces seen from
// outside, and outward unit per-vertex normals (the cube: one normal per face, its vertices
// not shared between faces). Parameters must lie in the ranges the *_counts functions
// accept; the scene loader checks them first (docs/scene-format.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scene.hpp"

namespace fixshade::host {

struct PrimitiveCounts {
  uint64_t vertices = 0, triangles = 0;
};

// Texture coordinates: the plane and each face of the cube span (s, t) ∈ [0, 1]² along their two
// axes; the textured sphere and torus repeat the vertices of their seams (and the sphere its
// poles, one per slice) so that s runs 0 → 1 around and t 0 → 1 from one end to the other (the
// sphere's south pole is t = 0). Untextured, they keep the seam-free topology below.

// UV sphere of the given radius, poles on ±y, one vertex per pole:
// slices·(stacks − 1) + 2 vertices, 2·slices·(stacks − 1) triangles
// (32 × 16 → 482 vertices, 960 triangles). slices ≥ 3, stacks ≥ 2. Textured:
// (slices + 1)·(stacks + 1) vertices, the same triangles.
PrimitiveCounts sphere_counts(int slices, int stacks, bool textured = false);
MeshD make_sphere(double radius, int slices, int stacks, bool textured = false);

// Torus around the y axis: tube centre circle of radius major in the xz plane, tube radius
// minor (0 < minor < major). segments around y, sides around the tube, each ≥ 3:
// segments·sides vertices, 2·segments·sides triangles; textured (segments + 1)·(sides + 1) vertices.
PrimitiveCounts torus_counts(int segments, int sides, bool textured = false);
MeshD make_torus(double major, double minor, int segments, int sides, bool textured = false);

// Square in the xz plane (y = 0), edge length size, facing +y, subdivisions ≥ 1 cells per
// edge: (n + 1)² vertices, 2n² triangles.
PrimitiveCounts plane_counts(int subdivisions);
MeshD make_plane(double size, int subdivisions);

// Axis-aligned cube of edge length size, each face an n × n grid with its own flat normal:
// 6(n + 1)² vertices, 12n² triangles.
PrimitiveCounts cube_counts(int subdivisions);
MeshD make_cube(double size, int subdivisions);

// Per-vertex normals from the adjacent faces, each face weighted by its area (the
// un-normalised cross product), then normalised. A vertex no face uses,
// or whose sum cancels, gets (0, 0, 1), as fixshade::estimate_normals. Sets
// normals_estimated.
void estimate_normals_area(MeshD* mesh);

// Triangles covering the polygon p[0], …, p[n − 1] (n ≥ 3, in its winding order), appended
// to *out as index triples into p, each triangle in the polygon's own winding: ear clipping
// in the polygon's best-fit plane (the plane through p[0] perpendicular to Newell's normal
// Σ (p_i − p_{i+1}) × (p_i + p_{i+1}) / 2), so concave and non-planar faces are split without
// overlap. Always n − 2 triangles: a polygon that is not simple in that plane (it crosses
// itself) still gets them, clipping the most convex corner left when no ear is; one of zero
// area (Newell's normal 0) becomes the fan (0, i, i + 1). O(n²) time.
void triangulate_polygon(const V3* p, size_t n, std::vector<uint32_t>* out);

}  // namespace fixshade::host
