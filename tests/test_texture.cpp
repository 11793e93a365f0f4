// SPDX-License-Identifier: MIT
// Textures: the sampling functions against their stated bounds, and textured draws against
// frames computed here independently (screen-aligned quads, where every texel covers whole pixels).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "fixshade/internal/raster.hpp"
#include "fixshade/internal/texture.hpp"
#include "fixshade/render.hpp"
#include "test_meshes.hpp"

using namespace fixshade;
using namespace fixshade::internal;
using fixshade::testing::q16;

namespace {

uint16_t rgb565(uint32_t r, uint32_t g, uint32_t b) {
  return static_cast<uint16_t>((r << 11) | (g << 5) | b);
}

// A W×H RGB565 texture whose texels all differ (for W·H ≤ 2^16).
std::vector<uint16_t> distinct_texels(int32_t w, int32_t h) {
  std::vector<uint16_t> t(static_cast<size_t>(w * h));
  for (int32_t i = 0; i < w * h; ++i) t[static_cast<size_t>(i)] = static_cast<uint16_t>(i * 40503u + 12345u);
  return t;
}

struct Frame {
  int32_t w, h;
  std::vector<uint16_t> color, depth;
  Frame(int32_t w_, int32_t h_)
      : w(w_), h(h_), color(static_cast<size_t>(w_ * h_), 0), depth(static_cast<size_t>(w_ * h_), kDepthClear) {}
  Target target(int32_t band_y = 0, int32_t rows = -1) {
    if (rows < 0) rows = h;
    Target t;
    t.color = {color.data() + band_y * w, w, rows, w};
    t.depth = {depth.data() + band_y * w, w, rows, w};
    t.frame_width = w;
    t.frame_height = h;
    t.band_y = band_y;
    return t;
  }
  uint16_t at(int32_t x, int32_t y) const { return color[static_cast<size_t>(y * w + x)]; }
};

// A square of side `size` units facing the camera at z = 0, its texture coordinates from
// (s0, t0) at the top left to (s0 + ds, t0 + dt) at the bottom right; seen by an orthographic
// camera with one unit per pixel, it covers exactly the frame's central size × size pixels.
struct Quad {
  std::vector<Vec3q> positions;
  std::vector<TexCoord> texcoords;
  std::vector<uint16_t> indices{0, 2, 1, 0, 3, 2};
  Mesh mesh;
  Camera cam;
  Quad(double size, double s0, double t0, double ds, double dt) {
    const double h = size / 2;
    // top left, top right, bottom right, bottom left (y up)
    positions = {
        {q16(-h), q16(h), q16(0)}, {q16(h), q16(h), q16(0)}, {q16(h), q16(-h), q16(0)}, {q16(-h), q16(-h), q16(0)}};
    texcoords = {{q16(s0), q16(t0)}, {q16(s0 + ds), q16(t0)}, {q16(s0 + ds), q16(t0 + dt)}, {q16(s0), q16(t0 + dt)}};
    mesh.positions = positions.data();
    mesh.texcoords = texcoords.data();
    mesh.indices = indices.data();
    mesh.vertex_count = 4;
    mesh.triangle_count = 2;
    mesh.material.emission = rgb_ratio(1, 1, 1, 1);  // lit colour 1 everywhere
  }
  Status draw(Frame& f, const TextureStage& stage, ShadingMode mode = ShadingMode::kGouraud, int32_t band_y = 0,
              int32_t rows = -1) {
    REQUIRE(look_at({q16(0), q16(0), q16(5)}, {}, {q16(0), q16(1), q16(0)}, &cam.view) == Status::kOk);
    REQUIRE(orthographic(q16(f.w / 2.0), q16(f.h / 2.0), q16(1), q16(10), &cam.projection) == Status::kOk);
    cam.orthographic = true;
    DrawCall call;
    call.mesh = &mesh;
    call.camera = &cam;
    call.texture = stage;
    call.options.shading = mode;
    call.options.cull_back = false;
    std::vector<PreparedVertex> scratch(4);
    Prepared p;
    const Status s = prepare(call, f.w, f.h, scratch.data(), 4, &p);
    if (s != Status::kOk) return s;
    return raster(p, f.target(band_y, rows));
  }
};

}  // namespace

