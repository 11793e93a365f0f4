// SPDX-License-Identifier: MIT
// host_sim/texture_host.cpp — see texture_host.hpp.
#include "texture_host.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#endif
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO_WARNINGS
#include <stb/stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace fixshade::host {

namespace {

uint16_t pack(unsigned r, unsigned g, unsigned b) {
  return static_cast<uint16_t>((r << 11) | (g << 5) | b);
}
unsigned to_bits(unsigned c8, unsigned k) {
  return static_cast<unsigned>(std::lround(c8 * static_cast<double>(k) / 255.0));
}

// The stored bytes of one level from its RGB565 colours (kRgb565, kIndexed8) or grey levels.
void store(TextureD& t, TextureD::Level& l, const std::vector<uint8_t>& grey) {
  const size_t n = static_cast<size_t>(l.width) * static_cast<size_t>(l.height);
  switch (t.format) {
    case fixshade::TexelFormat::kRgb565:
      l.bytes.clear();  // the texels are rgb565 itself
      break;
    case fixshade::TexelFormat::kIndexed8:
      l.bytes.resize(n);
      for (size_t i = 0; i < n; ++i) {
        // the nearest palette entry (exact for level 0, whose colours are all in the palette)
        int best = 0;
        long best_d = -1;
        const uint16_t c = l.rgb565[i];
        for (int e = 0; e < 256; ++e) {
          const uint16_t p = t.palette[static_cast<size_t>(e)];
          const long dr = (c >> 11) - (p >> 11), dg = ((c >> 5) & 63) - ((p >> 5) & 63), db = (c & 31) - (p & 31);
          const long d = dr * dr + dg * dg + db * db;
          if (best_d < 0 || d < best_d) best = e, best_d = d;
          if (d == 0) break;
        }
        l.bytes[i] = static_cast<uint8_t>(best);
        l.rgb565[i] = t.palette[static_cast<size_t>(best)];
      }
      break;
    case fixshade::TexelFormat::kGrey4: {
      const size_t row = static_cast<size_t>((l.width + 1) / 2);
      l.bytes.assign(row * static_cast<size_t>(l.height), 0);
      for (int y = 0; y < l.height; ++y)
        for (int x = 0; x < l.width; ++x) {
          const size_t i = static_cast<size_t>(y) * static_cast<size_t>(l.width) + static_cast<size_t>(x);
          const uint8_t g = grey[i];
          l.bytes[static_cast<size_t>(y) * row + static_cast<size_t>(x / 2)] |=
              static_cast<uint8_t>((x & 1) != 0 ? g << 4 : g);
          l.rgb565[i] = fixshade::grey4_rgb565(g);
        }
      break;
    }
  }
}

}  // namespace

