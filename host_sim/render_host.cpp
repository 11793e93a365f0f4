// SPDX-License-Identifier: MIT
// host_sim/render_host.cpp — see render_host.hpp.
#include "render_host.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "metrics.hpp"

namespace fixshade::host {

namespace {

class TraceCollector final : public fixshade::TriangleSink {
 public:
  explicit TraceCollector(std::vector<fixshade::TracedTriangle>* out) : out_(out) {}
  void triangle(const fixshade::TracedTriangle& t) override { out_->push_back(t); }

 private:
  std::vector<fixshade::TracedTriangle>* out_;
};

void add_stats(DrawStats& a, const DrawStats& b) {
  a.triangles_in += b.triangles_in;
  a.triangles_culled += b.triangles_culled;
  a.triangles_clipped += b.triangles_clipped;
  a.triangles_drawn += b.triangles_drawn;
  a.pixels_covered += b.pixels_covered;
}

}  // namespace

std::string feature_names(FeatureMask m) {
  std::string s;
  for (int b = 0; b < feature::kCount; ++b)
    if (m & (1u << b)) {
      if (!s.empty()) s += '+';
      s += fixshade::feature_name(1u << b);
    }
  return s.empty() ? "none" : s;
}

bool render_fixed(const std::vector<fixshade::DrawCall>& calls, int width, int height, uint16_t clear_color,
                  const HostRenderOptions& options, FixedFrame* out, std::string* error) {
  FixedFrame& f = *out;
  f = FixedFrame{};
  f.width = width;
  f.height = height;
  const size_t npix = static_cast<size_t>(std::max(width, 0)) * static_cast<size_t>(std::max(height, 0));
  f.color.assign(npix, clear_color);
  f.depth.assign(npix, fixshade::kDepthClear);
  f.max_coverage.assign(npix, 0);
  const fixshade::Target target{
      {f.color.data(), width, height, width}, {f.depth.data(), width, height, width}, width, height, 0};
  if (target.validate() != Status::kOk) {
    if (error) *error = "bad frame size " + std::to_string(width) + "x" + std::to_string(height);
    return false;
  }
  uint32_t max_vertices = 1;
  for (const DrawCall& c : calls)
    if (c.mesh != nullptr) max_vertices = std::max<uint32_t>(max_vertices, c.mesh->vertex_count);
  std::vector<fixshade::PreparedVertex> scratch(max_vertices);
  f.traces.resize(calls.size());
  // One count array for the draw being rendered, folded into the per-pixel digest after it:
  // memory does not grow with the number of draws.
  std::vector<uint8_t> counts;
  if (options.coverage) {
    counts.assign(npix, 0);
    f.coverage.assign(npix, 0);
  }
  f.overdraw_pixels.assign(calls.size(), 0);
  for (size_t i = 0; i < calls.size(); ++i) {
    DrawCall call = calls[i];
    TraceCollector sink(&f.traces[i]);
    call.options.trace = options.trace ? &sink : nullptr;
    call.options.coverage_counts = options.coverage ? counts.data() : nullptr;
    fixshade::Prepared prepared;
    Status s = fixshade::prepare(call, width, height, scratch.data(), static_cast<uint32_t>(scratch.size()), &prepared);
    DrawStats st{};
    if (s == Status::kOk) s = fixshade::raster(prepared, target, &st);
    if (s != Status::kOk) {
      if (error) {
        *error = "draw call " + std::to_string(i) + ": " + fixshade::to_string(s);
        if (s == Status::kFeatureNotCompiled) *error += " (" + feature_names(fixshade::missing_features(call)) + ")";
      }
      return false;
    }
    f.stats.push_back(st);
    add_stats(f.total, st);
    // What the scene calls for: the simulator's own trace and coverage counts (the diagnostics
    // feature) are instrumentation, not part of the scene.
    f.features.push_back(prepared.features & ~feature::kDiagnostics);
    if (options.coverage) {
      f.overdraw_pixels[i] = count_over_one(counts.data(), npix);
      f.overdraw_total += f.overdraw_pixels[i];
      for (size_t p = 0; p < npix; ++p)
        if (const uint8_t c = counts[p]) {
          f.max_coverage[p] = std::max(f.max_coverage[p], c);
          f.coverage[p] += coverage_digest_term(i, c);
          counts[p] = 0;
        }
    }
  }
  return true;
}

bool render_fixed(const FixedScene& scene, const HostRenderOptions& options, FixedFrame* out, std::string* error) {
  return render_fixed(scene.draws, scene.width, scene.height, scene.clear_color, options, out, error);
}

const char* shading_name(Shading s) {
  switch (s) {
    case Shading::kFlat:
      return "flat";
    case Shading::kGouraud:
      return "gouraud";
    case Shading::kPhong:
      return "phong";
  }
  return "?";
}

int error_bound_lsb(Shading s) {
  return s == Shading::kPhong ? 2 : 1;
}

int error_bound_lsb(const SceneRun& run) {
  return (run.features & feature::kTexture) != 0 ? kTexturedBoundLsb : error_bound_lsb(run.shading);
}

bool run_scene(const SceneD& scene, const RunOptions& options, SceneRun* out, std::string* error) {
  SceneRun& r = *out;
  r = SceneRun{};
  r.scene_name = scene.name;
  r.shading = scene.shading;
  r.dither = scene.dither;
  FixedScene fs;
  if (!make_fixed_scene(scene, &fs, error)) return false;
  HostRenderOptions ho;
  ho.trace = options.reference;
  ho.coverage = options.coverage;
  if (!render_fixed(fs, ho, &r.fixed, error)) {
    if (error) *error = scene.source_path + ": " + *error;
    return false;
  }
  for (FeatureMask m : r.fixed.features) r.features |= m;
  if (!options.reference) return true;
  ReferenceOptions ro;
  ro.perspective_correct = options.perspective_correct;
  if (options.library_matrices) {
    ro.view = &fs.view_d;
    ro.projection = &fs.projection_d;
  }
  if (!render_reference(fs.snapped, r.fixed.traces, &r.ref, error, ro)) return false;
  r.has_reference = true;
  const size_t npix = r.fixed.color.size();
  r.mismatch.assign(npix, 0);
  r.compared.assign(npix, 0);
  std::vector<uint8_t> well(npix, 0);
  for (size_t p = 0; p < npix; ++p) {
    const bool fw = r.fixed.depth[p] != fixshade::kDepthClear;
    const bool rw = r.ref.written[p] != 0;
    const bool ill = r.ref.ill_conditioned[p] != 0;
    const bool cov_diff = options.coverage && r.fixed.coverage[p] != r.ref.coverage[p];
    r.coverage_mismatches += cov_diff ? 1 : 0;
    r.written_mismatches += (fw != rw && !ill) ? 1 : 0;
    r.mismatch[p] = (cov_diff || (fw != rw && !ill)) ? 1 : 0;
    r.compared[p] = (fw || rw) ? 1 : 0;
    well[p] = (r.compared[p] && !ill) ? 1 : 0;
    r.ill_conditioned_pixels += (r.compared[p] && ill) ? 1 : 0;
    if (fw && rw && !ill) {
      r.max_depth_diff = std::max(r.max_depth_diff, std::abs(int{r.fixed.depth[p]} - int{r.ref.depth[p]}));
      r.max_depth_vs_exact = std::max(r.max_depth_vs_exact, std::fabs(r.fixed.depth[p] - r.ref.depth_exact[p]));
    }
  }
  r.error = compare_rgb565(r.fixed.color.data(), r.ref.color.data(), well.data(), r.fixed.width, r.fixed.height,
                           r.ref.exact.data());
  r.error_all = compare_rgb565(r.fixed.color.data(), r.ref.color.data(), r.compared.data(), r.fixed.width,
                               r.fixed.height, r.ref.exact.data());
  if (options.ideal && (r.features & (feature::kAreaLight | feature::kShadow)) != 0) {
    if (!render_ideal(fs.snapped, r.fixed.traces, &r.ideal, error, ro)) return false;
    r.has_ideal = true;
    std::vector<uint8_t> both(npix, 0);
    for (size_t p = 0; p < npix; ++p)
      both[p] = (r.fixed.depth[p] != fixshade::kDepthClear && r.ideal.written[p]) ? 1 : 0;
    r.model_error = compare_rgb565(r.fixed.color.data(), r.ideal.color.data(), both.data(), r.fixed.width,
                                   r.fixed.height, r.ideal.exact.data());
    r.ideal_vs_reference = compare_rgb565(r.ref.color_undithered.data(), r.ideal.color.data(), both.data(),
                                          r.fixed.width, r.fixed.height, r.ideal.exact.data());
  }
  if (!r.ref.ideal_color.empty()) {
    std::vector<uint8_t> both(npix, 0);
    for (size_t p = 0; p < npix; ++p)
      both[p] = (r.fixed.depth[p] != fixshade::kDepthClear && r.ref.written[p] != 0) ? 1 : 0;
    r.texture_model_error = compare_rgb565(r.fixed.color.data(), r.ref.ideal_color.data(), both.data(), r.fixed.width,
                                           r.fixed.height, nullptr);
    r.has_texture_ideal = true;
  }
  return true;
}

bool within_bounds(const SceneRun& run, std::string* why) {
  std::string w;
  if (!run.has_reference)
    w = "no reference rendered";
  else if (run.error.max_abs > error_bound_lsb(run))
    w = "max error " + std::to_string(run.error.max_abs) + " LSB > " + std::to_string(error_bound_lsb(run));
  else if (run.coverage_mismatches != 0)
    w = std::to_string(run.coverage_mismatches) + " coverage mismatches";
  else if (run.written_mismatches != 0)
    w = std::to_string(run.written_mismatches) + " pixels written by only one renderer";
  if (why) *why = w;
  return w.empty();
}

namespace {

nlohmann::json num_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json stats_json(const DrawStats& s) {
  return {{"triangles_in", s.triangles_in},
          {"triangles_culled", s.triangles_culled},
          {"triangles_clipped", s.triangles_clipped},
          {"triangles_drawn", s.triangles_drawn},
          {"pixels_covered", s.pixels_covered}};
}

}  // namespace

nlohmann::json report_json(const SceneD& scene, const SceneRun& run) {
  using nlohmann::json;
  json j;
  j["format"] = "fixshade-report-1";
  j["scene"] = {{"name", scene.name}, {"file", scene.source_path}};
  j["size"] = {scene.width, scene.height};
  j["shading"] = shading_name(run.shading);
  j["dither"] = run.dither;
  j["features"] = {{"mask", run.features}, {"names", feature_names(run.features)}};
  json meshes = json::array();
  for (size_t i = 0; i < run.fixed.stats.size(); ++i) {
    json m;
    m["name"] = i < scene.meshes.size() ? scene.meshes[i].name : std::string();
    m["features"] = {{"mask", run.fixed.features[i]}, {"names", feature_names(run.fixed.features[i])}};
    m["stats"] = stats_json(run.fixed.stats[i]);
    if (!run.fixed.coverage.empty()) m["overdraw_pixels"] = run.fixed.overdraw_pixels[i];
    meshes.push_back(m);
  }
  j["meshes"] = meshes;
  j["stats"] = stats_json(run.fixed.total);
  if (!run.fixed.coverage.empty()) j["overdraw_pixels"] = run.fixed.overdraw_total;
  if (!run.has_reference) {
    j["reference"] = nullptr;
    return j;
  }
  // What the reference evaluated: the lighting features it derived in double from the scene,
  // and whether it formed normals and positions at all (reference.hpp).
  FeatureMask ref_features = 0;
  bool ref_normals = false, ref_positions = false;
  for (size_t i = 0; i < run.ref.features.size(); ++i) {
    ref_features |= run.ref.features[i];
    ref_normals = ref_normals || run.ref.formed_normals[i];
    ref_positions = ref_positions || run.ref.formed_positions[i];
    if (i < j["meshes"].size())
      j["meshes"][i]["reference_features"] = {{"mask", run.ref.features[i]},
                                              {"names", feature_names(run.ref.features[i])},
                                              {"normals", run.ref.formed_normals[i] != 0},
                                              {"positions", run.ref.formed_positions[i] != 0}};
  }
  j["reference_features"] = {{"mask", ref_features},
                             {"names", feature_names(ref_features)},
                             {"normals", ref_normals},
                             {"positions", ref_positions}};
  j["error"] = error_json(run.error);
  if (run.has_ideal) {
    j["model_error"] = error_json(run.model_error);
    j["reference_model_error"] = error_json(run.ideal_vs_reference);
  }
  j["error_all_pixels"] = error_json(run.error_all);
  j["ill_conditioned"] = {{"pixels", run.ill_conditioned_pixels},
                          {"depth_tie_pixels", run.ref.depth_tie_pixels},
                          {"lighting_edge_pixels", run.ref.lighting_edge_pixels},
                          {"texel_edge_pixels", run.ref.texel_edge_pixels}};
  if (run.has_texture_ideal) j["texture_model_error"] = error_json(run.texture_model_error);
  j["depth"] = {{"max_diff", run.max_depth_diff}, {"max_vs_exact", run.max_depth_vs_exact}};
  j["coverage"] = {{"mismatched_pixels", run.coverage_mismatches},
                   {"written_mismatched_pixels", run.written_mismatches}};
  j["geometry"] = {{"traced_vertices", run.ref.traced_vertices},
                   {"max_snap_error_subpx", run.ref.max_geometry_error_subpx},
                   {"mean_snap_error_subpx", run.ref.mean_geometry_error_subpx}};
  std::string why;
  const bool ok = within_bounds(run, &why);
  j["bounds"] = {{"max_abs_lsb_allowed", error_bound_lsb(run)}, {"ok", ok}, {"violation", why}};
  return j;
}

nlohmann::json error_json(const ImageError& e) {
  using nlohmann::json;
  json err;
  err["pixels"] = e.pixels;
  err["pixels_compared"] = e.pixels_compared;
  err["max_abs_lsb"] = e.max_abs;
  err["share_over_1_lsb"] = e.share_over1;
  err["share_exactly_1_lsb"] = e.share_eq1;
  err["psnr_native_db"] = num_or_null(e.psnr_native_db);
  err["psnr_8bit_db"] = num_or_null(e.psnr_8bit_db);
  err["expansion_8bit"] = "bit replication";
  static const char* kCh[3] = {"r", "g", "b"};
  for (size_t c = 0; c < 3; ++c) {
    const ChannelError& ce = e.channel[c];
    err["channels"][kCh[c]] = {{"max_abs_lsb", ce.max_abs},
                               {"mean_abs_lsb", ce.mean_abs},
                               {"share_over_1_lsb", ce.share_over1},
                               {"share_exactly_1_lsb", ce.share_eq1},
                               {"rmse_lsb", ce.rmse},
                               {"psnr_native_db", num_or_null(ce.psnr_native_db)},
                               {"psnr_8bit_db", num_or_null(ce.psnr_8bit_db)},
                               {"max_vs_exact_lsb", ce.max_vs_exact},
                               {"mean_vs_exact_lsb", ce.mean_vs_exact}};
  }
  return err;
}

}  // namespace fixshade::host
