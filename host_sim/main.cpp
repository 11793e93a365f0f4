// SPDX-License-Identifier: MIT
// host_sim/main.cpp — fixshade_sim: render scenes with the fixed-point library and the
// double reference, write PNGs and JSON reports, print the error table.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <new>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "html_report.hpp"
#include "image.hpp"
#include "metrics.hpp"
#include "render_host.hpp"
#include "scene_load.hpp"

namespace {

using namespace fixshade::host;
namespace fs = std::filesystem;

constexpr int kExitOk = 0;
constexpr int kExitUsage = 1;
constexpr int kExitInput = 2;
constexpr int kExitBounds = 3;

#ifndef FIXSHADE_VERSION
#error "FIXSHADE_VERSION (the CMake project version) must be defined"
#endif
constexpr const char* kVersion = FIXSHADE_VERSION;

// A run is "long" (progress lines on stderr) when it may rasterise this many fragments, or
// pass over the frame this many times width x height in all (WorkEstimate).
constexpr uint64_t kLongFragments = uint64_t{1} << 24;
constexpr uint64_t kLongPixelDraws = uint64_t{1} << 26;

const char* kHelp = R"(usage: fixshade_sim [options] SCENE [SCENE ...]

SCENE is a JSON scene file (docs/scene-format.md) or a Wavefront OBJ file (name ending in
.obj), which is framed by a default camera and a directional headlight.

Renders each scene with the fixed-point library and with the double-precision reference
of the same algorithm, writes the images and a JSON report per run, and prints one table
row per run (scene x shading mode): per channel the max and mean absolute error in native
RGB565 LSBs, the share of pixels more than / exactly 1 LSB off, PSNR (565 and 8-bit),
coverage mismatches, overdraw pixels, and the ill-conditioned pixels (depth ties and
lighting discontinuities, left out of the bounds; "max ill" is the max error over all
pixels including them). docs/report-format.md defines every figure.

Files written to DIR (per run; NAME = the scene file's stem, plus _MODE when --shading is
given; two scenes with the same stem are refused, since their files would overwrite each
other):
  NAME_fixed.png     the library's RGB565 frame (8-bit by bit replication)
  NAME_ref.png       the reference's RGB565 frame (same dither setting)
  NAME_diff.png      worst-channel error per pixel: 0 = reference dimmed, 1 LSB blue,
                     2 cyan, 3 green, 4-7 yellow, >= 8 red; coverage mismatch magenta
  NAME_overdraw.png  with --overdraw: per pixel the largest per-mesh coverage count,
                     0 black, 1 grey, 2 yellow, >= 3 red
  NAME.json          the report (docs/report-format.md)

Options:
  --out DIR              output directory (default: out); created if missing
  --shading MODE         flat, gouraud, phong, or all (one run per mode); default: the
                         mode each scene file names
  --dither on|off        override the scenes' dither setting
  --report FILE.json     also write every run's report into FILE.json ({"runs": [...]})
  --overdraw             also write NAME_overdraw.png
  --no-reference         render with the library only: no reference, no error metrics
  --no-images            write no PNGs (reports and table only)
  --library-matrices     the reference uses the library's rounded view and projection
                         matrices (decoded exactly) instead of its own double ones
  --check                exit with status 3 if any run exceeds the error bounds: max error
                         > 1 LSB (flat, Gouraud), > 2 LSB (Phong) or > 3 LSB (a textured
                         draw) in any channel, any coverage mismatch, or any pixel written
                         by only one renderer
  --features             under each row, the features the library's draws used and the
                         lighting features the double reference evaluated, with whether it
                         formed normals and positions at all (the report's "features" and
                         "reference_features")
  --html FILE            write an HTML report: a sortable summary table, then per run
                         fixed | reference | diff with zoom and flicker (image paths
                         relative to FILE's directory)
  --contact-sheet FILE   write one PNG of all runs' fixed frames, one row per scene and
                         one column per shading mode, labelled
  --sheet-columns N      contact-sheet columns (default: the number of shading modes
                         given, or 1 without --shading)
  --sheet-downscale N    shrink each contact-sheet cell by N (box filter; default 1)
  --max-triangles N      work budget: triangles per run (default 1048576)
  --max-pixel-draws N    work budget: width x height x draws per run (default 268435456)
  --max-fragments N      work budget: pixels of the triangles' screen bounding boxes, summed,
                         per run (default 268435456); every budget is checked for every scene
                         before anything is rendered (docs/scene-format.md, "Work budget")
  --progress             a progress line on stderr before and after every run (default: only
                         for runs estimated at 2^24 fragments or 2^26 pixel-draws or more)
  --quiet                print nothing but errors (no table, no progress)
  --version              the fixshade version, and exit
  --help                 this text

Exit status: 0 success; 1 bad command line; 2 a scene could not be loaded or rendered
(the message names the file and line); 3 --check found a bound violated.
)";

struct Args {
  std::vector<std::string> scenes;
  WorkBudget budget;
  bool progress = false;
  std::string out = "out";
  std::vector<Shading> modes;  // empty: the scene's own
  int dither = -1;             // -1 scene, 0 off, 1 on
  std::string report, html, sheet;
  int sheet_downscale = 1;
  int sheet_columns = 0;  // 0: the number of modes
  bool overdraw = false, reference = true, images = true, library_matrices = false, check = false, quiet = false;
  bool features = false;
};

bool parse_mode(const std::string& s, std::vector<Shading>* m) {
  if (s == "flat")
    *m = {Shading::kFlat};
  else if (s == "gouraud")
    *m = {Shading::kGouraud};
  else if (s == "phong")
    *m = {Shading::kPhong};
  else if (s == "all")
    *m = {Shading::kFlat, Shading::kGouraud, Shading::kPhong};
  else
    return false;
  return true;
}

int usage_error(const std::string& msg) {
  std::fprintf(stderr, "fixshade_sim: %s (see --help)\n", msg.c_str());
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
    auto count = [&](uint64_t* out) {
      std::string n;
      if (!value(&n)) return false;
      char* end = nullptr;
      const unsigned long long got = std::strtoull(n.c_str(), &end, 10);
      if (n.empty() || n[0] == '-' || end == n.c_str() || *end != '\0' || got == 0) return false;
      *out = got;
      return true;
    };
    if (s == "--help" || s == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    } else if (s == "--version") {
      std::printf("fixshade_sim (fixshade %s)\n", kVersion);
      return kExitOk;
    } else if (s == "--max-triangles") {
      if (!count(&a->budget.triangles)) return usage_error("--max-triangles takes a positive integer");
    } else if (s == "--max-pixel-draws") {
      if (!count(&a->budget.pixel_draws)) return usage_error("--max-pixel-draws takes a positive integer");
    } else if (s == "--max-fragments") {
      if (!count(&a->budget.fragments)) return usage_error("--max-fragments takes a positive integer");
    } else if (s == "--progress") {
      a->progress = true;
    } else if (s == "--out") {
      if (!value(&a->out)) return usage_error("--out needs a directory");
    } else if (s == "--shading") {
      if (!value(&v) || !parse_mode(v, &a->modes)) return usage_error("--shading takes flat, gouraud, phong or all");
    } else if (s == "--dither") {
      if (!value(&v) || (v != "on" && v != "off")) return usage_error("--dither takes on or off");
      a->dither = v == "on" ? 1 : 0;
    } else if (s == "--report") {
      if (!value(&a->report)) return usage_error("--report needs a file name");
    } else if (s == "--html") {
      if (!value(&a->html)) return usage_error("--html needs a file name");
    } else if (s == "--contact-sheet") {
      if (!value(&a->sheet)) return usage_error("--contact-sheet needs a file name");
    } else if (s == "--sheet-downscale") {
      if (!value(&v)) return usage_error("--sheet-downscale needs a number");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || n < 1 || n > 16) return usage_error("--sheet-downscale takes 1..16");
      a->sheet_downscale = static_cast<int>(n);
    } else if (s == "--sheet-columns") {
      if (!value(&v)) return usage_error("--sheet-columns needs a number");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || n < 1 || n > 64) return usage_error("--sheet-columns takes 1..64");
      a->sheet_columns = static_cast<int>(n);
    } else if (s == "--overdraw") {
      a->overdraw = true;
    } else if (s == "--no-reference") {
      a->reference = false;
    } else if (s == "--no-images") {
      a->images = false;
    } else if (s == "--library-matrices") {
      a->library_matrices = true;
    } else if (s == "--check") {
      a->check = true;
    } else if (s == "--features") {
      a->features = true;
    } else if (s == "--quiet" || s == "-q") {
      a->quiet = true;
    } else if (!s.empty() && s[0] == '-') {
      return usage_error("unknown option " + s);
    } else {
      a->scenes.push_back(s);
    }
  }
  if (a->scenes.empty()) return usage_error("no scene file given");
  if (a->check && !a->reference) return usage_error("--check needs the reference (drop --no-reference)");
  return -1;
}

