// SPDX-License-Identifier: MIT
// tools/gl_conformance/gl_conformance.cpp — fixshade_gl_conformance: fixshade's frames
// against Mesa's software OpenGL (OSMesa, fixed-function pipeline) on the same scene file.
// docs/conformance.md describes the method, the pixels compared and the bound.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "fixed_scene.hpp"
#include "image.hpp"
#include "mesa_render.hpp"
#include "metrics.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"

namespace {

using namespace fixshade::host;
using fixshade::gl::MesaContext;
using fixshade::gl::MesaFormat;
using fixshade::gl::MesaFrame;
namespace fs = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitInput = 2;
constexpr int kExitBound = 3;

const char* kHelp = R"(usage: fixshade_gl_conformance [options] SCENE.json [SCENE.json ...]

Renders each scene with fixshade and with Mesa's software OpenGL (OSMesa, the legacy
fixed-function pipeline: glLight*, glMaterial*, glShadeModel, GL_LIGHT_MODEL_LOCAL_VIEWER,
glOrtho) from the same quantised inputs (FixedScene::snapped), rounds Mesa's 8-bit colour
to RGB565 (round(31*c/255), round(63*c/255): never a tie), and compares the two frames on
interior pixels: pixels whose 3x3 neighbourhood was kept by the same primitive (flat: the
same triangle; Gouraud: the same mesh) in both renderers, leaving out the frame border and
the pixels the double reference marks ill-conditioned (a depth tie, or lighting within
1/1024 of a jump: n.l = 0 with specular, a spot's cone edge). One row per scene x shading
x viewer: pixels covered, interior, left out (edge, ill), per channel max and mean
|fixshade - Mesa| in RGB565 LSBs, the share of interior pixels exactly 1 and more than 1
LSB off, and for scale the same shares of fixshade and of Mesa against the double
reference. docs/conformance.md explains every column.

The scenes must be drawable by GL 1.x as fixshade draws them: orthographic camera,
Blinn-Phong specular, no dithering, shininess <= 128 (the tool says which key is not).

Options:
  --shading MODE     flat, gouraud or both (default both; GL has no Phong shading)
  --viewer MODE      infinite, local, both (default) or scene (the scene file's own)
  --bound N          the bound held on interior pixels, in LSBs (default 1)
  --min-interior F   --check also fails a run whose interior pixels are fewer than
                     F x the covered pixels (default 0.25), so the bound is never held
                     on a handful of pixels
  --mesa-format F    rgba8 (default: OSMESA_RGBA, 8 bits per channel, as GL programs
                     render; rounded to RGB565 here) or rgb565 (OSMESA_RGB_565: Mesa rounds
                     to RGB565 itself, no double rounding)
  --driver NAME      Mesa's gallium driver: llvmpipe (default; LLVM-compiled) or softpipe
                     (Mesa's reference driver); sets GALLIUM_DRIVER for this process
  --check            exit with status 3 when a run breaks the bound or --min-interior
  --out DIR          also write per run NAME_SHADING_VIEWER_fixed.png, _mesa.png (Mesa's
                     frame after rounding to RGB565) and _diff.png (worst channel: dimmed
                     0, blue 1, cyan 2, green 3, yellow 4-7, red >= 8; magenta: left out)
  --worst            under each row, the interior pixel with the largest error: its
                     position and the RGB565 values of fixshade, Mesa (and Mesa's 8-bit
                     value) and the double reference
  --markdown         print the table as Markdown (docs/conformance.md is made with it)
  --help             this text

Exit status: 0 success; 1 bad command line; 2 a scene could not be loaded, is not
drawable by GL, or a renderer failed; 3 --check found the bound broken.
)";

enum class ViewerChoice { kScene, kInfinite, kLocal, kBoth };

struct Args {
  std::vector<std::string> scenes;
  std::vector<Shading> shadings{Shading::kFlat, Shading::kGouraud};
  ViewerChoice viewer = ViewerChoice::kBoth;
  int bound = 1;
  double min_interior = 0.25;
  bool check = false, markdown = false, worst = false;
  MesaFormat format = MesaFormat::kRgba8;
  std::string driver = "llvmpipe";
  std::string out;
};

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "fixshade_gl_conformance: %s (see --help)\n", msg.c_str());
  return kExitUsage;
}

