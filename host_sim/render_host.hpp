// SPDX-License-Identifier: MIT
// host_sim/render_host.hpp — renders a list of draw calls with the fixed-point library
// into a full frame on the host, collecting the diagnostics the reference and the report
// need: the traced triangles, per-mesh coverage counts, draw statistics and the features
// each draw used.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "fixshade/precision.hpp"
#include "fixshade/render.hpp"
#include "metrics.hpp"
#include "reference.hpp"

namespace fixshade::host {

struct FixedFrame {
  int width = 0, height = 0;
  std::vector<uint16_t> color;           // RGB565, row-major, stride = width
  std::vector<uint16_t> depth;           // cleared to 65535
  TraceLog traces;                       // per draw call, the triangles rasterised
  std::vector<uint64_t> coverage;        // per pixel: coverage digest (reference.hpp) of the draws' counts
  std::vector<uint8_t> max_coverage;     // per pixel: the largest count of any one draw
  std::vector<int64_t> overdraw_pixels;  // per draw call: pixels covered more than once
  int64_t overdraw_total = 0;            // sum over draws
  std::vector<DrawStats> stats;          // per draw call
  DrawStats total{};                     // summed
  std::vector<FeatureMask> features;     // per draw call: the features it used (Prepared)
};

struct HostRenderOptions {
  bool trace = true;     // collect TracedTriangles (needed by the reference)
  bool coverage = true;  // collect per-draw coverage counts
};

// Clears colour to clear_color and depth to 65535, then prepare() + raster() per call in
// order. Returns false with *error naming the failing call and the library's status.
bool render_fixed(const std::vector<fixshade::DrawCall>& calls, int width, int height, uint16_t clear_color,
                  const HostRenderOptions& options, FixedFrame* out, std::string* error);

// The same for a quantised scene: its draws, frame size and clear colour.
bool render_fixed(const FixedScene& scene, const HostRenderOptions& options, FixedFrame* out, std::string* error);

// "gouraud_shading+specular+…" for a feature mask (empty mask: "none").
std::string feature_names(FeatureMask mask);

// --- one scene through both renderers, compared ---

struct RunOptions {
  bool reference = true;  // also render the double reference and compare
  bool coverage = true;   // per-draw coverage counts (overdraw, coverage mismatches)
  // The reference renders FixedScene::snapped (the inputs as quantised for the library)
  // with its own double matrices; library_matrices uses the library's rounded view and
  // projection matrices (decoded exactly) instead.
  bool library_matrices = false;
  // The reference interpolates perspective-correctly exactly when this build of the library
  // does (precision.hpp); every-N correction is then counted as arithmetic error.
  bool perspective_correct = fixshade::BuildPrecision::perspective != fixshade::precision::Perspective::kAffine;
};

struct SceneRun {
  std::string scene_name;
  Shading shading = Shading::kGouraud;
  bool dither = false;
  FixedFrame fixed;
  bool has_reference = false;
  ReferenceFrame ref;
  // Fixed vs reference, both at the scene's dither setting, over the compared pixels that
  // are well-conditioned (ReferenceFrame::ill_conditioned == 0): the bounds apply to these.
  ImageError error;
  ImageError error_all;                // the same over every compared pixel
  int64_t ill_conditioned_pixels = 0;  // compared pixels left out of `error`
  // Depth: max |fixed − reference| stored value and max |fixed − exact| (uint16 units) over
  // well-conditioned pixels both wrote.
  int max_depth_diff = 0;
  double max_depth_vs_exact = 0;
  // Pixels where some draw's coverage count differs between the fixed pipeline and the
  // reference's exact rasteriser (the fill-rule check).
  int64_t coverage_mismatches = 0;
  // Well-conditioned pixels written (passed the depth test) by one renderer and not the other.
  int64_t written_mismatches = 0;
  std::vector<uint8_t> mismatch;  // per pixel: 1 where coverage or written state differs
  std::vector<uint8_t> compared;  // per pixel: 1 where either renderer wrote
  FeatureMask features = 0;       // union over draws of the features they used
  // Textured scenes: fixed against the reference's ideal frame (ReferenceFrame::ideal_color: the
  // texture box-filtered over each pixel's footprint), over the pixels both wrote — the texture's
  // model error (filtering, level choice, texel quantisation), not bounded, reported.
  bool has_texture_ideal = false;
  ImageError texture_model_error;
};

// Quantises scene, renders it with the library and (options.reference) with the double
// reference, and compares. False with *error on a scene the library rejects.
bool run_scene(const SceneD& scene, const RunOptions& options, SceneRun* out, std::string* error);

// The error bound of the shading mode: 1 LSB for flat and Gouraud, 2 for Phong.
int error_bound_lsb(Shading s);
// A run's bound: its mode's, or kTexturedBoundLsb when a draw is textured. A textured pixel is
// the lit colour (within its mode's error before the final rounding) times a texel the library
// rounds to RGB565 after filtering (½ LSB), rounded once more: 2 LSB. The reference's texture
// coordinates are exactly perspective-correct at every pixel, the library's every
// texture_perspective_span pixels and linear between: where that difference moves a bilinear
// weight across one of its 1/32-texel steps, a texel pair of full contrast changes by up to
// 63/32 of a green LSB. The pixels near a step are not all caught by kTexelEdge (its tolerance
// is for rounding, not for the linear stretch), so the bound is one LSB wider: 3.
inline constexpr int kTexturedBoundLsb = 3;
int error_bound_lsb(const SceneRun& run);
// True when run has a reference, max error ≤ error_bound_lsb and no coverage mismatch;
// otherwise *why says what failed.
bool within_bounds(const SceneRun& run, std::string* why);

const char* shading_name(Shading s);

// The JSON report of one run (docs/report-format.md), and its "error" object.
nlohmann::json report_json(const SceneD& scene, const SceneRun& run);
nlohmann::json error_json(const ImageError& e);

}  // namespace fixshade::host
