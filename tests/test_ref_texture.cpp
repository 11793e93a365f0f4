// SPDX-License-Identifier: MIT
// The host's textures (texture_host: formats, mipmaps, files) and the reference's sampler
// (ref_texture) against the library's, point by point.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "fixshade/internal/texture.hpp"
#include "ref_texture.hpp"
#include "texture_host.hpp"

using namespace fixshade;
using namespace fixshade::host;

namespace {

std::vector<uint8_t> noise_rgb(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> v(static_cast<size_t>(w * h * 3));
  for (uint8_t& c : v) c = static_cast<uint8_t>(rng() & 255);
  return v;
}

uint16_t lib_sample(const TextureD& t, int k, double s, double tt) {
  LibraryTexture lt;
  to_library(t, &lt);
  internal::TextureSetup setup;
  internal::prepare_texture({&lt.texture, TextureFunction::kReplace}, &setup);
  const internal::TexLevel& lv = setup.levels[k];
  // the library's level coordinates: s·width_k in texels ·2^12 (−½ texel for bilinear)
  const bool bil = t.filter == TextureFilter::kBilinear;
  const auto coord = [bil](double a) { return static_cast<int32_t>(std::floor(a * 4096 + 0.5)) - (bil ? 2048 : 0); };
  const uint32_t f = internal::sample(setup, lv, coord(s * lv.s.size), coord(tt * lv.t.size));
  return internal::modulate(f, {65536, 65536, 65536});
}

}  // namespace

TEST_CASE("texture_host: formats store what they say, and indexed8 refuses more than 256 colours") {
  const std::vector<uint8_t> rgb = noise_rgb(7, 5, 1);
  TextureD t565, grey;
  TextureOptions o;
  REQUIRE(make_texture(rgb.data(), 7, 5, "noise", o, &t565, nullptr));
  for (size_t i = 0; i < 35; ++i) {
    const unsigned r = t565.levels[0].rgb565[i] >> 11;
    CHECK(r == static_cast<unsigned>(std::lround(rgb[3 * i] * 31.0 / 255.0)));
  }
  o.format = TexelFormat::kGrey4;
  REQUIRE(make_texture(rgb.data(), 7, 5, "noise", o, &grey, nullptr));
  CHECK(grey.levels[0].bytes.size() == 4 * 5);  // (7 + 1) / 2 bytes per row
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) {
      const uint8_t b = grey.levels[0].bytes[static_cast<size_t>(y * 4 + x / 2)];
      const unsigned g = (x & 1) ? b >> 4 : b & 15;
      CHECK(grey.levels[0].rgb565[static_cast<size_t>(y * 7 + x)] == grey4_rgb565(g));
    }
  o.format = TexelFormat::kIndexed8;
  TextureD idx;
  std::string err;
  const std::vector<uint8_t> big = noise_rgb(64, 64, 2);
  CHECK_FALSE(make_texture(big.data(), 64, 64, "noise64", o, &idx, &err));
  CHECK(err.find("noise64") != std::string::npos);
  CHECK(err.find("256") != std::string::npos);
  REQUIRE(make_texture(rgb.data(), 7, 5, "noise", o, &idx, &err));
  for (size_t i = 0; i < 35; ++i) CHECK(idx.palette[idx.levels[0].bytes[i]] == t565.levels[0].rgb565[i]);
}

TEST_CASE("texture_host: the mipmap chain halves to 1×1 and averages 2×2 texels") {
  const std::vector<uint8_t> rgb = noise_rgb(12, 5, 3);
  TextureOptions o;
  o.mipmap = true;
  TextureD t;
  REQUIRE(make_texture(rgb.data(), 12, 5, "noise", o, &t, nullptr));
  REQUIRE(t.levels.size() == 4);  // 12×5, 6×2, 3×1, 1×1
  CHECK(t.levels[1].width == 6);
  CHECK(t.levels[1].height == 2);
  CHECK(t.levels[3].width == 1);
  CHECK(t.levels[3].height == 1);
  const auto red = [&](int k, int x, int y) {
    return t.levels[k].rgb565[static_cast<size_t>(y * t.levels[k].width + x)] >> 11;
  };
  const double avg = (red(0, 2, 0) + red(0, 3, 0) + red(0, 2, 1) + red(0, 3, 1)) / 4.0;
  CHECK(red(1, 1, 0) == static_cast<unsigned>(std::lround(avg)));
  LibraryTexture lt;
  to_library(t, &lt);
  CHECK(lt.texture.validate() == Status::kOk);
}

