// SPDX-License-Identifier: MIT
// The draw call: prepare() (validation, lighting set-up, the vertex stage), raster() (the
// per-triangle pipeline of the draw's shading mode, raster.cpp) and draw().
#include "fixshade/render.hpp"

#include <new>  // placement new: constructs in the caller's memory, allocates nothing

#include "fixshade/internal/raster.hpp"

namespace fixshade {

namespace internal {
Status raster_triangles(const Prepared& p, const Target& target, DrawStats* stats);  // raster.cpp
}  // namespace internal

namespace {

FeatureMask option_features(const DrawOptions& o) {
  FeatureMask f = 0;
  switch (o.shading) {
    case ShadingMode::kFlat:
      f |= feature::kFlatShading;
      break;
    case ShadingMode::kGouraud:
      f |= feature::kGouraudShading;
      break;
    case ShadingMode::kPhong:
      f |= feature::kPhongShading;
      break;
  }
  if (!o.depth_test) f |= feature::kNoDepthTest;
  if (o.dither) f |= feature::kDither;
  if (o.trace != nullptr || o.coverage_counts != nullptr) f |= feature::kDiagnostics;
  return f;
}

// The texture features of a validated stage.
FeatureMask texture_features(const TextureStage& t) {
  if (t.texture == nullptr) return 0;
  FeatureMask f = feature::kTexture;
  if (t.texture->filter == TextureFilter::kBilinear) f |= feature::kTextureBilinear;
  if (t.texture->format != TexelFormat::kRgb565) f |= feature::kTextureFormats;
  if (t.texture->level_count > 1) f |= feature::kMipmap;
  return f;
}

Status validate_stage(const TextureStage& t, const Mesh& mesh) {
  if (t.texture == nullptr) return Status::kOk;
  // Without the texture feature the draw is refused by the feature check (kFeatureNotCompiled,
  // naming kTexture), so the texture's validation is not linked.
  if constexpr (!compiled(feature::kTexture)) return Status::kOk;
  if (t.function != TextureFunction::kModulate && t.function != TextureFunction::kReplace) return Status::kBadTexture;
  if (const Status s = t.texture->validate(); s != Status::kOk) return s;
  if (mesh.texcoords == nullptr) return Status::kBadMesh;
  return Status::kOk;
}

// A texture that replaces the lit colour needs no lighting.
bool lit(const TextureStage& t) {
  return t.texture == nullptr || t.function == TextureFunction::kModulate;
}

bool valid_shading(ShadingMode m) {
  return m == ShadingMode::kFlat || m == ShadingMode::kGouraud || m == ShadingMode::kPhong;
}

// The features of a draw whose lighting is set up (setup) and texture stage validated.
FeatureMask draw_features(const DrawCall& call, const LightingSetup& setup) {
  return option_features(call.options) | (lit(call.texture) ? lighting_features(setup) : 0) |
         texture_features(call.texture);
}

}  // namespace

FIXSHADE_V6M_COLD FeatureMask required_features(const DrawCall& call) {
  if (call.mesh == nullptr || call.camera == nullptr || !valid_shading(call.options.shading)) return 0;
  LightingSetup setup;
  if (prepare_lighting(call.lighting, call.mesh->material, &setup) != Status::kOk) return 0;
  if (validate_stage(call.texture, *call.mesh) != Status::kOk) return 0;
  return draw_features(call, setup);
}

namespace {

// prepare's checks and per-draw set-up: everything but the loop over the vertices. Cold on Armv6-M
// (compiled for size); prepare calls it first, so that its own vertex loop keeps the speed form.
FIXSHADE_V6M_COLD Status prepare_draw(const DrawCall& call, int32_t frame_width, int32_t frame_height,
                                      PreparedVertex* scratch, uint32_t scratch_count, Prepared* out) {
  if (out == nullptr) return Status::kBadArgument;
  if (call.mesh == nullptr) return Status::kBadMesh;
  if (call.camera == nullptr) return Status::kBadCamera;
  const Mesh& mesh = *call.mesh;
  if (const Status s = mesh.validate(); s != Status::kOk) return s;
  if (frame_width < 1 || frame_height < 1 || frame_width > kMaxBufferDim || frame_height > kMaxBufferDim)
    return Status::kBadBuffer;
  if (scratch == nullptr || scratch_count < mesh.vertex_count) return Status::kScratchTooSmall;
  if (!valid_shading(call.options.shading)) return Status::kBadArgument;

  Prepared& p = *::new (static_cast<void*>(out)) Prepared{};  // reset in place (no Prepared on the stack)
  if (const Status s = prepare_lighting(call.lighting, mesh.material, &p.lighting); s != Status::kOk) return s;
  if (const Status s = validate_stage(call.texture, mesh); s != Status::kOk) return s;
  p.features = draw_features(call, p.lighting);
  if ((p.features & ~kCompiledFeatures) != 0) return Status::kFeatureNotCompiled;
  p.mesh = call.mesh;
  p.vertices = scratch;
  p.textured = call.texture.texture != nullptr;
  // (Without the texture feature a textured draw was refused above: no texture set-up is linked.)
  if (compiled(feature::kTexture) && p.textured) internal::prepare_texture(call.texture, &p.texture);
  p.frame_width = frame_width;
  p.frame_height = frame_height;
  p.shading = call.options.shading;
  p.depth_test = call.options.depth_test;
  p.dither = call.options.dither;
  p.cull_back = call.options.cull_back;
  p.trace = call.options.trace;
  p.coverage_counts = call.options.coverage_counts;
  internal::make_vertex_transform(call.camera->view * call.model, call.camera->projection, frame_width, frame_height,
                                  &p.transform);
  return Status::kOk;
}

}  // namespace

Status prepare(const DrawCall& call, int32_t frame_width, int32_t frame_height, PreparedVertex* scratch,
               uint32_t scratch_count, Prepared* out) {
  if (const Status s = prepare_draw(call, frame_width, frame_height, scratch, scratch_count, out); s != Status::kOk)
    return s;
  Prepared& p = *out;
  const Mesh& mesh = *call.mesh;

  // Clip coordinates, outcodes and, for vertices inside, the screen position and depth. Lighting
  // is done later, for vertices of triangles that survive culling (raster.cpp).
  const internal::VertexTransform& xf = p.transform;
  for (uint32_t i = 0; i < mesh.vertex_count; ++i) {
    PreparedVertex& v = scratch[i];
    int32_t c[4];
    internal::clip_coords(xf, mesh.positions[i], c);
    const uint8_t oc = internal::outcode(xf, c);
    v.color = internal::kUnlit;
    if (oc != 0) {
      v.sx = 0;
      v.sy = internal::kOutside | oc;
      v.z = 0;
      continue;
    }
    const internal::ScreenVertex sv = internal::project(xf, c);
    v.sx = sv.x;
    v.sy = sv.y;
    v.z = sv.z;
  }
  p.ready = true;
  return Status::kOk;
}

Status raster(const Prepared& prepared, const Target& target, DrawStats* stats) {
  if (const Status s = target.validate(); s != Status::kOk) return s;
  if (target.frame_width != prepared.frame_width || target.frame_height != prepared.frame_height)
    return Status::kBufferMismatch;
  if (!prepared.ready || prepared.mesh == nullptr) return Status::kBadMesh;
  return internal::raster_triangles(prepared, target, stats);
}

FIXSHADE_V6M_COLD Status draw(const DrawCall& call, const Target& target, PreparedVertex* scratch,
                              uint32_t scratch_count, DrawStats* stats) {
  if (const Status s = target.validate(); s != Status::kOk) return s;
  Prepared p;
  if (const Status s = prepare(call, target.frame_width, target.frame_height, scratch, scratch_count, &p);
      s != Status::kOk)
    return s;
  return raster(p, target, stats);
}

}  // namespace fixshade
