// SPDX-License-Identifier: MIT
// fixshade_sweep_run — one configuration of the accuracy sweep (tools/sweep): built once per
// precision configuration (FIXSHADE_PRECISION), it renders the bundled scenes with the
// library and measures the error against two double references:
//   same   the same-algorithm reference (host_sim/reference.hpp: the scene's shading mode,
//          its pow, affine interpolation, the inputs as quantised for the library), so the
//          difference is the configuration's arithmetic error;
//   ideal  double precision, lit per pixel (Phong shading) with exact pow, perspective-
//          correct, from the unquantised scene, so the difference is the model error too.
// The ideal is rendered once, by the build that runs with --write-ideal (the sweep uses the
// default configuration: its traced triangles, vertices snapped to 1/16 pixel, fix the
// geometry), and stored in IDEAL_DIR; the other configurations read it (--ideal IDEAL_DIR).
//
//   fixshade_sweep_run [--write-ideal] [--ideal DIR] [--out DIR] [--label TEXT] SCENE.json...
//       writes DIR/result.json (per scene: both errors) and DIR/strip.png (per scene:
//       fixed | same-algorithm reference | its diff | ideal | diff against the ideal)
//   fixshade_sweep_run --bench SCENE.json
//       renders the scene's draw calls once into a full frame (for callgrind: tools/sweep
//       counts the instructions of fixshade::draw) and prints the covered pixels.
//   --shading flat|gouraud|phong, --dither on|off (either form) override every scene's
//       setting: the sweep's run-time configurations.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "fixshade/precision.hpp"
#include "fixshade/render.hpp"
#include "image.hpp"
#include "metrics.hpp"
#include "reference.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"

