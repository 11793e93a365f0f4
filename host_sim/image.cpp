// SPDX-License-Identifier: MIT
// host_sim/image.cpp — see image.hpp.
#include "image.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_easy_font.h>
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace fixshade::host {

Image8::Image8(int w, int h, Rgb8 fill)
    : width(w), height(h), rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3) {
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

Rgb8 Image8::get(int x, int y) const {
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Image8::set(int x, int y, Rgb8 c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 3;
  rgb[i] = c.r;
  rgb[i + 1] = c.g;
  rgb[i + 2] = c.b;
}

void Image8::fill_rect(int x, int y, int w, int h, Rgb8 c) {
  const int x0 = std::max(x, 0), y0 = std::max(y, 0);
  const int x1 = std::min(x + w, width), y1 = std::min(y + h, height);
  for (int yy = y0; yy < y1; ++yy)
    for (int xx = x0; xx < x1; ++xx) set(xx, yy, c);
}

Image8 image_from_rgb565(const uint16_t* pixels, int w, int h) {
  Image8 img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      img.set(x, y, rgb565_to_rgb8(pixels[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)]));
  return img;
}

void blit(Image8& dst, const Image8& src, int x, int y, int scale) {
  if (scale < 1) scale = 1;
  for (int sy = 0; sy < src.height; ++sy)
    for (int sx = 0; sx < src.width; ++sx) dst.fill_rect(x + sx * scale, y + sy * scale, scale, scale, src.get(sx, sy));
}

int draw_text(Image8& dst, int x, int y, const std::string& text, Rgb8 colour, int scale) {
  if (scale < 1) scale = 1;
  // stb_easy_font emits axis-aligned quads (4 vertices of 16 bytes: x, y, z floats + RGBA).
  std::vector<char> buf(text.size() * 300 + 64);
  std::vector<char> str(text.begin(), text.end());
  str.push_back('\0');
  const int quads = stb_easy_font_print(0, 0, str.data(), nullptr, buf.data(), static_cast<int>(buf.size()));
  for (int q = 0; q < quads; ++q) {
    float v[4][4];
    std::memcpy(v, buf.data() + static_cast<size_t>(q) * 64, sizeof v);
    const float fx0 = std::min({v[0][0], v[1][0], v[2][0], v[3][0]});
    const float fx1 = std::max({v[0][0], v[1][0], v[2][0], v[3][0]});
    const float fy0 = std::min({v[0][1], v[1][1], v[2][1], v[3][1]});
    const float fy1 = std::max({v[0][1], v[1][1], v[2][1], v[3][1]});
    const int x0 = static_cast<int>(fx0), x1 = static_cast<int>(fx1);
    const int y0 = static_cast<int>(fy0), y1 = static_cast<int>(fy1);
    dst.fill_rect(x + x0 * scale, y + y0 * scale, (x1 - x0) * scale, (y1 - y0) * scale, colour);
  }
  return stb_easy_font_width(str.data()) * scale;
}

bool write_png(const std::string& path, const Image8& img, std::string* error) {
  if (img.width < 1 || img.height < 1) {
    if (error) *error = path + ": cannot write an empty image";
    return false;
  }
  errno = 0;
  const int ok = stbi_write_png(path.c_str(), img.width, img.height, 3, img.rgb.data(), img.width * 3);
  if (!ok) {
    if (error)
      *error = path + ": cannot write PNG" + (errno ? std::string(": ") + std::strerror(errno) : std::string());
    return false;
  }
  return true;
}

}  // namespace fixshade::host