TEST_CASE("texture: wrap_index is the clamp or the mathematical modulo, for every size and index") {
  std::mt19937 rng(7);
  for (int32_t size : {1, 2, 3, 5, 7, 64, 100, 255, 256, 1000, 4095, 4096}) {
    for (Wrap w : {Wrap::kRepeat, Wrap::kClamp}) {
      TextureLevel lv{nullptr, static_cast<uint16_t>(size), 1};
      static const uint16_t dummy = 0;
      lv.texels = &dummy;
      Texture t;
      t.levels = &lv;
      t.wrap_s = w;
      TextureSetup s;
      prepare_texture({&t, TextureFunction::kReplace}, &s);
      const TexAxis& a = s.levels[0].s;
      std::uniform_int_distribution<int32_t> d(-65536, 65535);
      for (int k = 0; k < 20000; ++k) {
        const int32_t i = k < 2000 ? k - 1000 : d(rng);
        const int32_t want = w == Wrap::kClamp ? (i < 0 ? 0 : (i >= size ? size - 1 : i)) : ((i % size) + size) % size;
        REQUIRE(wrap_index(a, i) == want);
      }
    }
  }
}

TEST_CASE("texture: bilinear is its stated formula, within ½ LSB of the exact blend with the same weights") {
  std::mt19937 rng(11);
  std::uniform_int_distribution<uint32_t> tex(0, 0xFFFF), wt(0, 31);
  double worst = 0;
  for (int k = 0; k < 200000; ++k) {
    const uint16_t c[4] = {static_cast<uint16_t>(tex(rng)), static_cast<uint16_t>(tex(rng)),
                           static_cast<uint16_t>(tex(rng)), static_cast<uint16_t>(tex(rng))};
    const uint32_t uf = wt(rng), vf = wt(rng);
    const uint32_t f = bilinear(c[0], c[1], c[2], c[3], uf, vf);
    const uint32_t got[3] = {(f >> 11) & 0x3FF, f >> 21, f & 0x3FF};  // r, g, b ·32
    for (int ch = 0; ch < 3; ++ch) {
      const auto field = [ch](uint16_t v) -> int32_t {
        return ch == 0 ? (v >> 11) : (ch == 1 ? ((v >> 5) & 63) : (v & 31));
      };
      // round(x/32) with ties up, as the stated formula
      const auto r32 = [](int64_t x) { return (x + 16) >> 5; };
      const int64_t iu = uf, iv = vf;
      const int64_t top = r32(field(c[0]) * (32 - iu) + field(c[1]) * iu);
      const int64_t bot = r32(field(c[2]) * (32 - iu) + field(c[3]) * iu);
      const int64_t want = top * (32 - iv) + bot * iv;
      REQUIRE(static_cast<int64_t>(got[ch]) == want);
      const double exact = (field(c[0]) * (32.0 - uf) * (32.0 - vf) + field(c[1]) * uf * (32.0 - vf) +
                            field(c[2]) * (32.0 - uf) * vf + field(c[3]) * 1.0 * uf * vf) /
                           1024.0;
      worst = std::max(worst, std::fabs(got[ch] / 32.0 - exact));
    }
  }
  CHECK(worst <= 0.5);
  MESSAGE("bilinear: worst |filtered − exact blend| = " << worst << " LSB");
}

TEST_CASE("texture: modulate is round(t·c) exactly; replace (c = 1) returns the texel") {
  for (uint32_t t = 0; t < 64; ++t)
    for (uint32_t c = 0; c <= 65536; c += 97) {
      const uint32_t f = ((t & 31) << 5) | ((t << 5) << 21) | (((t * 7) & 31) << 16);  // r = t&31, g = t, b
      const uint16_t out = modulate(f, {c, c, c});
      const auto rnd = [](double v) { return static_cast<uint32_t>(std::floor(v + 0.5)); };
      CHECK((out & 31) == rnd((t & 31) * (c / 65536.0)));
      CHECK(((out >> 5) & 63) == rnd(t * (c / 65536.0)));
    }
  for (uint32_t v = 0; v < 65536; v += 3)
    REQUIRE(modulate(nearest_spread(static_cast<uint16_t>(v)), {65536, 65536, 65536}) == v);
}

