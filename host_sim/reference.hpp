// SPDX-License-Identifier: MIT
// host_sim/reference.hpp — the double-precision reference renderer (same algorithm).
//
// The reference redraws exactly the triangles the fixed pipeline rasterised (the
// TracedTriangles it reported), so geometry and fill rule are shared by construction, and
// everything that is arithmetic is redone in double:
//   - coverage of the traced, snapped subpixel vertices with exact int64 edge functions and
//     the top-left rule (docs: notes/conventions.md) — an independent implementation, not the
//     library's scanline walker;
//   - each traced vertex's attributes rebuilt from the SceneD in double: eye-space
//     positions and normals of the source vertices (double model and view matrices, normal
//     matrix = inverse transpose) combined with the traced Q2.30 weights; clip coordinates in
//     double give z_ndc and the depth;
//   - interpolation in screen space with exact barycentrics at pixel centres; lighting with
//     ref_shade (exact pow); depth test in uint16 (floor(depth + ½), GL_LESS); RGB565 with
//     round-to-nearest, and the 4×4 Bayer dither when the scene dithers.
// Like the library, it does only the work a draw's lighting calls for (ref_lighting.hpp,
// derived in double from the scene): no normals (per vertex, per face, interpolated or
// normalised per pixel) without diffuse or specular; no positions interpolated when nothing
// depends on the point; one colour per mesh when nothing varies; no discontinuity checks for a
// discontinuity the lighting cannot have (n·l = 0 needs specular, the cone edge a spot).
// It also keeps the exact linear colour per pixel and the distance between every traced
// (snapped) vertex and its double projection (the geometry error).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fixshade/features.hpp"
#include "fixshade/internal/scanline.hpp"
#include "fixshade/render.hpp"
#include "scene.hpp"