// Returns -1 when parsing succeeded, else the exit code.
int parse_args(int argc, char** argv, Args* a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&](std::string* v) {
      if (i + 1 >= argc) return false;
      *v = argv[++i];
      return true;
    };
    std::string v;
    if (s == "--help" || s == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (s == "--shading") {
      if (!value(&v)) return usage_error("--shading needs flat, gouraud or both");
      if (v == "flat")
        a->shadings = {Shading::kFlat};
      else if (v == "gouraud")
        a->shadings = {Shading::kGouraud};
      else if (v == "both")
        a->shadings = {Shading::kFlat, Shading::kGouraud};
      else
        return usage_error("--shading takes flat, gouraud or both (GL fixed function has no Phong shading)");
    } else if (s == "--viewer") {
      if (!value(&v)) return usage_error("--viewer needs infinite, local, both or scene");
      if (v == "infinite")
        a->viewer = ViewerChoice::kInfinite;
      else if (v == "local")
        a->viewer = ViewerChoice::kLocal;
      else if (v == "both")
        a->viewer = ViewerChoice::kBoth;
      else if (v == "scene")
        a->viewer = ViewerChoice::kScene;
      else
        return usage_error("--viewer takes infinite, local, both or scene");
    } else if (s == "--bound") {
      if (!value(&v)) return usage_error("--bound needs a number of LSBs");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || n < 0 || n > 63) return usage_error("--bound takes 0..63");
      a->bound = static_cast<int>(n);
    } else if (s == "--min-interior") {
      if (!value(&v)) return usage_error("--min-interior needs a share in [0, 1]");
      char* end = nullptr;
      const double f = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(f >= 0 && f <= 1)) return usage_error("--min-interior takes [0, 1]");
      a->min_interior = f;
    } else if (s == "--check") {
      a->check = true;
    } else if (s == "--mesa-format") {
      if (!value(&v) || (v != "rgba8" && v != "rgb565")) return usage_error("--mesa-format takes rgba8 or rgb565");
      a->format = v == "rgba8" ? MesaFormat::kRgba8 : MesaFormat::kRgb565;
    } else if (s == "--driver") {
      if (!value(&v) || (v != "llvmpipe" && v != "softpipe")) return usage_error("--driver takes llvmpipe or softpipe");
      a->driver = v;
    } else if (s == "--worst") {
      a->worst = true;
    } else if (s == "--markdown") {
      a->markdown = true;
    } else if (s == "--out") {
      if (!value(&a->out)) return usage_error("--out needs a directory");
    } else if (!s.empty() && s[0] == '-') {
      return usage_error("unknown option " + s);
    } else {
      a->scenes.push_back(s);
    }
  }
  if (a->scenes.empty()) return usage_error("no scene file given");
  return -1;
}

// --- fixshade's triangle-index frame ---

// The scene with every triangle as a mesh of its own, unlit, emitting its scene-wide index
// + 1 as an exact RGB565 colour (r5·2^11 + g6·2^5 + b5), flat: rendered by fixshade, the
// frame tells which triangle the depth test kept at each pixel. Positions, normals, model
// matrices, camera and culling are the scene's, so every vertex quantises and projects to
// the same snapped position and depth as in the shaded render (the caller checks the depth
// buffers agree).
SceneD triangle_index_scene(const SceneD& s) {
  SceneD t = s;
  t.lights.clear();
  t.global_ambient = {};
  t.shading = Shading::kFlat;
  t.dither = false;
  t.meshes.clear();
  uint32_t id = 1;
  for (const MeshD& m : s.meshes) {
    for (size_t k = 0; k + 2 < m.indices.size(); k += 3, ++id) {
      MeshD one;
      one.name = m.name + " triangle " + std::to_string(k / 3);
      one.model = m.model;
      for (size_t j = 0; j < 3; ++j) {
        one.positions.push_back(m.positions[m.indices[k + j]]);
        if (!m.normals.empty()) one.normals.push_back(m.normals[m.indices[k + j]]);
        one.indices.push_back(static_cast<uint32_t>(j));
      }
      one.material = MaterialD{};
      one.material.ambient = one.material.diffuse = one.material.specular = V3{};
      one.material.emission = {static_cast<double>((id >> 11) & 31u) / 31.0,
                               static_cast<double>((id >> 5) & 63u) / 63.0, static_cast<double>(id & 31u) / 31.0};
      t.meshes.push_back(std::move(one));
    }
  }
  return t;
}