namespace {

using namespace fixshade::host;
namespace fsys = std::filesystem;

// Run-time settings the sweep varies besides the precision configuration: every scene's
// shading mode and dithering, and every texture's filter and mipmap chain, overriding the scene
// file (--shading, --dither, --texture-filter, --mipmap off).
struct Overrides {
  bool shading_set = false;
  Shading shading = Shading::kGouraud;
  int dither = -1;          // −1: the scene's own
  int texture_filter = -1;  // −1: the scene's own; else a fixshade::TextureFilter
  bool no_mipmap = false;   // keep only level 0 of every texture
};

void apply(const Overrides& o, SceneD* scene) {
  if (o.shading_set) scene->shading = o.shading;
  if (o.dither >= 0) scene->dither = o.dither != 0;
  for (TextureD& t : scene->textures) {
    if (o.texture_filter >= 0) t.filter = static_cast<fixshade::TextureFilter>(o.texture_filter);
    if (o.no_mipmap && t.levels.size() > 1) t.levels.resize(1);
  }
}

int bench(const std::string& path, const Overrides& o) {
  SceneD scene;
  std::string error;
  if (!load_scene(path, &scene, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  apply(o, &scene);
  FixedScene fs;
  if (!make_fixed_scene(scene, &fs, &error)) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const int w = fs.width, h = fs.height;
  std::vector<uint16_t> color(static_cast<size_t>(w) * static_cast<size_t>(h));
  std::vector<uint16_t> depth(color.size());
  fixshade::Target t;
  t.color = {color.data(), w, h, w};
  t.depth = {depth.data(), w, h, w};
  t.frame_width = w;
  t.frame_height = h;
  size_t max_vertices = 0;
  for (const auto& m : fs.meshes) max_vertices = std::max(max_vertices, m.positions.size());
  std::vector<fixshade::PreparedVertex> scratch(max_vertices);
  t.color.fill(fs.clear_color);
  t.depth.fill(fixshade::kDepthClear);
  fixshade::DrawStats st;
  for (const fixshade::DrawCall& call : fs.draws) {
    const fixshade::Status s = fixshade::draw(call, t, scratch.data(), static_cast<uint32_t>(scratch.size()), &st);
    if (s != fixshade::Status::kOk) {
      std::fprintf(stderr, "draw failed: %s\n", fixshade::to_string(s));
      return 1;
    }
  }
  std::printf("pixels_covered %u\n", st.pixels_covered);
  return 0;
}

// The ideal frame as stored: "FSI1", width, height (int32 LE), then w·h uint16 colours and
// w·h bytes written (1 where a surface is visible).
struct Ideal {
  int width = 0, height = 0;
  std::vector<uint16_t> color;
  std::vector<uint8_t> written;
};

bool save_ideal(const std::string& path, const Ideal& im) {
  std::ofstream f(path, std::ios::binary);
  const int32_t hdr[2] = {im.width, im.height};
  f.write("FSI1", 4);
  f.write(reinterpret_cast<const char*>(hdr), sizeof hdr);
  f.write(reinterpret_cast<const char*>(im.color.data()), static_cast<std::streamsize>(im.color.size() * 2));
  f.write(reinterpret_cast<const char*>(im.written.data()), static_cast<std::streamsize>(im.written.size()));
  return static_cast<bool>(f);
}

bool load_ideal(const std::string& path, Ideal* im) {
  std::ifstream f(path, std::ios::binary);
  char magic[4];
  int32_t hdr[2];
  if (!f.read(magic, 4) || std::memcmp(magic, "FSI1", 4) != 0 || !f.read(reinterpret_cast<char*>(hdr), sizeof hdr))
    return false;
  if (hdr[0] <= 0 || hdr[1] <= 0 || hdr[0] > 8192 || hdr[1] > 8192) return false;
  im->width = hdr[0];
  im->height = hdr[1];
  const size_t n = static_cast<size_t>(hdr[0]) * static_cast<size_t>(hdr[1]);
  im->color.resize(n);
  im->written.resize(n);
  f.read(reinterpret_cast<char*>(im->color.data()), static_cast<std::streamsize>(n * 2));
  f.read(reinterpret_cast<char*>(im->written.data()), static_cast<std::streamsize>(n));
  return static_cast<bool>(f);
}

// One error summary as a JSON object (written by hand: the driver avoids nlohmann/json to
// compile fast, since the sweep builds it once per configuration).
std::string error_summary(const ImageError& e, const std::string& extra = "") {
  double mean = 0, nmse = 0;
  const double maxv[3] = {31, 63, 31};
  for (int c = 0; c < 3; ++c) {
    mean += e.channel[static_cast<size_t>(c)].mean_abs / 3;
    const double r = e.channel[static_cast<size_t>(c)].rmse / maxv[c];
    nmse += r * r / 3;  // MSE / MAX², averaged over channels (the PSNR's argument)
  }
  char b[512];
  std::snprintf(b, sizeof b,
                "{\"pixels\": %lld, \"max_abs\": %d, \"mean_abs\": %.9g, \"share_over1\": %.9g, "
                "\"share_eq1\": %.9g, \"nmse\": %.9g",
                static_cast<long long>(e.pixels_compared), e.max_abs, mean, e.share_over1, e.share_eq1, nmse);
  return std::string(b) + extra + "}";
}

Image8 half(const Image8& src) {
  Image8 d(src.width / 2, src.height / 2);
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x) {
      int s[3] = {0, 0, 0};
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          const Rgb8 c = src.get(2 * x + i, 2 * y + j);
          s[0] += c.r, s[1] += c.g, s[2] += c.b;
        }
      d.set(x, y,
            {static_cast<uint8_t>((s[0] + 2) / 4), static_cast<uint8_t>((s[1] + 2) / 4),
             static_cast<uint8_t>((s[2] + 2) / 4)});
    }
  return d;
}

// Diff image at half size that keeps every error visible: each output pixel shows the
// worst of its 2×2 source pixels.
Image8 half_max(const Image8& diff, const std::vector<int>& err, int w, int h) {
  Image8 d = half(diff);
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x) {
      int worst = -1, wi = 0;
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          const int p = (2 * y + j) * w + 2 * x + i;
          if (2 * x + i < w && 2 * y + j < h && err[static_cast<size_t>(p)] > worst)
            worst = err[static_cast<size_t>(p)], wi = p;
        }
      if (worst > 0) d.set(x, y, diff.get(wi % w, wi / w));
    }
  return d;
}

std::vector<int> worst_channel(const uint16_t* a, const uint16_t* b, size_t n) {
  std::vector<int> e(n);
  for (size_t i = 0; i < n; ++i) {
    const int dr = std::abs(static_cast<int>(r5_of(a[i])) - static_cast<int>(r5_of(b[i])));
    const int dg = std::abs(static_cast<int>(g6_of(a[i])) - static_cast<int>(g6_of(b[i])));
    const int db = std::abs(static_cast<int>(b5_of(a[i])) - static_cast<int>(b5_of(b[i])));
    e[i] = std::max({dr, dg, db});
  }
  return e;
}

struct Args {
  std::vector<std::string> scenes;
  std::string out = "sweep-run", ideal_dir, label;
  bool write_ideal = false;
  Overrides overrides;
};

