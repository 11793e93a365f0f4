// SPDX-License-Identifier: MIT
// fixshade/render.hpp — the draw call: transform, light, clip, rasterise, shade.
//
// Two phases, so a frame can be rendered in bands that fit small RAM:
//   prepare() transforms and lights the mesh's vertices once into caller scratch;
//   raster()  draws the prepared mesh into a Target, which may hold the whole frame or a
//             band of rows of it (band_y); drawing every band gives bit-identical pixels
//             to a full-frame render, because a triangle's setup never depends on the band.
// draw() is prepare() followed by raster() for a full-frame target.
//
// Memory: nothing is allocated. Scratch is one PreparedVertex (16 bytes) per mesh vertex;
// Prepared itself holds the lighting setup for up to kMaxLights lights, plus the sampling set-up
// of each texture level a build can sample (features.hpp): 60 bytes with the texture feature,
// 13 × 60 with mipmaps, nothing without textures. An area light's geometry and sample points are
// not in it but in the caller's AreaLightState (light.hpp), one per area light.
//
// Cost: only the shading mode, the depth test and the colour path (packed, per-pixel or
// dithered) change the inner loops, and each has its own compiled loop; everything else a draw
// calls for (which lights, attenuation, spot cones, specular model, viewer) is decided once by
// prepare() and skipped at run time where it contributes nothing. Whole features a firmware
// never uses are compiled out with the feature set (features.hpp).
#pragma once

// First: the toolchain check (requirements.hpp) before any other header is parsed.
#include <cstdint>

#include "fixshade/buffer.hpp"
#include "fixshade/camera.hpp"
#include "fixshade/config.hpp"
#include "fixshade/features.hpp"
#include "fixshade/light.hpp"
#include "fixshade/mesh.hpp"
#include "fixshade/status.hpp"
#include "fixshade/texture.hpp"

namespace fixshade {

enum class ShadingMode : uint8_t {
  kFlat,     // one lighting evaluation per triangle, at its centroid with the face normal
  kGouraud,  // lit per vertex, colours interpolated across the triangle
  kPhong,    // normals (and eye positions) interpolated, renormalised and lit per pixel
};

// One rasterised triangle as the pipeline saw it, for host tools (the double reference,
// coverage diagnostics). Screen coordinates in subpixels (kSubpixelBits, raster.hpp);
// each vertex is a combination of the source triangle's three vertices with weights
// bary[k] in Q2.30 summing to 2^30 (clipping creates vertices inside the source triangle).
struct TracedTriangle {
  uint32_t source_triangle;  // index into the mesh's triangle list
  uint16_t source_vertex[3];
  int32_t x[3], y[3];      // subpixels, frame coordinates
  int32_t bary_q30[3][3];  // [traced vertex][source vertex]
};

class TriangleSink {
 public:
  virtual void triangle(const TracedTriangle& t) = 0;

 protected:
  ~TriangleSink() = default;
};

struct DrawOptions {
  ShadingMode shading = ShadingMode::kGouraud;
  bool cull_back = true;
  bool depth_test = true;
  bool dither = false;
  TriangleSink* trace = nullptr;  // host tools; null in firmware
  // Host diagnostics: if set, frame_width × frame_height counters (row-major, stride =
  // frame width, frame coordinates even when drawing a band), incremented (saturating at
  // 255) for every pixel centre a triangle covers, before the depth test. A closed convex
  // mesh with back faces culled covers each pixel at most once; more is a fill-rule fault.
  uint8_t* coverage_counts = nullptr;
};

struct DrawCall {
  const Mesh* mesh = nullptr;
  Mat4 model = Mat4::identity();
  const Camera* camera = nullptr;
  LightingParams lighting{};  // lights in eye space (to_eye_space)
  TextureStage texture{};     // none by default; a texture needs mesh->texcoords
  DrawOptions options{};
};

struct DrawStats {
  uint32_t triangles_in = 0;       // triangles in the mesh
  uint32_t triangles_culled = 0;   // back-facing or outside the view volume
  uint32_t triangles_clipped = 0;  // crossing a clip plane (near, far or guard band)
  uint32_t triangles_drawn = 0;    // rasterised (after clipping, may exceed triangles_in)
  uint32_t pixels_covered = 0;     // pixel centres covered (before the depth test)
};

}  // namespace fixshade

#include "fixshade/internal/prepared.hpp"

namespace fixshade {

// The features (features.hpp) a draw uses: its shading mode, no_depth_test and dither from
// its options, the lighting features its lights and material call for (a light whose
// products with the material are all zero calls for nothing; none for a texture that replaces
// the lit colour), and texture, texture_bilinear, texture_formats and mipmap from its texture.
// 0 when the call cannot be prepared (null mesh or camera, invalid lighting or texture).
FeatureMask required_features(const DrawCall& call);
// required_features(call) that this build left out (0: the draw can be prepared).
inline FeatureMask missing_features(const DrawCall& call) {
  return required_features(call) & ~kCompiledFeatures;
}

// Transform mesh vertices into scratch[0 .. mesh->vertex_count) (lighting happens later, for
// vertices of triangles that survive culling). Statuses: kBadMesh (also: a texture and no
// texcoords), kBadCamera, kBadBuffer (frame size), kTooManyLights, kBadLight, kBadMaterial,
// kBadArgument (an area light without its Light::area_state), kBadTexture (Texture::validate),
// kScratchTooSmall, kFeatureNotCompiled (missing_features names which). On error *out is
// unusable and nothing was drawn.
[[nodiscard]] Status prepare(const DrawCall& call, int32_t frame_width, int32_t frame_height, PreparedVertex* scratch,
                             uint32_t scratch_count, Prepared* out);

// Rasterise a prepared draw into target (the whole frame or a band of it).
// kBadBuffer / kBufferMismatch for a target that does not match the prepared frame size.
[[nodiscard]] Status raster(const Prepared& prepared, const Target& target, DrawStats* stats = nullptr);

// prepare() then raster() into a full-frame target.
[[nodiscard]] Status draw(const DrawCall& call, const Target& target, PreparedVertex* scratch, uint32_t scratch_count,
                          DrawStats* stats = nullptr);

}  // namespace fixshade