TEST_CASE("texture: q_correct is within |a|·2^-30 + 1 raw unit of a·2^25/q") {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int32_t> da(-(1 << 30) + 1, (1 << 30) - 1);
  std::uniform_int_distribution<int32_t> dq(1, 1 << 28);
  for (int k = 0; k < 200000; ++k) {
    const int32_t q = k < 100 ? (1 << 28) >> (k % 29) : dq(rng);
    const int32_t a = da(rng);
    const double exact = a * 33554432.0 / q;
    if (std::fabs(exact) >= kTexLimit) continue;  // saturated by design
    const int32_t got = q_correct(a, q_recip(q));
    REQUIRE(std::fabs(got - exact) <= std::fabs(exact) * std::ldexp(1.0, -30) + 1.0);
  }
}

TEST_CASE("texture: mip_level follows GL's nearest-mipmap rule (level 0 up to ρ = √2)") {
  for (uint32_t rho = 0; rho < (1u << 26); rho = rho * 17 / 16 + 1) {
    const double r = rho / 4096.0;
    int want = 0;
    if (r > std::sqrt(2.0)) want = static_cast<int>(std::ceil(std::log2(r) + 0.5)) - 1;
    if (want > 12) want = 12;
    // skip points within 1e-9 of a threshold 2^(d + ½)
    const double l = std::log2(r) - 0.5;
    if (r > 0 && std::fabs(l - std::round(l)) < 1e-9) continue;
    REQUIRE(mip_level(rho, 13) == want);
  }
  CHECK(mip_level(1u << 20, 3) == 2);  // at most the last level
}

TEST_CASE("texture: validate refuses what the sampler cannot read") {
  static const uint16_t t565[4 * 2] = {};
  static const uint8_t t8[2] = {};
  static const uint16_t pal[256] = {};
  TextureLevel l0{t565, 4, 2}, l1{t565, 2, 1}, l2{t565, 1, 1}, l3{t565, 1, 1};
  const TextureLevel chain[4] = {l0, l1, l2, l3};
  Texture t;
  t.levels = chain;
  t.level_count = 3;
  CHECK(t.validate() == Status::kOk);
  t.level_count = 4;  // past 1×1
  CHECK(t.validate() == Status::kBadTexture);
  t.level_count = 1;
  t.levels = nullptr;
  CHECK(t.validate() == Status::kBadTexture);
  const TextureLevel bad_chain[2] = {l0, l2};  // level 1 must be 2×1
  t.levels = bad_chain;
  t.level_count = 2;
  CHECK(t.validate() == Status::kBadTexture);
  const TextureLevel idx{t8, 2, 1};
  Texture ti;
  ti.format = TexelFormat::kIndexed8;
  ti.levels = &idx;
  CHECK(ti.validate() == Status::kBadTexture);  // no palette
  ti.palette = pal;
  CHECK(ti.validate() == Status::kOk);
  const TextureLevel big{t565, 4097, 1};
  t.levels = &big;
  t.level_count = 1;
  CHECK(t.validate() == Status::kBadTexture);
  ti.format = static_cast<TexelFormat>(9);
  CHECK(ti.validate() == Status::kBadTexture);
}

TEST_CASE("texture: a screen-aligned quad shows each texel on its 4×4 pixels, in every shading mode") {
  const std::vector<uint16_t> texels = distinct_texels(16, 16);
  const TextureLevel lv{texels.data(), 16, 16};
  Texture tex;
  tex.levels = &lv;
  tex.filter = TextureFilter::kNearest;
  for (ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong})
    for (TextureFunction fn : {TextureFunction::kReplace, TextureFunction::kModulate}) {
      CAPTURE(static_cast<int>(mode));
      CAPTURE(static_cast<int>(fn));
      Frame f(96, 80);
      Quad q(64, 0, 0, 1, 1);
      REQUIRE(q.draw(f, {&tex, fn}, mode) == Status::kOk);
      int wrong = 0;
      for (int32_t y = 0; y < 80; ++y)
        for (int32_t x = 0; x < 96; ++x) {
          const bool in = x >= 16 && x < 80 && y >= 8 && y < 72;
          // t = 0 at the top edge (the first texcoord row is the quad's top)
          const uint16_t want = in ? texels[static_cast<size_t>(((y - 8) / 4) * 16 + (x - 16) / 4)] : 0;
          wrong += f.at(x, y) != want;
        }
      CHECK(wrong == 0);
    }
}

