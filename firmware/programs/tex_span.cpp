// SPDX-License-Identifier: MIT
// The textured span loops' cost per pixel, measured as span.cpp measures the untextured one:
// two quads over the same 160 rows, 80 and 240 pixels wide, so the difference of their
// instruction counts over the difference of their pixels is the marginal cost of a pixel
// (every-N perspective correction included, amortised over its segments). The texture is a
// 64×64 RGB565 pattern in flash (the fast loops) and the same colours as an 8-bit palette
// texture (the general loop); nearest and bilinear; modulating Gouraud colours. Writes every
// frame to tex_span.rgb565 (compared with the host's) and prints the figures.
#include <cstdint>

#include "bench_scene.hpp"
#include "fixshade/render.hpp"
#include "fw.hpp"

namespace fs = fixshade;

namespace {

constexpr int kTex = 64;
struct Texels {
  uint16_t rgb565[kTex * kTex];
  uint8_t index[kTex * kTex];
  uint16_t palette[256];
};
// A pattern with edges in both directions and smooth parts: 8×8 checks of two ramps.
constexpr Texels make_texels() {
  Texels t{};
  for (int i = 0; i < 256; ++i) {
    const int check = ((i >> 3) ^ (i >> 7)) & 1;
    const uint32_t r = static_cast<uint32_t>(check ? (i & 7) * 4 : 31 - (i & 7) * 3);
    const uint32_t g = static_cast<uint32_t>((i * 5) & 63), b = static_cast<uint32_t>(check ? 31 - (i >> 3) : i >> 3);
    t.palette[i] = static_cast<uint16_t>((r << 11) | (g << 5) | (b & 31));
  }
  for (int y = 0; y < kTex; ++y)
    for (int x = 0; x < kTex; ++x) {
      const int i = ((y >> 3) << 3 | (x >> 3)) ^ ((x & 7) << 5) ^ ((y & 3) << 3);
      t.index[y * kTex + x] = static_cast<uint8_t>(i & 255);
      t.rgb565[y * kTex + x] = t.palette[i & 255];
    }
  return t;
}
constexpr Texels kTexels = make_texels();
constexpr fs::TextureLevel kLevel565{kTexels.rgb565, kTex, kTex};
constexpr fs::TextureLevel kLevel8{kTexels.index, kTex, kTex};

constexpr int16_t kT = 4915, kZ = 14830;
constexpr fs::Vec3u kNormals[4] = {fs::raw3u(-kT, -kT, kZ), fs::raw3u(kT, -kT, kZ), fs::raw3u(kT, kT, kZ),
                                   fs::raw3u(-kT, kT, kZ)};
constexpr uint16_t kIndices[6] = {0, 1, 2, 0, 2, 3};
constexpr fs::Vec3q kNarrow[4] = {fs::raw3(-32768, -65536, 0), fs::raw3(32768, -65536, 0), fs::raw3(32768, 65536, 0),
                                  fs::raw3(-32768, 65536, 0)};
constexpr fs::Vec3q kWide[4] = {fs::raw3(-98304, -65536, 0), fs::raw3(98304, -65536, 0), fs::raw3(98304, 65536, 0),
                                fs::raw3(-98304, 65536, 0)};
// Texture coordinates: about 1.3 texels per pixel across, 0.9 down (minified and magnified).
constexpr fs::TexCoord kNarrowUv[4] = {{fs::Q16_16::from_raw(0), fs::Q16_16::from_raw(131072)},
                                       {fs::Q16_16::from_raw(106496), fs::Q16_16::from_raw(131072)},
                                       {fs::Q16_16::from_raw(106496), fs::Q16_16::from_raw(0)},
                                       {fs::Q16_16::from_raw(0), fs::Q16_16::from_raw(0)}};
constexpr fs::TexCoord kWideUv[4] = {{fs::Q16_16::from_raw(0), fs::Q16_16::from_raw(131072)},
                                     {fs::Q16_16::from_raw(319488), fs::Q16_16::from_raw(131072)},
                                     {fs::Q16_16::from_raw(319488), fs::Q16_16::from_raw(0)},
                                     {fs::Q16_16::from_raw(0), fs::Q16_16::from_raw(0)}};

fs::ColorBuffer<bench::kWidth, bench::kHeight> g_color;
fs::DepthBuffer<bench::kWidth, bench::kHeight> g_depth;
fs::PreparedVertex g_scratch[4];
fs::Prepared g_prepared;

struct Cost {
  uint32_t instructions;
  uint32_t pixels;
};

bool render(const fs::Vec3q* positions, const fs::TexCoord* uv, fs::DrawCall call, const fs::Target& target,
            fw::File out, Cost* cost) {
  fs::Mesh mesh = {positions, kNormals, kIndices, 4, 2, bench::kMaterial};
  mesh.texcoords = uv;
  call.mesh = &mesh;
  target.color.fill(0);
  target.depth.fill(fs::kDepthClear);
  if (fs::prepare(call, bench::kWidth, bench::kHeight, g_scratch, 4, &g_prepared) != fs::Status::kOk) return false;
  fs::DrawStats stats;
  uint32_t t0 = fw_icount();
  FW_PIN(t0);
  fs::Status s = fs::raster(g_prepared, target, &stats);
  FW_PIN(s);
  cost->instructions = fw_icount() - t0;
  cost->pixels = stats.pixels_covered;
  return s == fs::Status::kOk && fw::write(out, target.color.data, sizeof g_color.pixels);
}

}  // namespace

int fw_main() {
  fs::Camera camera;
  fs::DrawCall call;
  if (bench::make_call(&camera, &call) != fs::Status::kOk) return 1;
  fs::Target target;
  target.color = g_color.view();
  target.depth = g_depth.view();
  target.frame_width = bench::kWidth;
  target.frame_height = bench::kHeight;
  const fw::File out = fw::open_write("tex_span.rgb565");
  struct Variant {
    const char* name;
    bool indexed;
    fs::TextureFilter filter;
  };
  const Variant variants[4] = {{"rgb565 nearest", false, fs::TextureFilter::kNearest},
                               {"rgb565 bilinear", false, fs::TextureFilter::kBilinear},
                               {"indexed8 nearest", true, fs::TextureFilter::kNearest},
                               {"indexed8 bilinear", true, fs::TextureFilter::kBilinear}};
  for (const Variant& v : variants) {
    fs::Texture tex;
    tex.format = v.indexed ? fs::TexelFormat::kIndexed8 : fs::TexelFormat::kRgb565;
    tex.levels = v.indexed ? &kLevel8 : &kLevel565;
    tex.palette = kTexels.palette;
    tex.filter = v.filter;
    call.texture = {&tex, fs::TextureFunction::kModulate};
    Cost narrow{}, wide{};
    if (!render(kNarrow, kNarrowUv, call, target, out, &narrow) || !render(kWide, kWideUv, call, target, out, &wide) ||
        wide.pixels <= narrow.pixels) {
      fw::print("tex_span: draw failed\n");
      return 1;
    }
    fw::print("tex_span ");
    fw::print(v.name);
    fw::print_value(" instructions per pixel x100",
                    (wide.instructions - narrow.instructions) * 100 / (wide.pixels - narrow.pixels));
  }
  fw::close(out);
  return 0;
}