namespace fixshade::host {

// The triangles the fixed pipeline rasterised, per mesh in draw order (index = mesh index).
using TraceLog = std::vector<std::vector<fixshade::TracedTriangle>>;

// Exact top-left coverage of the pixel centre (cx, cy) (subpixels; a centre is
// (S·px + S/2, S·py + S/2), S = scanline::kSubpixel, 16 by default) by the triangle with
// snapped vertices (x[i], y[i]) (subpixels), in either winding. Zero-area triangles cover nothing.
bool covers_exact(const int64_t x[3], const int64_t y[3], int64_t cx, int64_t cy);

// Twice the signed area in subpixels², (x1−x0)(y2−y0) − (y1−y0)(x2−x0) on the y-down screen:
// negative for front faces (counter-clockwise in GL's y-up NDC).
int64_t signed_area2(const int64_t x[3], const int64_t y[3]);

// Every pixel of the frame [0, w) × [0, h) whose centre the triangle covers (top-left rule),
// with the exact barycentric weights of that centre: l[i] is the weight of vertex i
// (non-negative, summing to 1). visit(px, py, l) is called once per covered pixel.
template <typename Visit>
void rasterize_exact(const int64_t x[3], const int64_t y[3], int w, int h, Visit&& visit);

// Every draw's per-pixel coverage count folded into one 64-bit value per pixel, so two
// renderers' counts are compared in memory that does not grow with the number of draws:
// digest(pixel) = Σ over draws d of coverage_digest_term(d, count_d(pixel)), mod 2^64. The term
// is a bijective mix (splitmix64's finaliser) of (d, count) that is 0 exactly for count 0, so the
// digests of two renderers differ at every pixel where exactly one draw's count differs; where
// several do, their differences cancel with probability 2^-64. Draws d < 2^56.
inline uint64_t coverage_digest_term(size_t draw, uint8_t count) {
  if (count == 0) return 0;
  uint64_t x = (static_cast<uint64_t>(draw) << 8) | count;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9u;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebu;
  return x ^ (x >> 31);
}

struct ReferenceFrame {
  int width = 0, height = 0;
  std::vector<uint16_t> color;             // RGB565, dithered iff the scene dithers
  std::vector<uint16_t> color_undithered;  // RGB565, always round-to-nearest
  std::vector<double> exact;               // 3 per pixel: the linear colour in [0, 1]
  std::vector<uint16_t> depth;             // cleared to 65535
  std::vector<uint8_t> written;            // 1 where some triangle passed the depth test
  std::vector<uint64_t> coverage;          // per pixel: coverage digest of the meshes' counts (≤ 255)
  std::vector<double> depth_exact;         // the unrounded depth of the visible surface (65535 clear)
  // Per pixel, why its final colour is ill-conditioned (0: well-conditioned), bits:
  //   kDepthTie: some depth test at this pixel compared values within depth_tie_tolerance
  //     of each other, so a depth error that small could pick the other surface;
  //   kLightingEdge: the visible surface's lighting was evaluated (at this pixel for Phong,
  //     at a vertex or centroid of its triangle for Gouraud/flat) within
  //     discontinuity_tolerance of a discontinuity of the lighting model: n·l = 0 for a
  //     light with specular (the f_i switch), or −l·s = cos(cutoff) at a spot's cone edge.
  //   There the exact result jumps, and any arithmetic error may land on the other side.
  //   kTexelEdge: a textured pixel whose texture coordinates lie within texel_edge_tolerance of
  //     a texel boundary (nearest) or a weight step (bilinear, 1/32 texel) — the tolerance is in
  //     units of that step — or whose span's ρ lies within
  //     mip_edge_tolerance of a mipmap level boundary: there the sampled texel jumps.
  std::vector<uint8_t> ill_conditioned;
  int64_t texel_edge_pixels = 0;  // final pixels with kTexelEdge only
  // Textured scenes: the ideal frame (ref_texture.hpp: the texture box-filtered over each pixel's
  // footprint, lit as `color`, never dithered), for the texture's model error. Empty without a
  // textured mesh.
  std::vector<uint16_t> ideal_color;
  int64_t depth_tie_pixels = 0;         // final pixels with kDepthTie
  int64_t lighting_edge_pixels = 0;     // final pixels with kLightingEdge (and not kDepthTie)
  double max_geometry_error_subpx = 0;  // max |traced − double-projected| over vertices
  double mean_geometry_error_subpx = 0;
  int64_t traced_vertices = 0;
  int64_t triangles = 0;  // traced triangles drawn
  // Per mesh, the lighting features the reference evaluated (ref_lighting_features: derived in
  // double from the scene, by the library's rule), and what it skipped: whether it formed
  // normals and positions at all.
  std::vector<FeatureMask> features;
  std::vector<uint8_t> formed_normals, formed_positions;
};

struct ReferenceOptions {
  // View and projection matrices to use instead of the double ones built from
  // scene.camera (e.g. FixedScene::view_d / projection_d, the library's own rounded
  // matrices decoded exactly). Null: build them in double (host_math.hpp).
  const M4* view = nullptr;
  const M4* projection = nullptr;
  // Interpolate colour, normal and eye position perspective-correctly (weights λ_i/w_i,
  // renormalised) instead of screen-linearly; depth stays screen-linear. For the
  // accuracy sweep's perspective-correct builds; the default pipeline is affine.
  bool perspective_correct = false;
  // Ill-conditioning thresholds (see ReferenceFrame::ill_conditioned): depth units (of
  // 65535) and the distance of n·l or −l·s from its discontinuity.
  double depth_tie_tolerance = 2.0;
  double discontinuity_tolerance = 1.0 / 1024;
  // Textures: steps (a texel of the level sampled, nearest; a weight step, bilinear) and log2
  // units of ρ (see kTexelEdge).
  double texel_edge_tolerance = 1.0 / 256;
  double mip_edge_tolerance = 1.0 / 512;
  bool ideal_textures = true;  // render ideal_color for textured scenes
};

inline constexpr uint8_t kDepthTie = 1, kLightingEdge = 2, kTexelEdge = 4;

// Renders scene (its shading, dither and clear settings) from the traced triangles, which
// the fixed pipeline produced for the same scene (normally FixedScene::snapped, the inputs
// as the library sees them, so that only arithmetic differs).
// Returns false with *error set if the traces do not fit the scene (wrong mesh count,
// out-of-range indices) or the camera is degenerate.
// The view and projection a reference renders with: the options' matrices where given, else the
// scene camera's (look-at, and perspective or orthographic for the frame's aspect). False for a
// degenerate camera.
bool reference_camera(const SceneD& scene, const ReferenceOptions& options, M4* view, M4* proj);
// A light in eye space: a world-space light's position, directions and an area light's
// half-edges moved by view (directions renormalised); an eye-space light unchanged.
LightD light_to_eye(const LightD& l, const M4& view);

bool render_reference(const SceneD& scene, const TraceLog& traces, ReferenceFrame* out, std::string* error,
                      const ReferenceOptions& options = {});

// 565 conversion of a linear colour channel v in [0, 1] to max_value (31 or 63) steps:
// floor(max·v + ½), or with dither threshold index b in 0..15 (Bayer[py&3][px&3]):
// min(max, floor(max·v + (b + ½)/16)).
unsigned quantize_channel(double v, unsigned max_value);
unsigned quantize_channel_dither(double v, unsigned max_value, int bayer);
int bayer4(int px, int py);  // the 4×4 Bayer matrix of conventions.md, [py&3][px&3]

// --- implementation of the template ---

template <typename Visit>
void rasterize_exact(const int64_t xin[3], const int64_t yin[3], int w, int h, Visit&& visit) {
  int64_t x[3] = {xin[0], xin[1], xin[2]}, y[3] = {yin[0], yin[1], yin[2]};
  int idx[3] = {0, 1, 2};
  int64_t a2 = signed_area2(x, y);
  if (a2 == 0) return;
  if (a2 < 0) {  // orient so that every edge function is ≥ 0 inside
    std::swap(x[1], x[2]);
    std::swap(y[1], y[2]);
    std::swap(idx[1], idx[2]);
    a2 = -a2;
  }
  int64_t minx = x[0], maxx = x[0], miny = y[0], maxy = y[0];
  for (int i = 1; i < 3; ++i) {
    minx = x[i] < minx ? x[i] : minx;
    maxx = x[i] > maxx ? x[i] : maxx;
    miny = y[i] < miny ? y[i] : miny;
    maxy = y[i] > maxy ? y[i] : maxy;
  }
  // Pixels whose centre S·p + S/2 lies in [min, max] (S = scanline::kSubpixel, the build's
  // subpixels per pixel); floor division for negatives.
  constexpr int64_t kS = fixshade::scanline::kSubpixel, kH = fixshade::scanline::kHalf;
  auto floor_div16 = [](int64_t v) { return v >= 0 ? v / kS : -((-v + kS - 1) / kS); };
  int64_t px0 = floor_div16(minx - kH), px1 = floor_div16(maxx - kH) + 1;
  int64_t py0 = floor_div16(miny - kH), py1 = floor_div16(maxy - kH) + 1;
  px0 = px0 < 0 ? 0 : px0;
  py0 = py0 < 0 ? 0 : py0;
  px1 = px1 > w - 1 ? w - 1 : px1;
  py1 = py1 > h - 1 ? h - 1 : py1;
  bool top_left[3];
  int64_t dx[3], dy[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    dx[i] = x[j] - x[i];
    dy[i] = y[j] - y[i];
    top_left[i] = dy[i] < 0 || (dy[i] == 0 && dx[i] > 0);
  }
  const double inv = 1.0 / static_cast<double>(a2);
  for (int64_t py = py0; py <= py1; ++py) {
    const int64_t cy = kS * py + kH;
    for (int64_t px = px0; px <= px1; ++px) {
      const int64_t cx = kS * px + kH;
      int64_t e[3];
      bool in = true;
      for (int i = 0; i < 3 && in; ++i) {
        e[i] = dx[i] * (cy - y[i]) - dy[i] * (cx - x[i]);
        in = e[i] > 0 || (e[i] == 0 && top_left[i]);
      }
      if (!in) continue;
      // Edge i (from vertex i to i+1) is opposite vertex i+2.
      double l[3];
      l[idx[2]] = static_cast<double>(e[0]) * inv;
      l[idx[0]] = static_cast<double>(e[1]) * inv;
      l[idx[1]] = static_cast<double>(e[2]) * inv;
      visit(static_cast<int>(px), static_cast<int>(py), static_cast<const double*>(l));
    }
  }
}

}  // namespace fixshade::host