// --- one comparison ---

struct Shares {
  int max = 0;
  double eq1 = 0, over1 = 0;
};

struct Row {
  std::string scene;
  Shading shading = Shading::kGouraud;
  bool local_viewer = false;
  int64_t covered = 0, interior = 0, edge = 0, ill = 0;
  ImageError vs_mesa;  // fixshade − Mesa on interior pixels
  Shares fixed_vs_ref, mesa_vs_ref;
  bool ok = true;
  std::string why;
  // The interior pixel with the largest error (first in row order): where, and the values.
  int worst_x = -1, worst_y = -1;
  uint16_t worst_fixed = 0, worst_mesa = 0, worst_ref = 0;
  uint8_t worst_mesa8[3] = {0, 0, 0};
};

const char* viewer_name(bool local) {
  return local ? "local" : "infinite";
}

Shares shares(const ImageError& e) {
  return {e.max_abs, e.share_eq1, e.share_over1};
}

bool compare_scene(const Args& a, MesaContext& ctx, const SceneD& scene, const std::string& stem, Row* row,
                   std::string* error) {
  row->scene = stem;
  row->shading = scene.shading;
  row->local_viewer = scene.local_viewer;

  // fixshade, and the double reference for its ill-conditioning map and for scale.
  SceneRun run;
  RunOptions ro;
  if (!run_scene(scene, ro, &run, error)) return false;
  FixedScene fixed_scene;
  if (!make_fixed_scene(scene, &fixed_scene, error)) return false;

  // fixshade's triangle indices.
  const SceneD id_scene = triangle_index_scene(scene);
  FixedScene id_fixed;
  if (!make_fixed_scene(id_scene, &id_fixed, error)) return false;
  FixedFrame ids;
  HostRenderOptions ho;
  ho.trace = false;
  ho.coverage = false;
  if (!render_fixed(id_fixed, ho, &ids, error)) return false;
  if (ids.depth != run.fixed.depth) {
    *error = scene.source_path + ": fixshade's triangle-index render kept other depths than its shaded render";
    return false;
  }

  // Mesa.
  MesaFrame mesa;
  if (!fixshade::gl::render_mesa(ctx, fixed_scene.snapped, &mesa, error)) return false;

  const int w = scene.width, h = scene.height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  // Scene-wide triangle index t (1-based, 0: background) → mesh and its three vertex indices.
  struct Tri {
    uint32_t mesh = 0;
    uint32_t v[3] = {0, 0, 0};
  };
  std::vector<Tri> tri(1);
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    for (size_t k = 0; k + 2 < scene.meshes[m].indices.size(); k += 3)
      tri.push_back({static_cast<uint32_t>(m + 1),
                     {scene.meshes[m].indices[k], scene.meshes[m].indices[k + 1], scene.meshes[m].indices[k + 2]}});
  const uint32_t triangles = static_cast<uint32_t>(tri.size() - 1);
  std::vector<uint32_t> tri_fixed(n);
  const std::vector<uint16_t>& mesa565 = mesa.rgb565;
  for (size_t p = 0; p < n; ++p) {
    tri_fixed[p] = ids.depth[p] == fixshade::kDepthClear ? 0u : ids.color[p];
    if (tri_fixed[p] > triangles) {
      *error = scene.source_path + ": fixshade's triangle-index render wrote an index beyond the scene's triangles";
      return false;
    }
  }
  const std::vector<uint32_t>& tri_mesa = mesa.triangle;
  // Whether triangle t joins the centre triangle c without a jump of colour: flat, only c
  // itself; Gouraud, a triangle of the same mesh sharing vertex v of c (same index, so the
  // same position, normal and lit colour on both sides of every shared edge).
  const bool flat = scene.shading == Shading::kFlat;
  const auto joins = [&](uint32_t t, uint32_t c, uint32_t v) {
    if (t == c) return true;
    if (flat || t == 0 || tri[t].mesh != tri[c].mesh) return false;
    return tri[t].v[0] == v || tri[t].v[1] == v || tri[t].v[2] == v;
  };

  std::vector<uint8_t> interior(n, 0), left_out(n, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t p = static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x);
      const uint32_t c = tri_fixed[p];
      if (c == 0 && tri_mesa[p] == 0) continue;  // background in both
      ++row->covered;
      bool same = false;
      if (c != 0 && x > 0 && y > 0 && x + 1 < w && y + 1 < h) {
        // Flat: one pass with v unused. Gouraud: some vertex of c shared by all 18.
        for (int vi = 0; vi < (flat ? 1 : 3) && !same; ++vi) {
          const uint32_t v = tri[c].v[vi];
          bool all = true;
          for (int dy = -1; dy <= 1 && all; ++dy)
            for (int dx = -1; dx <= 1 && all; ++dx) {
              const size_t q = static_cast<size_t>(y + dy) * static_cast<size_t>(w) + static_cast<size_t>(x + dx);
              all = joins(tri_fixed[q], c, v) && joins(tri_mesa[q], c, v);
            }
          same = all;
        }
      }
      if (!same) {
        ++row->edge;
        left_out[p] = 1;
      } else if (run.ref.ill_conditioned[p] != 0) {
        ++row->ill;
        left_out[p] = 1;
      } else {
        ++row->interior;
        interior[p] = 1;
      }
    }

  int worst = -1;
  for (size_t p = 0; p < n; ++p) {
    if (!interior[p]) continue;
    const uint16_t f = run.fixed.color[p], m = mesa565[p];
    const int e = std::max({std::abs(int(r5_of(f)) - int(r5_of(m))), std::abs(int(g6_of(f)) - int(g6_of(m))),
                            std::abs(int(b5_of(f)) - int(b5_of(m)))});
    if (e > worst) {
      worst = e;
      row->worst_x = static_cast<int>(p % static_cast<size_t>(w));
      row->worst_y = static_cast<int>(p / static_cast<size_t>(w));
      row->worst_fixed = f;
      row->worst_mesa = m;
      row->worst_ref = run.ref.color[p];
      for (size_t c = 0; c < 3 && !mesa.rgb8.empty(); ++c) row->worst_mesa8[c] = mesa.rgb8[3 * p + c];
    }
  }
  row->vs_mesa = compare_rgb565(run.fixed.color.data(), mesa565.data(), interior.data(), w, h);
  row->fixed_vs_ref = shares(compare_rgb565(run.fixed.color.data(), run.ref.color.data(), interior.data(), w, h));
  row->mesa_vs_ref = shares(compare_rgb565(mesa565.data(), run.ref.color.data(), interior.data(), w, h));
  if (row->vs_mesa.max_abs > a.bound) {
    row->ok = false;
    row->why = "max " + std::to_string(row->vs_mesa.max_abs) + " LSB > " + std::to_string(a.bound);
  } else if (static_cast<double>(row->interior) < a.min_interior * static_cast<double>(row->covered)) {
    row->ok = false;
    row->why = "interior " + std::to_string(row->interior) + " < " + std::to_string(a.min_interior) + " x covered";
  }

  if (!a.out.empty()) {
    const std::string base =
        (fs::path(a.out) / (stem + "_" + shading_name(scene.shading) + "_" + viewer_name(scene.local_viewer))).string();
    if (!write_png(base + "_fixed.png", image_from_rgb565(run.fixed.color, w, h), error) ||
        !write_png(base + "_mesa.png", image_from_rgb565(mesa565, w, h), error) ||
        !write_png(base + "_diff.png", diff_heatmap(run.fixed.color.data(), mesa565.data(), left_out.data(), w, h),
                   error))
      return false;
  }
  return true;
}