TEST_CASE("texture_host: image files through stb_image, bottom row first; unreadable files name themselves") {
  // A 2×2 binary PPM (stb_image reads PNM): top row red, green; bottom row blue, white.
  const std::string path = "test_ref_texture.ppm";
  {
    FILE* f = std::fopen(path.c_str(), "wb");
    REQUIRE(f != nullptr);
    const unsigned char px[12] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
    std::fprintf(f, "P6\n2 2\n255\n");
    std::fwrite(px, 1, sizeof px, f);
    std::fclose(f);
  }
  TextureD t;
  std::string err;
  REQUIRE(load_texture_file(path, {}, &t, &err));
  CHECK(t.levels[0].rgb565[0] == 0x001F);  // row 0 = the image's bottom row: blue, white
  CHECK(t.levels[0].rgb565[1] == 0xFFFF);
  CHECK(t.levels[0].rgb565[2] == 0xF800);
  std::remove(path.c_str());
  CHECK_FALSE(load_texture_file("no/such/file.png", {}, &t, &err));
  CHECK(err.find("no/such/file.png") != std::string::npos);
}

TEST_CASE("ref_texture: the reference's sampler and the library's agree (nearest exactly, bilinear ≤ 1 LSB)") {
  const std::vector<uint8_t> rgb = noise_rgb(13, 8, 4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  for (TextureFilter filter : {TextureFilter::kNearest, TextureFilter::kBilinear})
    for (Wrap wrap : {Wrap::kRepeat, Wrap::kClamp}) {
      TextureOptions o;
      o.filter = filter;
      o.wrap_s = o.wrap_t = wrap;
      o.mipmap = true;
      TextureD t;
      REQUIRE(make_texture(rgb.data(), 13, 8, "noise", o, &t, nullptr));
      int worst = 0, skipped = 0;
      for (int k = 0; k < 20000; ++k) {
        const int level = k % static_cast<int>(t.levels.size());
        const double s = d(rng), tt = d(rng);
        const TextureD::Level& l = t.levels[static_cast<size_t>(level)];
        // points within 2^-10 texel of a texel boundary (nearest) or a weight step (bilinear)
        // may fall either side after the library's 2^-12 rounding
        const double u = s * l.width - (filter == TextureFilter::kBilinear ? 0.5 : 0);
        const double v = tt * l.height - (filter == TextureFilter::kBilinear ? 0.5 : 0);
        const double step = filter == TextureFilter::kBilinear ? 32 : 1;
        const auto near_edge = [step](double a) {
          const double f = a * step - std::floor(a * step);
          return f < 1.0 / 256 || f > 1 - 1.0 / 256;
        };
        if (near_edge(u) || near_edge(v)) {
          ++skipped;
          continue;
        }
        const uint16_t got = lib_sample(t, level, s, tt);
        const TexRgb want = ref_sample(t, level, s, tt);
        const int dr = std::abs(static_cast<int>(got >> 11) - static_cast<int>(std::lround(want.r * 31)));
        const int dg = std::abs(static_cast<int>((got >> 5) & 63) - static_cast<int>(std::lround(want.g * 63)));
        const int db = std::abs(static_cast<int>(got & 31) - static_cast<int>(std::lround(want.b * 31)));
        worst = std::max(worst, std::max(dr, std::max(dg, db)));
      }
      CHECK(worst <= (filter == TextureFilter::kNearest ? 0 : 1));
      CHECK(skipped < 2000);
    }
}

TEST_CASE("ref_texture: the mip rule and the ideal box filter") {
  TextureOptions o;
  o.mipmap = true;
  const uint8_t a[3] = {255, 255, 255}, b[3] = {0, 0, 0};
  TextureD t;
  REQUIRE(checker_texture(64, 8, a, b, o, &t, nullptr));
  CHECK(ref_mip_level(t, 1.0) == 0);
  CHECK(ref_mip_level(t, 1.41) == 0);
  CHECK(ref_mip_level(t, 1.5) == 1);
  CHECK(ref_mip_level(t, 2.0) == 1);
  CHECK(ref_mip_level(t, 3.0) == 2);
  CHECK(ref_mip_level(t, 1e9) == 6);
  // A footprint of exactly one 8×8 square of the checker averages to that square's colour; a
  // footprint of 2×2 squares to grey.
  const auto one_square = [](double x, double y, double* s, double* tt) { *s = x / 8.0 / 8.0, *tt = y / 8.0 / 8.0; };
  const TexRgb c = ref_ideal(t, 0, 0, 8, one_square);
  CHECK(c.r == doctest::Approx(1.0));
  const auto two_squares = [](double x, double y, double* s, double* tt) { *s = x / 4.0, *tt = y / 4.0; };
  const TexRgb g = ref_ideal(t, 0, 0, 16, two_squares);
  CHECK(g.r == doctest::Approx(0.5));
}
