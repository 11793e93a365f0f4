// SPDX-License-Identifier: MIT
// The constant-colour target of docs/features.md (ambient-only spans within 1.2× of a plain
// fill): the spans of an ambient-only scene, where no lighting term varies and every pixel of a
// triangle gets one colour, against a plain depth-tested fill of the same pixels.
//
// The reference fill walks the screen triangles the library rasterises (the front faces of the
// mesh at the screen positions an unmeasured prepare() snapped; no triangle of these scenes
// reaches a clip plane, and the program fails if one does) with the library's edge walker
// (scanline::for_each_span) and, per pixel, does what any depth-tested fill must: step z, compare with the depth
// buffer, store depth and one constant colour. Both are measured on
//   - two quads over the same 160 rows, 80 and 240 px wide (as programs/span.cpp): the
//     difference divided by the pixel difference is the marginal instructions per pixel, i.e.
//     the span loop alone (per-triangle and per-row work cancels);
//   - the ambient-only benchmark sphere (ft_calls.hpp kAmbient): the whole draw call
//     (prepare + raster) against edge walk + fill of its triangles.
// per shading mode the library was built with. Prints "<mode> <what>" figures (per-pixel ones
// ×100) and the features the draw used; fails if the library and the reference fill cover
// different pixel counts.
#include <cstdint>

#include "fixshade/internal/scanline.hpp"
#include "fixshade/render.hpp"
#include "ft_calls.hpp"
#include "fw.hpp"

namespace fs = fixshade;

namespace {

constexpr int16_t kT = 4915, kZ = 14830;
constexpr fs::Vec3u kNormals[4] = {fs::raw3u(-kT, -kT, kZ), fs::raw3u(kT, -kT, kZ), fs::raw3u(kT, kT, kZ),
                                   fs::raw3u(-kT, kT, kZ)};
constexpr uint16_t kIndices[6] = {0, 1, 2, 0, 2, 3};
constexpr fs::Vec3q kNarrow[4] = {fs::raw3(-32768, -65536, 0), fs::raw3(32768, -65536, 0), fs::raw3(32768, 65536, 0),
                                  fs::raw3(-32768, 65536, 0)};
constexpr fs::Vec3q kWide[4] = {fs::raw3(-98304, -65536, 0), fs::raw3(98304, -65536, 0), fs::raw3(98304, 65536, 0),
                                fs::raw3(-98304, 65536, 0)};

constexpr int kMaxTriangles = 1024;
constexpr int kW = bench::kWidth, kH = bench::kHeight;

fs::ColorBuffer<kW, kH> g_color;
fs::DepthBuffer<kW, kH> g_depth;
fs::PreparedVertex g_scratch[bench::kVertices];
fs::Prepared g_prepared;
struct ScreenTriangle {
  int32_t x[3], y[3];  // subpixels, frame coordinates
};
ScreenTriangle g_triangles[kMaxTriangles];
int g_triangle_count = 0;
uint32_t g_dz = 0;  // the reference's depth step, unknown to the compiler (set at run time)

struct Cost {
  uint32_t instructions = 0;
  uint32_t pixels = 0;
};

fs::Target target() {
  fs::Target t;
  t.color = g_color.view();
  t.depth = g_depth.view();
  t.frame_width = kW;
  t.frame_height = kH;
  t.color.fill(0);
  t.depth.fill(fs::kDepthClear);
  return t;
}

// The screen triangles of call as raster() draws them: from an unmeasured prepare(), every
// triangle with its three vertices inside the clip volume that the cull keeps (the pipeline's
// orientation test: area2 < 0 is front-facing, y down). False if a triangle would be clipped.
bool screen_triangles(const fs::DrawCall& call) {
  if (fs::prepare(call, kW, kH, g_scratch, bench::kVertices, &g_prepared) != fs::Status::kOk) return false;
  const fs::Mesh& mesh = *call.mesh;
  g_triangle_count = 0;
  for (uint32_t i = 0; i < mesh.triangle_count; ++i) {
    ScreenTriangle st;
    for (int k = 0; k < 3; ++k) {
      const fs::PreparedVertex& v = g_scratch[mesh.indices[3 * i + k]];
      if (v.sy < -fs::scanline::kMaxCoord) return false;  // outside: the triangle would be clipped
      st.x[k] = v.sx, st.y[k] = v.sy;
    }
    const int64_t area2 =
        int64_t{st.x[1] - st.x[0]} * (st.y[2] - st.y[0]) - int64_t{st.x[2] - st.x[0]} * (st.y[1] - st.y[0]);
    if (area2 == 0 || (call.options.cull_back && area2 > 0)) continue;
    if (g_triangle_count == kMaxTriangles) return false;
    g_triangles[g_triangle_count++] = st;
  }
  return true;
}

// The library: prepare + raster of call, after collecting its screen triangles.
bool library(const fs::DrawCall& call, uint32_t overhead, Cost* cost) {
  if (!screen_triangles(call)) return false;
  const fs::Target t = target();
  fs::DrawStats stats;
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  fs::Status s = fs::prepare(call, kW, kH, g_scratch, bench::kVertices, &g_prepared);
  FW_PIN(s);
  if (s == fs::Status::kOk) s = fs::raster(g_prepared, t, &stats);
  FW_PIN(s);
  cost->instructions = fw_icount() - t0 - overhead;
  cost->pixels = stats.pixels_covered;
  return s == fs::Status::kOk;
}

// The plain fill of the screen triangles: edge walk, then z step, depth test, constant store.
__attribute__((noinline)) uint32_t reference_fill(uint16_t colour) {
  uint32_t pixels = 0;
  const uint32_t dz = g_dz;
  for (int i = 0; i < g_triangle_count; ++i) {
    const ScreenTriangle& tt = g_triangles[i];
    fs::scanline::for_each_span(tt.x, tt.y, kW, 0, kH, [&](int32_t py, int32_t x0, int32_t x1) {
      uint16_t* cp = g_color.pixels + py * kW + x0;
      uint16_t* zp = g_depth.depth + py * kW + x0;
      uint32_t z = (1u << 20) + static_cast<uint32_t>(x0) * dz;
      pixels += static_cast<uint32_t>(x1 - x0);
      for (int32_t n = x1 - x0; n > 0; --n, ++cp, ++zp, z += dz) {
        const uint16_t zv = static_cast<uint16_t>(z >> 16);
        if (zv < *zp) {
          *zp = zv;
          *cp = colour;
        }
      }
    });
  }
  return pixels;
}

bool reference(uint32_t overhead, Cost* cost) {
  target();
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  uint32_t px = reference_fill(0x7bef);
  FW_PIN(px);
  cost->instructions = fw_icount() - t0 - overhead;
  cost->pixels = px;
  return true;
}

uint32_t x100(uint32_t a, uint32_t b) {
  return b == 0 ? 0 : static_cast<uint32_t>(uint64_t{a} * 100 / b);
}

void label(const char* mode, const char* what) {
  fw::print(mode);
  fw::print(" ");
  fw::print(what);
}

}  // namespace

