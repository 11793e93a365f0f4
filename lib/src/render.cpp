// SPDX-License-Identifier: MIT
// The draw pipeline: vertex stage (prepare), then per triangle: trivial reject, clipping in
// homogeneous space, culling, setup of exact edges and attribute gradients, and span
// shading specialised per effect set.
#include "fixshade/render.hpp"

#include "fixshade/internal/imath.hpp"
#include "fixshade/internal/pipeline.hpp"
#include "fixshade/math.hpp"
#include "fixshade/raster.hpp"

namespace fixshade {

using internal::TriangleSetup;

namespace internal {

// ---- vertex stage ----------------------------------------------------------------------

// Normal-matrix product of a Q2.14 normal (entries of nm are in [−1, 1]): the sums are
// Q30-scaled and fit int32 after one shift, then renormalised.
Vec3u transform_normal(const NormalMatrix& nm, Vec3u n, bool* ok) {
  int32_t c[3];
  for (int i = 0; i < 3; ++i) {
    const int64_t s = int64_t{nm.m[i][0].raw()} * n.x.raw() + int64_t{nm.m[i][1].raw()} * n.y.raw() +
                      int64_t{nm.m[i][2].raw()} * n.z.raw();  // ≤ 3·2^16·2^15 < 2^33
    c[i] = static_cast<int32_t>(s >> 4);
  }
  Vec3u out{};
  *ok = normalize(c[0], c[1], c[2], &out);
  return out;
}

void compute_eye(const Prepared& p, PreparedVertex& v) {
  const uint32_t i = static_cast<uint32_t>(&v - p.vertices);
  const Vec4q e = transform_point(p.model_view, p.mesh->positions[i]);
  v.eye = {e.x, e.y, e.z};
  v.normal = {};
  if (p.mesh->normals != nullptr) {
    bool ok = false;
    v.normal = transform_normal(p.normal_matrix, p.mesh->normals[i], &ok);
    if (!ok) v.normal = {};
  }
  v.state |= kHasEye;
}

void project_vertex(const Prepared& p, PreparedVertex& v) {
  const int64_t w = v.clip[3];
  FIXSHADE_ASSERT(w > 0);
  // sx = round(S/2·W·(x + w)/w) with S subpixels per pixel: x_ndc = −1 → 0, +1 → S·W.
  // y is flipped.
  constexpr int64_t kHalfS = int64_t{1} << (scanline::kSubpixelBits + 16) >> 17;  // S/2 (0 when S = 1)
  constexpr bool kOdd = scanline::kSubpixelBits == 0;
  // One reciprocal of w serves the three divisions (bit for bit div_round's results); with
  // S = 1 the halving moves into the divisor, 2w.
  const Divisor by_w(w);
  const Divisor by_xy = kOdd ? Divisor(2 * w) : by_w;
  constexpr int64_t kScale = kOdd ? 1 : kHalfS;
  const int64_t sx = by_xy.div_round(kScale * p.frame_width * (int64_t{v.clip[0]} + w));
  const int64_t sy = by_xy.div_round(kScale * p.frame_height * (w - int64_t{v.clip[1]}));
  // depth·2^F = (z/w + 1)/2 · 65535 · 2^F, plus ½ LSB so that >> F rounds.
  constexpr int kF = kDepthFrac;
  int64_t d = by_w.div_round(int64_t{65535} * (int64_t{1} << (kF - 1)) * (int64_t{v.clip[2]} + w));
  if (d < 0) d = 0;
  if (d > int64_t{65535} << kF) d = int64_t{65535} << kF;
  v.sx = static_cast<int32_t>(sx < -scanline::kMaxCoord ? -scanline::kMaxCoord
                                                        : (sx > scanline::kMaxCoord ? scanline::kMaxCoord : sx));
  v.sy = static_cast<int32_t>(sy < -scanline::kMaxCoord ? -scanline::kMaxCoord
                                                        : (sy > scanline::kMaxCoord ? scanline::kMaxCoord : sy));
  v.depth = static_cast<int32_t>(d) + (1 << (kF - 1));
}

uint8_t outcode(const int32_t c[4], int32_t guard) {
  const int64_t x = c[0], y = c[1], z = c[2], w = c[3];
  const int64_t gw = w * guard;
  uint8_t oc = 0;
  if (z < -w || w <= 0) oc |= kClipNear;  // w = 0 with x = y = z = 0 passes every plane test
  if (z > w) oc |= kClipFar;
  if (x < -gw) oc |= kClipLeft;
  if (x > gw) oc |= kClipRight;
  if (y < -gw) oc |= kClipBottom;
  if (y > gw) oc |= kClipTop;
  return oc;
}

}  // namespace internal

Status prepare(const DrawCall& call, int32_t frame_width, int32_t frame_height, PreparedVertex* scratch,
               uint32_t scratch_count, Prepared* out) {
  if (call.mesh == nullptr || call.camera == nullptr) return Status::kBadMesh;
  const Mesh& mesh = *call.mesh;
  if (const Status s = mesh.validate(); s != Status::kOk) return s;
  if (frame_width < 1 || frame_height < 1 || frame_width > kMaxBufferDim || frame_height > kMaxBufferDim)
    return Status::kBadBuffer;
  if (scratch == nullptr || scratch_count < mesh.vertex_count) return Status::kScratchTooSmall;

  Prepared p{};
  p.mesh = call.mesh;
  p.vertices = scratch;
  p.frame_width = frame_width;
  p.frame_height = frame_height;
  // Guard band: screen coordinates stay within ±2^16 subpixels = ±4096 px when
  // |x_ndc| ≤ guard, since x_screen = (x_ndc + 1)·W/2 ≤ (guard + 1)·W/2.
  const int32_t dim = frame_width > frame_height ? frame_width : frame_height;
  p.guard = 8192 / dim - 1;
  if (p.guard < 1) p.guard = 1;
  p.depth_test = call.options.depth_test;
  p.dither = call.options.dither;
  p.cull_back = call.options.cull_back;
  p.trace = call.options.trace;
  p.coverage_counts = call.options.coverage_counts;
  if (const Status s = prepare_lighting(call.lighting, mesh.material, &p.lighting); s != Status::kOk) return s;

  // Clip coordinates from one transform by MVP; eye-space position and normal are computed
  // later, only for vertices of triangles that survive culling (Pipeline::ensure_eye).
  p.model_view = call.camera->view * call.model;
  p.normal_matrix = normal_matrix(p.model_view);
  const Mat4 mvp = call.camera->projection * p.model_view;
  for (uint32_t i = 0; i < mesh.vertex_count; ++i) {
    PreparedVertex& v = scratch[i];
    const Vec4q c = transform_point(mvp, mesh.positions[i]);
    v.clip[0] = c.x.raw();
    v.clip[1] = c.y.raw();
    v.clip[2] = c.z.raw();
    v.clip[3] = c.w.raw();
    v.state = 0;
    v.outcode = internal::outcode(v.clip, p.guard);
    if (v.outcode == 0) internal::project_vertex(p, v);
  }

  p.derived_mask = internal::derive_mask(p, call.options);
  const EffectMask want = call.options.force_general ? general_mask(p.derived_mask) : p.derived_mask;
  p.fn = internal::find_instantiation(want, &p.mask);
  if (p.fn == nullptr) return Status::kEffectNotCompiled;
  *out = p;
  return Status::kOk;
}

Status raster(const Prepared& prepared, const Target& target, DrawStats* stats) {
  if (const Status s = target.validate(); s != Status::kOk) return s;
  if (target.frame_width != prepared.frame_width || target.frame_height != prepared.frame_height)
    return Status::kBufferMismatch;
  if (prepared.fn == nullptr || prepared.mesh == nullptr) return Status::kBadMesh;
  return prepared.fn(prepared, target, stats);
}

Status draw(const DrawCall& call, const Target& target, PreparedVertex* scratch, uint32_t scratch_count,
            DrawStats* stats) {
  if (const Status s = target.validate(); s != Status::kOk) return s;
  Prepared p;
  if (const Status s = prepare(call, target.frame_width, target.frame_height, scratch, scratch_count, &p);
      s != Status::kOk)
    return s;
  return raster(p, target, stats);
}

}  // namespace fixshade