// --- the table ---

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string per_channel_max(const ImageError& e) {
  return std::to_string(e.channel[0].max_abs) + "/" + std::to_string(e.channel[1].max_abs) + "/" +
         std::to_string(e.channel[2].max_abs);
}
std::string per_channel_mean(const ImageError& e) {
  return fmt("%.3f", e.channel[0].mean_abs) + "/" + fmt("%.3f", e.channel[1].mean_abs) + "/" +
         fmt("%.3f", e.channel[2].mean_abs);
}
std::string pct(double share) {
  return fmt("%.3f", 100 * share);
}
std::string share_of(int64_t part, int64_t whole) {
  return whole > 0 ? fmt("%.1f", 100.0 * static_cast<double>(part) / static_cast<double>(whole)) : std::string("-");
}

struct Column {
  const char* head;
  int width;  // text table; negative: left-aligned
};
const Column kColumns[] = {{"scene", -18},      {"shading", -7},    {"viewer", -8},     {"covered", 7},
                           {"interior", 8},     {"int%", 5},        {"edge", 6},        {"ill", 5},
                           {"max rgb", -7},     {"mean rgb", -17},  {"=1LSB%", 7},      {">1LSB%", 7},
                           {"fix-ref =1%", 11}, {"GL-ref =1%", 10}, {"GL-ref max", 10}, {"check", -5}};