struct RunRecord {
  std::string label;  // NAME[_MODE]
  std::string stem;
  SceneRun run;
  nlohmann::json report;
  bool ok = true;
  std::string why;
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string db(double v) {
  return std::isfinite(v) ? fmt("%.1f", v) : std::string("inf");
}

void print_header() {
  std::printf("%-18s %-7s %-8s %-17s %7s %7s %7s %6s %5s %8s %6s %-7s %s\n", "scene", "mode", "max rgb", "mean rgb",
              ">1LSB%", "=1LSB%", "PSNR565", "PSNR8", "cov≠", "overdraw", "ill", "max ill", "check");
}

void print_row(const RunRecord& r, const Args& a) {
  const SceneRun& run = r.run;
  if (!run.has_reference) {
    std::printf("%-18s %-7s %-8s %-17s %7s %7s %7s %6s %5s %8lld %6s %-7s %s\n", r.stem.c_str(),
                shading_name(run.shading), "-", "-", "-", "-", "-", "-", "-",
                static_cast<long long>(run.fixed.overdraw_total), "-", "-", "-");
    return;
  }
  const ImageError& e = run.error;
  auto max3 = [](const ImageError& x) {
    return std::to_string(x.channel[0].max_abs) + "/" + std::to_string(x.channel[1].max_abs) + "/" +
           std::to_string(x.channel[2].max_abs);
  };
  const std::string mean = fmt("%.3f", e.channel[0].mean_abs) + "/" + fmt("%.3f", e.channel[1].mean_abs) + "/" +
                           fmt("%.3f", e.channel[2].mean_abs);
  const std::string verdict = r.ok ? std::string("ok") : (a.check ? "FAIL: " : "over: ") + r.why;
  std::printf("%-18s %-7s %-8s %-17s %7.3f %7.3f %7s %6s %5lld %8lld %6lld %-7s %s\n", r.stem.c_str(),
              shading_name(run.shading), max3(e).c_str(), mean.c_str(), 100 * e.share_over1, 100 * e.share_eq1,
              db(e.psnr_native_db).c_str(), db(e.psnr_8bit_db).c_str(), static_cast<long long>(run.coverage_mismatches),
              static_cast<long long>(run.fixed.overdraw_total), static_cast<long long>(run.ill_conditioned_pixels),
              run.ill_conditioned_pixels ? max3(run.error_all).c_str() : "-", verdict.c_str());
}

bool write_text(const std::string& path, const std::string& text, std::string* error) {
  std::ofstream f(path, std::ios::binary);
  if (f) f << text;
  if (!f) {
    *error = path + ": cannot write";
    return false;
  }
  return true;
}

Image8 downscale(const Image8& src, int n) {
  if (n <= 1) return src;
  Image8 d(src.width / n, src.height / n);
  for (int y = 0; y < d.height; ++y)
    for (int x = 0; x < d.width; ++x) {
      int s[3] = {0, 0, 0};
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const Rgb8 c = src.get(x * n + i, y * n + j);
          s[0] += c.r;
          s[1] += c.g;
          s[2] += c.b;
        }
      const int nn = n * n;
      d.set(x, y,
            {static_cast<uint8_t>((s[0] + nn / 2) / nn), static_cast<uint8_t>((s[1] + nn / 2) / nn),
             static_cast<uint8_t>((s[2] + nn / 2) / nn)});
    }
  return d;
}