bool make_texture(const uint8_t* rgb, int width, int height, const std::string& source, const TextureOptions& options,
                  TextureD* out, std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = source + ": " + what;
    return false;
  };
  if (width < 1 || height < 1 || width > fixshade::kMaxTextureDim || height > fixshade::kMaxTextureDim)
    return fail("texture size " + std::to_string(width) + "x" + std::to_string(height) + " outside 1..4096");
  TextureD t;
  t.source = source;
  t.format = options.format;
  t.wrap_s = options.wrap_s;
  t.wrap_t = options.wrap_t;
  t.filter = options.filter;
  TextureD::Level l0;
  l0.width = width;
  l0.height = height;
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(height);
  l0.rgb565.resize(n);
  std::vector<uint8_t> grey(n);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* p = rgb + 3 * i;
    l0.rgb565[i] = pack(to_bits(p[0], 31), to_bits(p[1], 63), to_bits(p[2], 31));
    grey[i] = static_cast<uint8_t>(std::lround((0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]) * 15.0 / 255.0));
  }
  if (t.format == fixshade::TexelFormat::kIndexed8) {
    std::map<uint16_t, int> seen;
    for (uint16_t c : l0.rgb565)
      if (seen.emplace(c, static_cast<int>(t.palette.size())).second) t.palette.push_back(c);
    if (t.palette.size() > 256)
      return fail("indexed8 texture has " + std::to_string(t.palette.size()) +
                  " distinct RGB565 colours; the format holds 256 (reduce the image's colours first)");
    t.palette.resize(256, 0);
  }
  store(t, l0, grey);
  t.levels.push_back(std::move(l0));
  if (options.mipmap) {
    std::vector<uint8_t> g = grey;
    while (t.levels.back().width > 1 || t.levels.back().height > 1) {
      const TextureD::Level& a = t.levels.back();
      TextureD::Level b;
      b.width = std::max(1, a.width / 2);
      b.height = std::max(1, a.height / 2);
      b.rgb565.resize(static_cast<size_t>(b.width) * static_cast<size_t>(b.height));
      std::vector<uint8_t> gb(b.rgb565.size());
      for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x) {
          double s[3] = {0, 0, 0}, sg = 0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
              const int sx = std::min(2 * x + dx, a.width - 1), sy = std::min(2 * y + dy, a.height - 1);
              const size_t i = static_cast<size_t>(sy) * static_cast<size_t>(a.width) + static_cast<size_t>(sx);
              const uint16_t c = a.rgb565[i];
              s[0] += c >> 11, s[1] += (c >> 5) & 63, s[2] += c & 31;
              sg += g[i];
            }
          const size_t o = static_cast<size_t>(y) * static_cast<size_t>(b.width) + static_cast<size_t>(x);
          b.rgb565[o] = pack(static_cast<unsigned>(std::lround(s[0] / 4)), static_cast<unsigned>(std::lround(s[1] / 4)),
                             static_cast<unsigned>(std::lround(s[2] / 4)));
          gb[o] = static_cast<uint8_t>(std::lround(sg / 4));
        }
      store(t, b, gb);
      g = std::move(gb);
      t.levels.push_back(std::move(b));
    }
  }
  *out = std::move(t);
  return true;
}

bool load_texture_file(const std::string& path, const TextureOptions& options, TextureD* out, std::string* error) {
  int w = 0, h = 0, channels = 0;
  stbi_set_flip_vertically_on_load_thread(1);
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
  if (data == nullptr) {
    if (error) *error = path + ": cannot read the image (" + stbi_failure_reason() + ")";
    return false;
  }
  const bool ok = make_texture(data, w, h, path, options, out, error);
  stbi_image_free(data);
  return ok;
}

bool checker_texture(int size, int squares, const uint8_t a[3], const uint8_t b[3], const TextureOptions& options,
                     TextureD* out, std::string* error) {
  const std::string source =
      "checker " + std::to_string(size) + "x" + std::to_string(size) + ", " + std::to_string(squares) + " squares";
  if (size < 1 || size > fixshade::kMaxTextureDim || squares < 1 || squares > size) {
    if (error) *error = source + ": size must be in 1..4096 and squares in 1..size";
    return false;
  }
  std::vector<uint8_t> rgb(static_cast<size_t>(size) * static_cast<size_t>(size) * 3);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool odd = ((x * squares / size) + (y * squares / size)) % 2 != 0;
      const uint8_t* c = odd ? b : a;
      std::copy(c, c + 3, rgb.begin() + (static_cast<ptrdiff_t>(y) * size + x) * 3);
    }
  return make_texture(rgb.data(), size, size, source, options, out, error);
}

void to_library(const TextureD& t, LibraryTexture* out) {
  out->levels.clear();
  for (const TextureD::Level& l : t.levels)
    out->levels.push_back({t.format == fixshade::TexelFormat::kRgb565 ? static_cast<const void*>(l.rgb565.data())
                                                                      : static_cast<const void*>(l.bytes.data()),
                           static_cast<uint16_t>(l.width), static_cast<uint16_t>(l.height)});
  fixshade::Texture& x = out->texture;
  x = fixshade::Texture{};
  x.format = t.format;
  x.levels = out->levels.data();
  x.level_count = static_cast<uint8_t>(out->levels.size());
  x.palette = t.palette.empty() ? nullptr : t.palette.data();
  x.wrap_s = t.wrap_s;
  x.wrap_t = t.wrap_t;
  x.filter = t.filter;
}

}  // namespace fixshade::host