TEST_CASE("texture: the fast RGB565 loops and the general loop give the same pixels") {
  // The same colours as RGB565 (fast path: powers of two, repeat) and as an 8-bit palette
  // (general path), nearest and bilinear, minified and magnified, banded or not.
  const int32_t w = 8, h = 4;
  std::vector<uint16_t> palette(256);
  std::vector<uint8_t> idx(static_cast<size_t>(w * h));
  std::vector<uint16_t> direct(static_cast<size_t>(w * h));
  for (int32_t i = 0; i < w * h; ++i) {
    palette[static_cast<size_t>(i)] = static_cast<uint16_t>(i * 7919u + 3u);
    idx[static_cast<size_t>(i)] = static_cast<uint8_t>(i);
    direct[static_cast<size_t>(i)] = palette[static_cast<size_t>(i)];
  }
  const TextureLevel l565{direct.data(), w, h}, l8{idx.data(), w, h};
  for (TextureFilter filter : {TextureFilter::kNearest, TextureFilter::kBilinear})
    for (double repeats : {0.37, 3.0, 11.5}) {
      Texture a, b;
      a.levels = &l565;
      b.levels = &l8;
      b.format = TexelFormat::kIndexed8;
      b.palette = palette.data();
      a.filter = b.filter = filter;
      Frame fa(100, 90), fb(100, 90);
      Quad q(70, -0.3, 0.2, repeats, repeats * 0.8);
      q.mesh.material.emission = rgb_ratio(9, 7, 5, 10);  // modulate by a colour below 1
      TextureSetup sa;
      prepare_texture({&a, TextureFunction::kModulate}, &sa);
      REQUIRE(sa.fast);
      REQUIRE(q.draw(fa, {&a, TextureFunction::kModulate}) == Status::kOk);
      for (int32_t band = 0; band < 90; band += 30)
        REQUIRE(q.draw(fb, {&b, TextureFunction::kModulate}, ShadingMode::kGouraud, band, 30) == Status::kOk);
      CHECK(fa.color == fb.color);
    }
}

TEST_CASE("texture: repeating far from the origin draws what it draws at the origin") {
  const std::vector<uint16_t> texels = distinct_texels(8, 8);
  const TextureLevel lv{texels.data(), 8, 8};
  Texture tex;
  tex.levels = &lv;
  for (TextureFilter filter : {TextureFilter::kNearest, TextureFilter::kBilinear}) {
    tex.filter = filter;
    Frame near(80, 80), far(80, 80);
    Quad a(64, 0.25, 0.5, 2.5, 2.5), b(64, 0.25 + 3000, 0.5 - 5000, 2.5, 2.5);
    REQUIRE(a.draw(near, {&tex, TextureFunction::kReplace}) == Status::kOk);
    REQUIRE(b.draw(far, {&tex, TextureFunction::kReplace}) == Status::kOk);
    CHECK(near.color == far.color);
  }
}