bool write_contact_sheet(const Args& a, const std::vector<RunRecord>& runs, size_t modes_per_scene,
                         std::string* error) {
  if (runs.empty()) return true;
  const size_t cols = std::max<size_t>(1, modes_per_scene);
  const size_t rows = (runs.size() + cols - 1) / cols;
  int cw = 1, ch = 1;
  std::vector<Image8> cells;
  for (const RunRecord& r : runs) {
    cells.push_back(
        downscale(image_from_rgb565(r.run.fixed.color, r.run.fixed.width, r.run.fixed.height), a.sheet_downscale));
    cw = std::max(cw, cells.back().width);
    ch = std::max(ch, cells.back().height);
  }
  const int pad = 6, label = 14;
  const int w = static_cast<int>(cols) * (cw + pad) + pad;
  const int h = static_cast<int>(rows) * (ch + label + pad) + pad;
  Image8 sheet(w, h, {24, 24, 28});
  for (size_t i = 0; i < runs.size(); ++i) {
    const int x = pad + static_cast<int>(i % cols) * (cw + pad);
    const int y = pad + static_cast<int>(i / cols) * (ch + label + pad);
    blit(sheet, cells[i], x, y);
    draw_text(sheet, x + 2, y + ch + 3, runs[i].stem + "  " + shading_name(runs[i].run.shading), {220, 220, 220});
  }
  std::error_code ec;
  const fs::path parent = fs::path(a.sheet).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  return write_png(a.sheet, sheet, error);
}