int fw_main() {
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  uint32_t t1 = fw_icount();
  FW_PIN(t1);
  const uint32_t overhead = t1 - t0;
  g_dz = (t1 - t0) & 1u;  // 0 or 1 at run time; the compiler must keep the step
  FW_PIN(g_dz);

  fs::Camera camera;
  fs::DrawCall sphere;
  if (ft::make_call(ft::Base::kAmbient, &camera, &sphere) != fs::Status::kOk) return 1;
  const fs::Mesh narrow_mesh = {kNarrow, kNormals, kIndices, 4, 2, ft::kMatteMesh.material};
  const fs::Mesh wide_mesh = {kWide, kNormals, kIndices, 4, 2, ft::kMatteMesh.material};

  // The shading modes this build compiled in (features.hpp), Gouraud first.
  const fs::ShadingMode modes[3] = {fs::ShadingMode::kGouraud, fs::ShadingMode::kFlat, fs::ShadingMode::kPhong};
  const fs::FeatureMask mode_features[3] = {fs::feature::kGouraudShading, fs::feature::kFlatShading,
                                            fs::feature::kPhongShading};
  for (int k = 0; k < 3; ++k) {
    if ((mode_features[k] & ~fs::kCompiledFeatures) != 0) continue;
    const fs::ShadingMode mode = modes[k];
    const char* m = ft::mode_name(mode);
    fs::DrawCall call = sphere;
    call.options.shading = mode;
    Cost lib_n, lib_w, ref_n, ref_w, lib_s, ref_s;
    call.mesh = &narrow_mesh;
    if (!library(call, overhead, &lib_n) || !reference(overhead, &ref_n)) return 1;
    call.mesh = &wide_mesh;
    if (!library(call, overhead, &lib_w) || !reference(overhead, &ref_w)) return 1;
    call.mesh = sphere.mesh;
    if (!library(call, overhead, &lib_s) || !reference(overhead, &ref_s)) return 1;
    if (lib_n.pixels != ref_n.pixels || lib_w.pixels != ref_w.pixels || lib_s.pixels != ref_s.pixels ||
        lib_w.pixels <= lib_n.pixels) {
      fw::print("ft_fill: the library and the reference fill cover different pixels\n");
      return 1;
    }
    label(m, "features");
    fw::print_value("", g_prepared.features);
    const uint32_t dpx = lib_w.pixels - lib_n.pixels;
    const uint32_t lib_pp = x100(lib_w.instructions - lib_n.instructions, dpx);
    const uint32_t ref_pp = x100(ref_w.instructions - ref_n.instructions, dpx);
    label(m, "span library per pixel x100");
    fw::print_value("", lib_pp);
    label(m, "span fill per pixel x100");
    fw::print_value("", ref_pp);
    label(m, "span ratio x100");
    fw::print_value("", x100(lib_pp, ref_pp));
    label(m, "sphere library");
    fw::print_value("", lib_s.instructions);
    label(m, "sphere fill");
    fw::print_value("", ref_s.instructions);
    label(m, "sphere pixels");
    fw::print_value("", lib_s.pixels);
  }
  return 0;
}