TEST_CASE("texture: clamp extends the edge texels; 1×1 and non-power-of-two textures") {
  const std::vector<uint16_t> texels = distinct_texels(3, 5);
  const TextureLevel lv{texels.data(), 3, 5};
  Texture tex;
  tex.levels = &lv;
  tex.filter = TextureFilter::kNearest;
  for (Wrap wrap : {Wrap::kRepeat, Wrap::kClamp}) {
    tex.wrap_s = tex.wrap_t = wrap;
    Frame f(64, 64);
    Quad q(60, -1, -1, 3, 3);  // s, t from −1 to 2: three periods
    REQUIRE(q.draw(f, {&tex, TextureFunction::kReplace}) == Status::kOk);
    int wrong = 0;
    for (int32_t y = 2; y < 62; ++y)
      for (int32_t x = 2; x < 62; ++x) {
        const double s = -1 + 3 * (x + 0.5 - 2) / 60, t = -1 + 3 * (y + 0.5 - 2) / 60;
        int32_t i = static_cast<int32_t>(std::floor(s * 3)), j = static_cast<int32_t>(std::floor(t * 5));
        if (wrap == Wrap::kClamp) {
          i = std::clamp(i, 0, 2);
          j = std::clamp(j, 0, 4);
        } else {
          i = ((i % 3) + 3) % 3;
          j = ((j % 5) + 5) % 5;
        }
        wrong += f.at(x, y) != texels[static_cast<size_t>(j * 3 + i)];
      }
    CHECK(wrong == 0);
  }
  const uint16_t one = rgb565(20, 40, 10);
  const TextureLevel l1{&one, 1, 1};
  Texture t1;
  t1.levels = &l1;
  Frame f(40, 40);
  Quad q(40, 0, 0, 7, 7);
  REQUIRE(q.draw(f, {&t1, TextureFunction::kReplace}) == Status::kOk);
  for (uint16_t c : f.color) REQUIRE(c == one);
}

TEST_CASE("texture: the 4-bit grey format") {
  // 4×2 texels, grey levels 0..7, two per byte with the first in the low nibble.
  const uint8_t bytes[4] = {0x10, 0x32, 0x54, 0x76};
  const TextureLevel lv{bytes, 4, 2};
  Texture tex;
  tex.format = TexelFormat::kGrey4;
  tex.levels = &lv;
  tex.filter = TextureFilter::kNearest;
  Frame f(32, 16);
  Quad q(16, 0, 0, 1, 1);
  q.positions = {
      {q16(-16), q16(8), q16(0)}, {q16(16), q16(8), q16(0)}, {q16(16), q16(-8), q16(0)}, {q16(-16), q16(-8), q16(0)}};
  REQUIRE(q.draw(f, {&tex, TextureFunction::kReplace}) == Status::kOk);
  for (int32_t y = 0; y < 16; ++y)
    for (int32_t x = 0; x < 32; ++x) REQUIRE(f.at(x, y) == grey4_rgb565(static_cast<uint32_t>((y / 8) * 4 + x / 8)));
  CHECK(grey4_rgb565(15) == 0xFFFF);
  CHECK(grey4_rgb565(0) == 0);
}

TEST_CASE("texture: mipmap levels are chosen by the footprint") {
  // Level 0 red, level 1 green, level 2 blue; a quad showing the 16×16 texture on 16, 8 and 4
  // pixels picks level 0, 1 and 2 (ρ = 1, 2, 4).
  std::vector<uint16_t> l0(256, rgb565(31, 0, 0)), l1(64, rgb565(0, 63, 0)), l2(16, rgb565(0, 0, 31)), l3(4, 0xFFFF),
      l4(1, 0xFFFF);
  const TextureLevel chain[5] = {
      {l0.data(), 16, 16}, {l1.data(), 8, 8}, {l2.data(), 4, 4}, {l3.data(), 2, 2}, {l4.data(), 1, 1}};
  Texture tex;
  tex.levels = chain;
  tex.level_count = 5;
  for (TextureFilter filter : {TextureFilter::kNearest, TextureFilter::kBilinear}) {
    tex.filter = filter;
    const struct {
      double size;
      uint16_t want;
    } cases[3] = {{16, rgb565(31, 0, 0)}, {8, rgb565(0, 63, 0)}, {4, rgb565(0, 0, 31)}};
    for (const auto& c : cases) {
      Frame f(32, 32);
      Quad q(c.size, 0, 0, 1, 1);
      REQUIRE(q.draw(f, {&tex, TextureFunction::kReplace}) == Status::kOk);
      CHECK(f.at(16, 16) == c.want);
    }
  }
}

TEST_CASE("texture: bad textured draws get a status") {
  const uint16_t one = 0x1234;
  const TextureLevel l1{&one, 1, 1};
  Texture t1;
  t1.levels = &l1;
  Frame f(16, 16);
  Quad q(8, 0, 0, 1, 1);
  q.mesh.texcoords = nullptr;
  CHECK(q.draw(f, {&t1, TextureFunction::kReplace}) == Status::kBadMesh);
  Quad q2(8, 0, 0, 1, 1);
  Texture bad;
  CHECK(q2.draw(f, {&bad, TextureFunction::kReplace}) == Status::kBadTexture);
  CHECK(q2.draw(f, {&t1, static_cast<TextureFunction>(7)}) == Status::kBadTexture);
  for (uint16_t c : f.color) CHECK(c == 0);
}