int run(const Args& a) {
  std::error_code ec;
  fsys::create_directories(a.out, ec);
  if (!a.ideal_dir.empty()) fsys::create_directories(a.ideal_dir, ec);
  std::string result = "{\"label\": \"" + a.label + "\", \"scenes\": [";
  bool first = true;
  std::vector<Image8> rows;
  std::vector<std::string> names;
  for (const std::string& path : a.scenes) {
    SceneD scene;
    std::string err;
    if (!load_scene(path, &scene, &err)) {
      std::fprintf(stderr, "fixshade_sweep_run: %s\n", err.c_str());
      return 2;
    }
    apply(a.overrides, &scene);
    const std::string stem = fsys::path(path).stem().string();
    SceneRun run;
    if (!run_scene(scene, RunOptions{}, &run, &err)) {
      std::fprintf(stderr, "fixshade_sweep_run: %s: %s\n", stem.c_str(), err.c_str());
      return 2;
    }
    const int w = run.fixed.width, h = run.fixed.height;
    const size_t npix = run.fixed.color.size();
    const std::string ideal_path = a.ideal_dir.empty() ? "" : (fsys::path(a.ideal_dir) / (stem + ".ideal")).string();
    Ideal ideal;
    bool have_ideal = false;
    if (a.write_ideal) {
      SceneD phong = scene;
      phong.shading = Shading::kPhong;
      ReferenceFrame rf;
      ReferenceOptions opt;
      opt.perspective_correct = true;
      if (!render_reference(phong, run.fixed.traces, &rf, &err, opt)) {
        std::fprintf(stderr, "fixshade_sweep_run: %s: ideal: %s\n", stem.c_str(), err.c_str());
        return 2;
      }
      ideal.width = w, ideal.height = h, ideal.color = rf.color, ideal.written = rf.written;
      if (!ideal_path.empty() && !save_ideal(ideal_path, ideal)) {
        std::fprintf(stderr, "fixshade_sweep_run: %s: cannot write\n", ideal_path.c_str());
        return 2;
      }
      have_ideal = true;
    } else if (!ideal_path.empty()) {
      have_ideal = load_ideal(ideal_path, &ideal) && ideal.width == w && ideal.height == h;
      if (!have_ideal) {
        std::fprintf(stderr, "fixshade_sweep_run: %s: missing or unreadable (run --write-ideal first)\n",
                     ideal_path.c_str());
        return 2;
      }
    }
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  ", \"max_abs_all\": %d, \"ill_conditioned\": %lld, \"coverage_mismatches\": %lld, "
                  "\"written_mismatches\": %lld",
                  run.error_all.max_abs, static_cast<long long>(run.ill_conditioned_pixels),
                  static_cast<long long>(run.coverage_mismatches), static_cast<long long>(run.written_mismatches));
    std::string s = "{\"scene\": \"" + stem + "\", \"shading\": \"" + shading_name(run.shading) +
                    "\", \"dither\": " + (run.dither ? "true" : "false") +
                    ", \"pixels_covered\": " + std::to_string(run.fixed.total.pixels_covered) +
                    ", \"textured\": " + ((run.features & fixshade::feature::kTexture) != 0 ? "true" : "false") +
                    ", \"same\": " + error_summary(run.error, buf);
    int ideal_max = 0;
    Image8 row;
    const Image8 fixed_img = image_from_rgb565(run.fixed.color, w, h);
    const Image8 ref_img = image_from_rgb565(run.ref.color, w, h);
    const Image8 diff_img = diff_heatmap(run.fixed.color.data(), run.ref.color.data(), run.mismatch.data(), w, h);
    std::vector<Image8> cells = {
        half(fixed_img), half(ref_img),
        half_max(diff_img, worst_channel(run.fixed.color.data(), run.ref.color.data(), npix), w, h)};
    if (have_ideal) {
      std::vector<uint8_t> mask(npix, 0);
      for (size_t p = 0; p < npix; ++p)
        mask[p] = (run.fixed.depth[p] != fixshade::kDepthClear || ideal.written[p] != 0) ? 1 : 0;
      const ImageError ie = compare_rgb565(run.fixed.color.data(), ideal.color.data(), mask.data(), w, h);
      ideal_max = ie.max_abs;
      s += ", \"ideal\": " + error_summary(ie);
      const Image8 idiff = diff_heatmap(run.fixed.color.data(), ideal.color.data(), nullptr, w, h);
      cells.push_back(half(image_from_rgb565(ideal.color, w, h)));
      cells.push_back(half_max(idiff, worst_channel(run.fixed.color.data(), ideal.color.data(), npix), w, h));
    }
    const int pad = 4, cw = w / 2, ch = h / 2;
    row = Image8(static_cast<int>(cells.size()) * (cw + pad) + pad, ch + 2 * pad + 12, {24, 24, 28});
    for (size_t i = 0; i < cells.size(); ++i) blit(row, cells[i], pad + static_cast<int>(i) * (cw + pad), pad);
    const std::string lab = stem + " (" + shading_name(run.shading) + ")  same: max " +
                            std::to_string(run.error.max_abs) + " LSB" +
                            (have_ideal ? "  ideal: max " + std::to_string(ideal_max) + " LSB" : "");
    draw_text(row, pad + 2, ch + pad + 3, lab, {220, 220, 220});
    rows.push_back(std::move(row));
    result += (first ? "\n  " : ",\n  ") + s + "}";
    first = false;
    std::fprintf(stderr, "  %-16s same max %d%s\n", stem.c_str(), run.error.max_abs,
                 have_ideal ? (" | ideal max " + std::to_string(ideal_max)).c_str() : "");
  }
  int sw = 0, sh = 0;
  for (const Image8& r : rows) sw = std::max(sw, r.width), sh += r.height;
  Image8 strip(sw, sh, {24, 24, 28});
  int y = 0;
  for (const Image8& r : rows) blit(strip, r, 0, y), y += r.height;
  std::string err;
  if (!rows.empty() && !write_png((fsys::path(a.out) / "strip.png").string(), strip, &err)) {
    std::fprintf(stderr, "fixshade_sweep_run: %s\n", err.c_str());
    return 2;
  }
  std::ofstream f(fsys::path(a.out) / "result.json");
  f << result << "\n]}\n";
  if (!f) {
    std::fprintf(stderr, "fixshade_sweep_run: cannot write %s/result.json\n", a.out.c_str());
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const char* usage =
        "usage: fixshade_sweep_run [--shading flat|gouraud|phong] [--dither on|off] [--texture-filter "
        "nearest|bilinear]\n"
        "                          [--mipmap off] [--write-ideal] [--ideal DIR]\n"
        "                          [--out DIR] [--label L] SCENE...\n"
        "       fixshade_sweep_run [--shading M] [--dither on|off] --bench SCENE\n";
    Args a;
    std::string bench_scene;
    for (int i = 1; i < argc; ++i) {
      const std::string s = argv[i];
      const bool has_value = i + 1 < argc;
      if (s == "--write-ideal")
        a.write_ideal = true;
      else if (s == "--ideal" && has_value)
        a.ideal_dir = argv[++i];
      else if (s == "--out" && has_value)
        a.out = argv[++i];
      else if (s == "--label" && has_value)
        a.label = argv[++i];
      else if (s == "--bench" && has_value)
        bench_scene = argv[++i];
      else if (s == "--shading" && has_value) {
        const std::string v = argv[++i];
        a.overrides.shading_set = true;
        if (v == "flat")
          a.overrides.shading = Shading::kFlat;
        else if (v == "gouraud")
          a.overrides.shading = Shading::kGouraud;
        else if (v == "phong")
          a.overrides.shading = Shading::kPhong;
        else {
          std::fprintf(stderr, "fixshade_sweep_run: --shading %s: expected flat, gouraud or phong\n%s", v.c_str(),
                       usage);
          return 1;
        }
      } else if (s == "--dither" && has_value) {
        const std::string v = argv[++i];
        if (v != "on" && v != "off") {
          std::fprintf(stderr, "fixshade_sweep_run: --dither %s: expected on or off\n%s", v.c_str(), usage);
          return 1;
        }
        a.overrides.dither = v == "on" ? 1 : 0;
      } else if (s == "--texture-filter" && has_value) {
        const std::string v = argv[++i];
        if (v != "nearest" && v != "bilinear") {
          std::fprintf(stderr, "fixshade_sweep_run: --texture-filter %s: expected nearest or bilinear\n%s", v.c_str(),
                       usage);
          return 1;
        }
        a.overrides.texture_filter =
            static_cast<int>(v == "nearest" ? fixshade::TextureFilter::kNearest : fixshade::TextureFilter::kBilinear);
      } else if (s == "--mipmap" && has_value) {
        const std::string v = argv[++i];
        if (v != "off") {
          std::fprintf(stderr, "fixshade_sweep_run: --mipmap %s: expected off\n%s", v.c_str(), usage);
          return 1;
        }
        a.overrides.no_mipmap = true;
      } else if (!s.empty() && s[0] == '-') {
        std::fprintf(stderr, "fixshade_sweep_run: unknown or incomplete option %s\n%s", s.c_str(), usage);
        return 1;
      } else
        a.scenes.push_back(s);
    }
    if (!bench_scene.empty()) return bench(bench_scene, a.overrides);
    if (a.scenes.empty()) {
      std::fprintf(stderr, "fixshade_sweep_run: no scene given\n%s", usage);
      return 1;
    }
    return run(a);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fixshade_sweep_run: internal error: %s\n", e.what());
    return 2;
  }
}