bool write_html(const Args& a, const std::vector<RunRecord>& runs, std::string* error) {
  std::error_code ec;
  const fs::path page = fs::absolute(a.html, ec);
  const fs::path outdir = fs::absolute(a.out, ec);
  fs::path rel = outdir.lexically_relative(page.parent_path());
  HtmlOptions o;
  o.image_dir = rel.empty() ? "." : rel.generic_string();
  o.images = a.images;
  o.overdraw = a.overdraw;
  o.check = a.check;
  std::vector<HtmlRun> page_runs;
  for (const RunRecord& r : runs) page_runs.push_back({r.label, r.stem, &r.run, &r.report, r.ok, r.why});
  return write_html_report(a.html, page_runs, o, error);
}

template <typename V>
void release(V& v) {
  V().swap(v);
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

bool is_obj_file(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext == ".obj";
}

struct LoadedScene {
  SceneD scene;
  WorkEstimate work;
  std::string stem;
};

int run(int argc, char** argv) {
  Args a;
  const int pa = parse_args(argc, argv, &a);
  if (pa >= 0) return pa;
  const auto started = std::chrono::steady_clock::now();
  const std::string started_date = utc_now();
  // Outputs are named after the scene file's stem: two scenes with one stem would write the
  // same files, so they are refused before anything is written.
  std::map<std::string, std::string> by_stem;
  for (const std::string& path : a.scenes) {
    const std::string stem = fs::path(path).stem().string();
    const auto [it, fresh] = by_stem.emplace(stem, path);
    if (!fresh) {
      std::fprintf(stderr,
                   "fixshade_sim: %s and %s have the same file stem '%s', so both would write %s/%s.json and "
                   "its images: rename one, or render them in separate invocations with different --out\n",
                   it->second.c_str(), path.c_str(), stem.c_str(), a.out.c_str(), stem.c_str());
      return kExitUsage;
    }
  }
  // Every scene is loaded and checked against the work budget before any is rendered.
  std::vector<LoadedScene> scenes;
  size_t total_runs = 0;
  for (const std::string& path : a.scenes) {
    LoadedScene ls;
    std::string err;
    const bool loaded = is_obj_file(path) ? load_obj_scene(path, &ls.scene, &err, a.budget)
                                          : load_scene(path, &ls.scene, &err, a.budget);
    if (!loaded || !check_work(ls.scene, a.budget, &ls.work, &err)) {
      std::fprintf(stderr, "fixshade_sim: %s\n", err.c_str());
      return kExitInput;
    }
    ls.stem = fs::path(path).stem().string();
    total_runs += a.modes.empty() ? 1 : a.modes.size();
    scenes.push_back(std::move(ls));
  }
  bool out_ready = false;  // the directory is created before the first file is written
  std::vector<RunRecord> runs;
  bool all_ok = true;
  for (LoadedScene& ls : scenes) {
    SceneD& scene = ls.scene;
    const std::string& stem = ls.stem;
    std::string err;
    const std::vector<Shading> modes = a.modes.empty() ? std::vector<Shading>{scene.shading} : a.modes;
    if (a.dither >= 0) scene.dither = a.dither == 1;
    const bool long_run = ls.work.fragments >= kLongFragments || ls.work.pixel_draws >= kLongPixelDraws;
    for (Shading m : modes) {
      SceneD s = scene;
      s.shading = m;
      RunRecord rec;
      rec.stem = stem;
      rec.label = a.modes.empty() ? stem : stem + "_" + shading_name(m);
      RunOptions ro;
      ro.reference = a.reference;
      ro.library_matrices = a.library_matrices;
      const bool progress = !a.quiet && (a.progress || long_run);
      if (progress)
        std::fprintf(
            stderr, "fixshade_sim: [%zu/%zu] %s %s: %llu draws, %llu triangles, up to %llu fragments per renderer\n",
            runs.size() + 1, total_runs, stem.c_str(), shading_name(m), static_cast<unsigned long long>(ls.work.draws),
            static_cast<unsigned long long>(ls.work.triangles), static_cast<unsigned long long>(ls.work.fragments));
      const std::string run_date = utc_now();
      const auto t0 = std::chrono::steady_clock::now();
      if (!run_scene(s, ro, &rec.run, &err)) {
        std::fprintf(stderr, "fixshade_sim: %s\n", err.c_str());
        return kExitInput;
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (progress)
        std::fprintf(stderr, "fixshade_sim: [%zu/%zu] %s %s: rendered and compared in %.1f s\n", runs.size() + 1,
                     total_runs, stem.c_str(), shading_name(m), seconds);
      if (a.reference) rec.ok = within_bounds(rec.run, &rec.why);
      all_ok = all_ok && rec.ok;
      rec.report = report_json(s, rec.run);
      rec.report["fixshade_version"] = kVersion;
      rec.report["run"] = {{"seconds", seconds}, {"date", run_date}};
      if (!out_ready) {
        std::error_code ec;
        fs::create_directories(a.out, ec);
        if (ec) {
          std::fprintf(stderr, "fixshade_sim: %s: cannot create directory: %s\n", a.out.c_str(), ec.message().c_str());
          return kExitInput;
        }
        out_ready = true;
        if (!a.quiet) print_header();
      }
      const std::string base = (fs::path(a.out) / rec.label).string();
      const FixedFrame& f = rec.run.fixed;
      bool ok = write_text(base + ".json", rec.report.dump(2) + "\n", &err);
      if (ok && a.images) {
        ok = write_png(base + "_fixed.png", image_from_rgb565(f.color, f.width, f.height), &err);
        if (ok && rec.run.has_reference) {
          ok = write_png(base + "_ref.png", image_from_rgb565(rec.run.ref.color, f.width, f.height), &err) &&
               write_png(
                   base + "_diff.png",
                   diff_heatmap(f.color.data(), rec.run.ref.color.data(), rec.run.mismatch.data(), f.width, f.height),
                   &err);
        }
        if (ok && a.overdraw)
          ok = write_png(base + "_overdraw.png", overdraw_image(f.max_coverage.data(), f.width, f.height), &err);
      }
      if (!ok) {
        std::fprintf(stderr, "fixshade_sim: %s\n", err.c_str());
        return kExitInput;
      }
      if (!a.quiet) print_row(rec, a);
      if (!a.quiet && a.features) {
        // What the run's draws used and what the reference evaluated (report keys "features"
        // and "reference_features", docs/report-format.md).
        std::printf("  library: %s\n", feature_names(rec.run.features).c_str());
        if (rec.run.has_reference) {
          const nlohmann::json& rf = rec.report["reference_features"];
          std::printf("  reference: %s; normals %s, positions %s\n", rf["names"].get<std::string>().c_str(),
                      rf["normals"].get<bool>() ? "formed" : "skipped",
                      rf["positions"].get<bool>() ? "formed" : "skipped");
        }
      }
      std::fflush(stdout);
      // Keep only what the page and the sheet need: the metrics, and the library's frame for
      // the contact sheet. Memory then grows with the number of runs by a report each.
      rec.run.ref = ReferenceFrame{};
      release(rec.run.fixed.traces);
      release(rec.run.fixed.coverage);
      release(rec.run.fixed.depth);
      release(rec.run.fixed.max_coverage);
      release(rec.run.mismatch);
      release(rec.run.compared);
      if (a.sheet.empty()) release(rec.run.fixed.color);
      runs.push_back(std::move(rec));
    }
  }
  std::string err;
  if (!a.report.empty()) {
    nlohmann::json all;
    all["format"] = "fixshade-report-set-1";
    all["fixshade_version"] = kVersion;
    all["date"] = started_date;
    all["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    all["runs"] = nlohmann::json::array();
    for (const RunRecord& r : runs) all["runs"].push_back(r.report);
    if (!write_text(a.report, all.dump(2) + "\n", &err)) {
      std::fprintf(stderr, "fixshade_sim: %s\n", err.c_str());
      return kExitInput;
    }
  }
  if (!a.html.empty() && !write_html(a, runs, &err)) {
    std::fprintf(stderr, "fixshade_sim: %s\n", err.c_str());
    return kExitInput;
  }
  if (!a.sheet.empty() && !write_contact_sheet(a, runs,
                                               a.sheet_columns > 0 ? static_cast<size_t>(a.sheet_columns)
                                               : a.modes.empty()   ? 1
                                                                   : a.modes.size(),
                                               &err)) {
    std::fprintf(stderr, "fixshade_sim: %s\n", err.c_str());
    return kExitInput;
  }
  if (a.check && !all_ok) {
    if (!a.quiet) std::fprintf(stderr, "fixshade_sim: error bounds violated (see the table)\n");
    return kExitBounds;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fputs("fixshade_sim: out of memory\n", stderr);  // no allocation on this path
    return kExitInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fixshade_sim: internal error: %s\n", e.what());
    return kExitInput;
  }
}