std::vector<std::string> cells(const Row& r) {
  return {r.scene,
          shading_name(r.shading),
          viewer_name(r.local_viewer),
          std::to_string(r.covered),
          std::to_string(r.interior),
          share_of(r.interior, r.covered),
          std::to_string(r.edge),
          std::to_string(r.ill),
          per_channel_max(r.vs_mesa),
          per_channel_mean(r.vs_mesa),
          pct(r.vs_mesa.share_eq1),
          pct(r.vs_mesa.share_over1),
          pct(r.fixed_vs_ref.eq1),
          pct(r.mesa_vs_ref.eq1),
          std::to_string(r.mesa_vs_ref.max),
          r.ok ? std::string("ok") : "FAIL: " + r.why};
}

void print_text_line(const std::vector<std::string>& c) {
  std::string line;
  for (size_t i = 0; i < c.size(); ++i) {
    const int wd = kColumns[i].width;
    const size_t width = static_cast<size_t>(std::abs(wd));
    std::string cell = c[i];
    if (cell.size() < width)
      cell = wd < 0 ? cell + std::string(width - cell.size(), ' ') : std::string(width - cell.size(), ' ') + cell;
    line += (i ? " " : "") + cell;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  std::printf("%s\n", line.c_str());
}

void print_header(bool markdown) {
  std::vector<std::string> h;
  for (const Column& c : kColumns) h.push_back(c.head);
  if (!markdown) {
    print_text_line(h);
    return;
  }
  std::string line = "|", rule = "|";
  for (const std::string& s : h) {
    line += " " + s + " |";
    rule += "---|";
  }
  std::printf("%s\n%s\n", line.c_str(), rule.c_str());
}

void print_row(const Row& r, bool markdown) {
  const std::vector<std::string> c = cells(r);
  if (!markdown) {
    print_text_line(c);
    return;
  }
  std::string line = "|";
  for (const std::string& s : c) line += " " + s + " |";
  std::printf("%s\n", line.c_str());
}

int run(int argc, char** argv) {
  Args a;
  const int pa = parse_args(argc, argv, &a);
  if (pa >= 0) return pa;
  if (!a.out.empty()) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec) {
      std::fprintf(stderr, "fixshade_gl_conformance: %s: cannot create directory: %s\n", a.out.c_str(),
                   ec.message().c_str());
      return kExitInput;
    }
  }
  // OSMesa picks its gallium driver from the environment when the first context is made.
  if (setenv("GALLIUM_DRIVER", a.driver.c_str(), 1) != 0) {
    std::fprintf(stderr, "fixshade_gl_conformance: cannot set GALLIUM_DRIVER\n");
    return kExitInput;
  }
  MesaContext ctx;
  std::vector<Row> rows;
  bool header = false;
  for (const std::string& path : a.scenes) {
    SceneD scene;
    std::string err;
    if (!load_scene(path, &scene, &err)) {
      std::fprintf(stderr, "fixshade_gl_conformance: %s\n", err.c_str());
      return kExitInput;
    }
    const std::string stem = fs::path(path).stem().string();
    std::vector<bool> viewers;
    switch (a.viewer) {
      case ViewerChoice::kScene:
        viewers = {scene.local_viewer};
        break;
      case ViewerChoice::kInfinite:
        viewers = {false};
        break;
      case ViewerChoice::kLocal:
        viewers = {true};
        break;
      case ViewerChoice::kBoth:
        viewers = {false, true};
        break;
    }
    for (Shading sh : a.shadings)
      for (bool local : viewers) {
        SceneD s = scene;
        s.shading = sh;
        s.local_viewer = local;
        const std::string why = fixshade::gl::gl_incompatibility(s);
        if (!why.empty()) {
          std::fprintf(stderr, "fixshade_gl_conformance: %s: not drawable by GL 1.x as fixshade draws it: %s\n",
                       path.c_str(), why.c_str());
          return kExitInput;
        }
        if (ctx.width() != s.width || ctx.height() != s.height) {
          if (!ctx.open(s.width, s.height, a.format, &err)) {
            std::fprintf(stderr, "fixshade_gl_conformance: %s\n", err.c_str());
            return kExitInput;
          }
        }
        if (ctx.renderer().rfind(a.driver, 0) != 0) {
          std::fprintf(stderr, "fixshade_gl_conformance: asked for Mesa's %s, got %s\n", a.driver.c_str(),
                       ctx.renderer().c_str());
          return kExitInput;
        }
        if (!header) {
          std::printf("Mesa: %s; %s%s\n", ctx.renderer().c_str(),
                      a.format == MesaFormat::kRgba8
                          ? "OSMesa RGBA, 8 bits per channel, compared after rounding to RGB565"
                          : "OSMesa RGB565 (Mesa converts to RGB565 itself)",
                      a.markdown ? "\n" : "");
          print_header(a.markdown);
          header = true;
        }
        Row row;
        if (!compare_scene(a, ctx, s, stem, &row, &err)) {
          std::fprintf(stderr, "fixshade_gl_conformance: %s\n", err.c_str());
          return kExitInput;
        }
        print_row(row, a.markdown);
        if (a.worst && row.worst_x >= 0) {
          const auto rgb = [](uint16_t c) {
            return std::to_string(r5_of(c)) + "/" + std::to_string(g6_of(c)) + "/" + std::to_string(b5_of(c));
          };
          std::string mesa8;
          if (a.format == MesaFormat::kRgba8)
            mesa8 = " (8-bit " + std::to_string(row.worst_mesa8[0]) + "/" + std::to_string(row.worst_mesa8[1]) + "/" +
                    std::to_string(row.worst_mesa8[2]) + ")";
          std::printf("  worst at (%d, %d): fixshade %s, Mesa %s%s, reference %s\n", row.worst_x, row.worst_y,
                      rgb(row.worst_fixed).c_str(), rgb(row.worst_mesa).c_str(), mesa8.c_str(),
                      rgb(row.worst_ref).c_str());
        }
        std::fflush(stdout);
        rows.push_back(std::move(row));
      }
  }
  int64_t interior = 0, eq1 = 0;
  int worst = 0;
  bool all_ok = true;
  for (const Row& r : rows) {
    interior += r.interior;
    eq1 += std::llround(r.vs_mesa.share_eq1 * static_cast<double>(r.interior));
    worst = std::max(worst, r.vs_mesa.max_abs);
    all_ok = all_ok && r.ok;
  }
  std::printf(
      "%sbound: |fixshade - Mesa| <= %d LSB per channel on interior pixels: %s (%zu runs, %lld interior "
      "pixels, max %d LSB, %s %% exactly 1 LSB)\n",
      a.markdown ? "\n" : "", a.bound, all_ok ? "held" : "BROKEN", rows.size(), static_cast<long long>(interior), worst,
      share_of(eq1, interior).c_str());
  if (a.check && !all_ok) return kExitBound;
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fixshade_gl_conformance: internal error: %s\n", e.what());
    return kExitInput;
  }
}