TEST_CASE("texture: textures larger than 64 KiB, power-of-two and not, are addressed in full") {
  // 512 × 256 (256 KiB, the fast path) and 300 × 250 (146 KiB, the general path): a 64 × 64
  // window near the far corner, one texel per pixel, texel centres on pixel centres.
  const int32_t sizes[2][2] = {{512, 256}, {300, 250}};
  for (const auto& sz : sizes) {
    const int32_t w = sz[0], h = sz[1];
    CAPTURE(w);
    std::vector<uint16_t> texels(static_cast<size_t>(w * h));
    for (int32_t i = 0; i < w * h; ++i) texels[static_cast<size_t>(i)] = static_cast<uint16_t>((i * 2654435761u) >> 16);
    const TextureLevel lv{texels.data(), static_cast<uint16_t>(w), static_cast<uint16_t>(h)};
    Texture tex;
    tex.levels = &lv;
    tex.filter = TextureFilter::kNearest;
    REQUIRE(tex.validate() == Status::kOk);
    const int32_t i0 = w - 64, j0 = h - 64;
    Frame f(64, 64);
    Quad q(64, double(i0) / w, double(j0) / h, 64.0 / w, 64.0 / h);
    REQUIRE(q.draw(f, {&tex, TextureFunction::kReplace}) == Status::kOk);
    int wrong = 0;
    for (int32_t y = 0; y < 64; ++y)
      for (int32_t x = 0; x < 64; ++x) wrong += f.at(x, y) != texels[static_cast<size_t>((j0 + y) * w + i0 + x)];
    CHECK(wrong == 0);
  }
}

TEST_CASE("texture: texture coordinates exactly on texel boundaries pick one of the two texels, the same in bands") {
  // 4 pixels per texel, shifted by half a pixel: every fourth pixel centre lies exactly on a
  // texel boundary (u an integer). Nearest takes the texel containing u; the interpolated u may
  // land one raw unit below the boundary, so that pixel may show the texel on its left, never
  // anything else. Elsewhere the texel is exact, and a banded render equals the full frame.
  const std::vector<uint16_t> texels = distinct_texels(16, 16);
  const TextureLevel lv{texels.data(), 16, 16};
  Texture tex;
  tex.levels = &lv;
  tex.filter = TextureFilter::kNearest;
  Frame f(64, 64);
  Quad q(64, -1.0 / 128, -1.0 / 128, 1, 1);
  REQUIRE(q.draw(f, {&tex, TextureFunction::kReplace}) == Status::kOk);
  int wrong = 0, left = 0;
  for (int32_t y = 0; y < 64; ++y)
    for (int32_t x = 0; x < 64; ++x) {
      const auto texel = [&](int32_t i, int32_t j) {
        return texels[static_cast<size_t>(((j + 16) % 16) * 16 + (i + 16) % 16)];
      };
      const uint16_t c = f.at(x, y);
      const int32_t i = x / 4, j = y / 4;  // u = x/4 exactly at the pixel centre
      if (c == texel(i, j)) continue;
      const bool on_u = x % 4 == 0, on_v = y % 4 == 0;
      if ((on_u && c == texel(i - 1, j)) || (on_v && c == texel(i, j - 1)) ||
          (on_u && on_v && c == texel(i - 1, j - 1)))
        ++left;
      else
        ++wrong;
    }
  CHECK(wrong == 0);
  MESSAGE("pixels on a texel boundary that took the texel below it: " << left << " of " << 64 * 16 + 64 * 16 - 16 * 16);
  Frame b(64, 64);
  for (int32_t y0 = 0; y0 < 64; y0 += 8)
    REQUIRE(q.draw(b, {&tex, TextureFunction::kReplace}, ShadingMode::kGouraud, y0, 8) == Status::kOk);
  CHECK(b.color == f.color);
}
